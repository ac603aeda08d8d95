from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="GyroSumRequest")


@_attrs_define
class GyroSumRequest:
    """Gyros with slightly different speeds: the vector-sum bound of their imbalance forces.

    Attributes:
        amplitudes_n (list[float]):
        spin_axes (list[list[float]]):
    """

    amplitudes_n: list[float]
    spin_axes: list[list[float]]

    def to_dict(self) -> dict[str, Any]:
        amplitudes_n = self.amplitudes_n

        spin_axes = []
        for spin_axes_item_data in self.spin_axes:
            spin_axes_item = spin_axes_item_data

            spin_axes.append(spin_axes_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "amplitudes_n": amplitudes_n,
                "spin_axes": spin_axes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        amplitudes_n = cast(list[float], d.pop("amplitudes_n"))

        spin_axes = []
        _spin_axes = d.pop("spin_axes")
        for spin_axes_item_data in _spin_axes:
            spin_axes_item = cast(list[float], spin_axes_item_data)

            spin_axes.append(spin_axes_item)

        gyro_sum_request = cls(
            amplitudes_n=amplitudes_n,
            spin_axes=spin_axes,
        )

        return gyro_sum_request
