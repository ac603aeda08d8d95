from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.time_series_axis import TimeSeriesAxis


T = TypeVar("T", bound="TimeSeriesEvaluation")


@_attrs_define
class TimeSeriesEvaluation:
    """
    Attributes:
        version_id (UUID):
        fs_hz (float):
        duration_s (float):
        speed_rpm (float | None):
        phase_seed (int | None): the seed asked for; each axis i uses phase_seed + i
        axes (list[TimeSeriesAxis]):
    """

    version_id: UUID
    fs_hz: float
    duration_s: float
    speed_rpm: float | None
    phase_seed: int | None
    axes: list[TimeSeriesAxis]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        version_id = str(self.version_id)

        fs_hz = self.fs_hz

        duration_s = self.duration_s

        speed_rpm: float | None
        speed_rpm = self.speed_rpm

        phase_seed: int | None
        phase_seed = self.phase_seed

        axes = []
        for axes_item_data in self.axes:
            axes_item = axes_item_data.to_dict()
            axes.append(axes_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "version_id": version_id,
                "fs_hz": fs_hz,
                "duration_s": duration_s,
                "speed_rpm": speed_rpm,
                "phase_seed": phase_seed,
                "axes": axes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.time_series_axis import TimeSeriesAxis

        d = dict(src_dict)
        version_id = UUID(d.pop("version_id"))

        fs_hz = d.pop("fs_hz")

        duration_s = d.pop("duration_s")

        def _parse_speed_rpm(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm"))

        def _parse_phase_seed(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        phase_seed = _parse_phase_seed(d.pop("phase_seed"))

        axes = []
        _axes = d.pop("axes")
        for axes_item_data in _axes:
            axes_item = TimeSeriesAxis.from_dict(axes_item_data)

            axes.append(axes_item)

        time_series_evaluation = cls(
            version_id=version_id,
            fs_hz=fs_hz,
            duration_s=duration_s,
            speed_rpm=speed_rpm,
            phase_seed=phase_seed,
            axes=axes,
        )

        time_series_evaluation.additional_properties = d
        return time_series_evaluation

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
