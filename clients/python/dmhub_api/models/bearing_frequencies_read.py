from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.bearing_frequencies_read_rotating_ring import (
    BearingFrequenciesReadRotatingRing,
)

if TYPE_CHECKING:
    from ..models.bearing_line_read import BearingLineRead


T = TypeVar("T", bound="BearingFrequenciesRead")


@_attrs_define
class BearingFrequenciesRead:
    """
    Attributes:
        equipment_id (UUID):
        speed_rpm (float):
        shaft_hz (float):
        rotating_ring (BearingFrequenciesReadRotatingRing):
        gamma (float): γ = D_w cos α / D_pw
        ball_diameter_m (float):
        pitch_diameter_m (float):
        contact_angle_deg (float):
        ball_count (int):
        lines (list[BearingLineRead]):
        equations (list[str]):
    """

    equipment_id: UUID
    speed_rpm: float
    shaft_hz: float
    rotating_ring: BearingFrequenciesReadRotatingRing
    gamma: float
    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_deg: float
    ball_count: int
    lines: list[BearingLineRead]
    equations: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        equipment_id = str(self.equipment_id)

        speed_rpm = self.speed_rpm

        shaft_hz = self.shaft_hz

        rotating_ring = self.rotating_ring.value

        gamma = self.gamma

        ball_diameter_m = self.ball_diameter_m

        pitch_diameter_m = self.pitch_diameter_m

        contact_angle_deg = self.contact_angle_deg

        ball_count = self.ball_count

        lines = []
        for lines_item_data in self.lines:
            lines_item = lines_item_data.to_dict()
            lines.append(lines_item)

        equations = self.equations

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "equipment_id": equipment_id,
                "speed_rpm": speed_rpm,
                "shaft_hz": shaft_hz,
                "rotating_ring": rotating_ring,
                "gamma": gamma,
                "ball_diameter_m": ball_diameter_m,
                "pitch_diameter_m": pitch_diameter_m,
                "contact_angle_deg": contact_angle_deg,
                "ball_count": ball_count,
                "lines": lines,
                "equations": equations,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.bearing_line_read import BearingLineRead

        d = dict(src_dict)
        equipment_id = UUID(d.pop("equipment_id"))

        speed_rpm = d.pop("speed_rpm")

        shaft_hz = d.pop("shaft_hz")

        rotating_ring = BearingFrequenciesReadRotatingRing(d.pop("rotating_ring"))

        gamma = d.pop("gamma")

        ball_diameter_m = d.pop("ball_diameter_m")

        pitch_diameter_m = d.pop("pitch_diameter_m")

        contact_angle_deg = d.pop("contact_angle_deg")

        ball_count = d.pop("ball_count")

        lines = []
        _lines = d.pop("lines")
        for lines_item_data in _lines:
            lines_item = BearingLineRead.from_dict(lines_item_data)

            lines.append(lines_item)

        equations = cast(list[str], d.pop("equations"))

        bearing_frequencies_read = cls(
            equipment_id=equipment_id,
            speed_rpm=speed_rpm,
            shaft_hz=shaft_hz,
            rotating_ring=rotating_ring,
            gamma=gamma,
            ball_diameter_m=ball_diameter_m,
            pitch_diameter_m=pitch_diameter_m,
            contact_angle_deg=contact_angle_deg,
            ball_count=ball_count,
            lines=lines,
            equations=equations,
        )

        bearing_frequencies_read.additional_properties = d
        return bearing_frequencies_read

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
