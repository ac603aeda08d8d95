from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.campbell_crossing_read_branch import CampbellCrossingReadBranch

T = TypeVar("T", bound="CampbellCrossingRead")


@_attrs_define
class CampbellCrossingRead:
    """
    Attributes:
        h (float):
        branch (CampbellCrossingReadBranch):
        speed_rpm (float): closed form (eq. V-21 / V-2) [rpm]
        speed_rad_s (float):
        speed_numerical_rpm (float | None): root on the grid (brentq); null if not bracketed
        freq_hz (float):
        in_range (bool):
        closed_form (str):
    """

    h: float
    branch: CampbellCrossingReadBranch
    speed_rpm: float
    speed_rad_s: float
    speed_numerical_rpm: float | None
    freq_hz: float
    in_range: bool
    closed_form: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        h = self.h

        branch = self.branch.value

        speed_rpm = self.speed_rpm

        speed_rad_s = self.speed_rad_s

        speed_numerical_rpm: float | None
        speed_numerical_rpm = self.speed_numerical_rpm

        freq_hz = self.freq_hz

        in_range = self.in_range

        closed_form = self.closed_form

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "h": h,
                "branch": branch,
                "speed_rpm": speed_rpm,
                "speed_rad_s": speed_rad_s,
                "speed_numerical_rpm": speed_numerical_rpm,
                "freq_hz": freq_hz,
                "in_range": in_range,
                "closed_form": closed_form,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        h = d.pop("h")

        branch = CampbellCrossingReadBranch(d.pop("branch"))

        speed_rpm = d.pop("speed_rpm")

        speed_rad_s = d.pop("speed_rad_s")

        def _parse_speed_numerical_rpm(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_numerical_rpm = _parse_speed_numerical_rpm(d.pop("speed_numerical_rpm"))

        freq_hz = d.pop("freq_hz")

        in_range = d.pop("in_range")

        closed_form = d.pop("closed_form")

        campbell_crossing_read = cls(
            h=h,
            branch=branch,
            speed_rpm=speed_rpm,
            speed_rad_s=speed_rad_s,
            speed_numerical_rpm=speed_numerical_rpm,
            freq_hz=freq_hz,
            in_range=in_range,
            closed_form=closed_form,
        )

        campbell_crossing_read.additional_properties = d
        return campbell_crossing_read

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
