from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="TimeSeriesAxis")


@_attrs_define
class TimeSeriesAxis:
    """
    Attributes:
        axis (str):
        unit (str):
        fs_hz (float):
        t0_s (float):
        n_samples (int):
        data (list[float]):
        phase_source (str): given (the model's phases), random (from phase_seed) or none
        phase_seed (int | None):
        phase_rad (list[float] | None):
        speed_rad_s (float | None):
        source_kind (str):
        note (str):
    """

    axis: str
    unit: str
    fs_hz: float
    t0_s: float
    n_samples: int
    data: list[float]
    phase_source: str
    phase_seed: int | None
    phase_rad: list[float] | None
    speed_rad_s: float | None
    source_kind: str
    note: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis

        unit = self.unit

        fs_hz = self.fs_hz

        t0_s = self.t0_s

        n_samples = self.n_samples

        data = self.data

        phase_source = self.phase_source

        phase_seed: int | None
        phase_seed = self.phase_seed

        phase_rad: list[float] | None
        if isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        speed_rad_s: float | None
        speed_rad_s = self.speed_rad_s

        source_kind = self.source_kind

        note = self.note

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axis": axis,
                "unit": unit,
                "fs_hz": fs_hz,
                "t0_s": t0_s,
                "n_samples": n_samples,
                "data": data,
                "phase_source": phase_source,
                "phase_seed": phase_seed,
                "phase_rad": phase_rad,
                "speed_rad_s": speed_rad_s,
                "source_kind": source_kind,
                "note": note,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        axis = d.pop("axis")

        unit = d.pop("unit")

        fs_hz = d.pop("fs_hz")

        t0_s = d.pop("t0_s")

        n_samples = d.pop("n_samples")

        data = cast(list[float], d.pop("data"))

        phase_source = d.pop("phase_source")

        def _parse_phase_seed(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        phase_seed = _parse_phase_seed(d.pop("phase_seed"))

        def _parse_phase_rad(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad"))

        def _parse_speed_rad_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_rad_s = _parse_speed_rad_s(d.pop("speed_rad_s"))

        source_kind = d.pop("source_kind")

        note = d.pop("note")

        time_series_axis = cls(
            axis=axis,
            unit=unit,
            fs_hz=fs_hz,
            t0_s=t0_s,
            n_samples=n_samples,
            data=data,
            phase_source=phase_source,
            phase_seed=phase_seed,
            phase_rad=phase_rad,
            speed_rad_s=speed_rad_s,
            source_kind=source_kind,
            note=note,
        )

        time_series_axis.additional_properties = d
        return time_series_axis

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
