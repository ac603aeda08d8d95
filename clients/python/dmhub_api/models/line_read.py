from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="LineRead")


@_attrs_define
class LineRead:
    """
    Attributes:
        freq_hz (float):
        amplitude (float):
        phase_rad (float | None):
        label (None | str):
    """

    freq_hz: float
    amplitude: float
    phase_rad: float | None
    label: None | str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        freq_hz = self.freq_hz

        amplitude = self.amplitude

        phase_rad: float | None
        phase_rad = self.phase_rad

        label: None | str
        label = self.label

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "freq_hz": freq_hz,
                "amplitude": amplitude,
                "phase_rad": phase_rad,
                "label": label,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        freq_hz = d.pop("freq_hz")

        amplitude = d.pop("amplitude")

        def _parse_phase_rad(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad"))

        def _parse_label(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        label = _parse_label(d.pop("label"))

        line_read = cls(
            freq_hz=freq_hz,
            amplitude=amplitude,
            phase_rad=phase_rad,
            label=label,
        )

        line_read.additional_properties = d
        return line_read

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
