from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SeriesRead")


@_attrs_define
class SeriesRead:
    """
    Attributes:
        axis (str):
        unit (str):
        fs_hz (float):
        n_samples (int):
        time_s (list[float]): kept sample times (min/max envelope when decimated)
        value (list[float]):
        decimated (bool):
        phase_source (str):
        phase_seed (int | None):
        note (str):
    """

    axis: str
    unit: str
    fs_hz: float
    n_samples: int
    time_s: list[float]
    value: list[float]
    decimated: bool
    phase_source: str
    phase_seed: int | None
    note: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis

        unit = self.unit

        fs_hz = self.fs_hz

        n_samples = self.n_samples

        time_s = self.time_s

        value = self.value

        decimated = self.decimated

        phase_source = self.phase_source

        phase_seed: int | None
        phase_seed = self.phase_seed

        note = self.note

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axis": axis,
                "unit": unit,
                "fs_hz": fs_hz,
                "n_samples": n_samples,
                "time_s": time_s,
                "value": value,
                "decimated": decimated,
                "phase_source": phase_source,
                "phase_seed": phase_seed,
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

        n_samples = d.pop("n_samples")

        time_s = cast(list[float], d.pop("time_s"))

        value = cast(list[float], d.pop("value"))

        decimated = d.pop("decimated")

        phase_source = d.pop("phase_source")

        def _parse_phase_seed(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        phase_seed = _parse_phase_seed(d.pop("phase_seed"))

        note = d.pop("note")

        series_read = cls(
            axis=axis,
            unit=unit,
            fs_hz=fs_hz,
            n_samples=n_samples,
            time_s=time_s,
            value=value,
            decimated=decimated,
            phase_source=phase_source,
            phase_seed=phase_seed,
            note=note,
        )

        series_read.additional_properties = d
        return series_read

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
