from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Isolator")


@_attrs_define
class Isolator:
    """
    Attributes:
        natural_frequency_hz (float):
        damping_ratio (float):
    """

    natural_frequency_hz: float
    damping_ratio: float

    def to_dict(self) -> dict[str, Any]:
        natural_frequency_hz = self.natural_frequency_hz

        damping_ratio = self.damping_ratio

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "natural_frequency_hz": natural_frequency_hz,
                "damping_ratio": damping_ratio,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        natural_frequency_hz = d.pop("natural_frequency_hz")

        damping_ratio = d.pop("damping_ratio")

        isolator = cls(
            natural_frequency_hz=natural_frequency_hz,
            damping_ratio=damping_ratio,
        )

        return isolator
