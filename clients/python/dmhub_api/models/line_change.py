from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="LineChange")


@_attrs_define
class LineChange:
    """
    Attributes:
        freq_hz_old (float):
        freq_hz_new (float):
        amplitude_old (float):
        amplitude_new (float):
        label (str): the new label
        label_old (str):
    """

    freq_hz_old: float
    freq_hz_new: float
    amplitude_old: float
    amplitude_new: float
    label: str
    label_old: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        freq_hz_old = self.freq_hz_old

        freq_hz_new = self.freq_hz_new

        amplitude_old = self.amplitude_old

        amplitude_new = self.amplitude_new

        label = self.label

        label_old = self.label_old

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "freq_hz_old": freq_hz_old,
                "freq_hz_new": freq_hz_new,
                "amplitude_old": amplitude_old,
                "amplitude_new": amplitude_new,
                "label": label,
                "label_old": label_old,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        freq_hz_old = d.pop("freq_hz_old")

        freq_hz_new = d.pop("freq_hz_new")

        amplitude_old = d.pop("amplitude_old")

        amplitude_new = d.pop("amplitude_new")

        label = d.pop("label")

        label_old = d.pop("label_old")

        line_change = cls(
            freq_hz_old=freq_hz_old,
            freq_hz_new=freq_hz_new,
            amplitude_old=amplitude_old,
            amplitude_new=amplitude_new,
            label=label,
            label_old=label_old,
        )

        line_change.additional_properties = d
        return line_change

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
