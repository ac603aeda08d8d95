from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.speed_sweep_row_axis_margin_db import SpeedSweepRowAxisMarginDb


T = TypeVar("T", bound="SpeedSweepRow")


@_attrs_define
class SpeedSweepRow:
    """One speed of a model judged over its speed range (one envelope line).

    Attributes:
        line (str):
        speed_rpm (float):
        speed_rad_s (float):
        point (str): why the speed is in the grid: uniform, end, breakpoint, mode, measured
        margin_db (float | None): smallest margin over the axes at this speed [dB]
        worst_axis (None | str):
        worst_freq_hz (float | None):
        axis_margin_db (SpeedSweepRowAxisMarginDb): axis → its smallest margin at this speed [dB]
    """

    line: str
    speed_rpm: float
    speed_rad_s: float
    point: str
    margin_db: float | None
    worst_axis: None | str
    worst_freq_hz: float | None
    axis_margin_db: SpeedSweepRowAxisMarginDb
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        line = self.line

        speed_rpm = self.speed_rpm

        speed_rad_s = self.speed_rad_s

        point = self.point

        margin_db: float | None
        margin_db = self.margin_db

        worst_axis: None | str
        worst_axis = self.worst_axis

        worst_freq_hz: float | None
        worst_freq_hz = self.worst_freq_hz

        axis_margin_db = self.axis_margin_db.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "line": line,
                "speed_rpm": speed_rpm,
                "speed_rad_s": speed_rad_s,
                "point": point,
                "margin_db": margin_db,
                "worst_axis": worst_axis,
                "worst_freq_hz": worst_freq_hz,
                "axis_margin_db": axis_margin_db,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.speed_sweep_row_axis_margin_db import SpeedSweepRowAxisMarginDb

        d = dict(src_dict)
        line = d.pop("line")

        speed_rpm = d.pop("speed_rpm")

        speed_rad_s = d.pop("speed_rad_s")

        point = d.pop("point")

        def _parse_margin_db(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        margin_db = _parse_margin_db(d.pop("margin_db"))

        def _parse_worst_axis(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        worst_axis = _parse_worst_axis(d.pop("worst_axis"))

        def _parse_worst_freq_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_freq_hz = _parse_worst_freq_hz(d.pop("worst_freq_hz"))

        axis_margin_db = SpeedSweepRowAxisMarginDb.from_dict(d.pop("axis_margin_db"))

        speed_sweep_row = cls(
            line=line,
            speed_rpm=speed_rpm,
            speed_rad_s=speed_rad_s,
            point=point,
            margin_db=margin_db,
            worst_axis=worst_axis,
            worst_freq_hz=worst_freq_hz,
            axis_margin_db=axis_margin_db,
        )

        speed_sweep_row.additional_properties = d
        return speed_sweep_row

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
