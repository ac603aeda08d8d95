from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.bearing_rotating_ring import BearingRotatingRing
from ..types import UNSET, Unset

T = TypeVar("T", bound="Bearing")


@_attrs_define
class Bearing:
    """
    Attributes:
        ball_diameter_m (float): ball diameter D_w [m]
        pitch_diameter_m (float): pitch diameter D_pw [m]
        contact_angle_deg (float): α [deg]
        ball_count (int): Z
        rotating_ring (BearingRotatingRing | Unset):  Default: BearingRotatingRing.INNER.
    """

    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_deg: float
    ball_count: int
    rotating_ring: BearingRotatingRing | Unset = BearingRotatingRing.INNER

    def to_dict(self) -> dict[str, Any]:
        ball_diameter_m = self.ball_diameter_m

        pitch_diameter_m = self.pitch_diameter_m

        contact_angle_deg = self.contact_angle_deg

        ball_count = self.ball_count

        rotating_ring: str | Unset = UNSET
        if not isinstance(self.rotating_ring, Unset):
            rotating_ring = self.rotating_ring.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "ball_diameter_m": ball_diameter_m,
                "pitch_diameter_m": pitch_diameter_m,
                "contact_angle_deg": contact_angle_deg,
                "ball_count": ball_count,
            }
        )
        if rotating_ring is not UNSET:
            field_dict["rotating_ring"] = rotating_ring

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        ball_diameter_m = d.pop("ball_diameter_m")

        pitch_diameter_m = d.pop("pitch_diameter_m")

        contact_angle_deg = d.pop("contact_angle_deg")

        ball_count = d.pop("ball_count")

        _rotating_ring = d.pop("rotating_ring", UNSET)
        rotating_ring: BearingRotatingRing | Unset
        if isinstance(_rotating_ring, Unset):
            rotating_ring = UNSET
        else:
            rotating_ring = BearingRotatingRing(_rotating_ring)

        bearing = cls(
            ball_diameter_m=ball_diameter_m,
            pitch_diameter_m=pitch_diameter_m,
            contact_angle_deg=contact_angle_deg,
            ball_count=ball_count,
            rotating_ring=rotating_ring,
        )

        return bearing
