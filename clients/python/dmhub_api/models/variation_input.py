from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="VariationInput")


@_attrs_define
class VariationInput:
    """
    Attributes:
        freq_hz (list[float]):
        values (list[float]):
        name (str | Unset): unit or run (serial, run name) Default: ''.
    """

    freq_hz: list[float]
    values: list[float]
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        freq_hz = self.freq_hz

        values = self.values

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "freq_hz": freq_hz,
                "values": values,
            }
        )
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        freq_hz = cast(list[float], d.pop("freq_hz"))

        values = cast(list[float], d.pop("values"))

        name = d.pop("name", UNSET)

        variation_input = cls(
            freq_hz=freq_hz,
            values=values,
            name=name,
        )

        return variation_input
