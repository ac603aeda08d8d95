from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="IsolatorLine")


@_attrs_define
class IsolatorLine:
    """
    Attributes:
        freq_hz (float):
        amplitude_n (float): 0-p amplitude before the isolator [N]
    """

    freq_hz: float
    amplitude_n: float

    def to_dict(self) -> dict[str, Any]:
        freq_hz = self.freq_hz

        amplitude_n = self.amplitude_n

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "freq_hz": freq_hz,
                "amplitude_n": amplitude_n,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        freq_hz = d.pop("freq_hz")

        amplitude_n = d.pop("amplitude_n")

        isolator_line = cls(
            freq_hz=freq_hz,
            amplitude_n=amplitude_n,
        )

        return isolator_line
