from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="DriveProperties")


@_attrs_define
class DriveProperties:
    """Stepping-motor drives: paddle (solar array) and antenna drives.

    Attributes:
        step_angle_deg (float): output step angle [deg]
        pulse_width_ms (float): drive pulse width [ms] (e.g. 15.6)
        gear_ratio (float):
        kind (Literal['drive'] | Unset):  Default: 'drive'.
    """

    step_angle_deg: float
    pulse_width_ms: float
    gear_ratio: float
    kind: Literal["drive"] | Unset = "drive"

    def to_dict(self) -> dict[str, Any]:
        step_angle_deg = self.step_angle_deg

        pulse_width_ms = self.pulse_width_ms

        gear_ratio = self.gear_ratio

        kind = self.kind

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "step_angle_deg": step_angle_deg,
                "pulse_width_ms": pulse_width_ms,
                "gear_ratio": gear_ratio,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        step_angle_deg = d.pop("step_angle_deg")

        pulse_width_ms = d.pop("pulse_width_ms")

        gear_ratio = d.pop("gear_ratio")

        kind = cast(Literal["drive"] | Unset, d.pop("kind", UNSET))
        if kind != "drive" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'drive', got '{kind}'")

        drive_properties = cls(
            step_angle_deg=step_angle_deg,
            pulse_width_ms=pulse_width_ms,
            gear_ratio=gear_ratio,
            kind=kind,
        )

        return drive_properties
