from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DiffLineRead")


@_attrs_define
class DiffLineRead:
    """
    Attributes:
        freq_hz (float):
        amplitude (float):
        label (str):
    """

    freq_hz: float
    amplitude: float
    label: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        freq_hz = self.freq_hz

        amplitude = self.amplitude

        label = self.label

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "freq_hz": freq_hz,
                "amplitude": amplitude,
                "label": label,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        freq_hz = d.pop("freq_hz")

        amplitude = d.pop("amplitude")

        label = d.pop("label")

        diff_line_read = cls(
            freq_hz=freq_hz,
            amplitude=amplitude,
            label=label,
        )

        diff_line_read.additional_properties = d
        return diff_line_read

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
