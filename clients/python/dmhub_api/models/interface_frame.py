from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="InterfaceFrame")


@_attrs_define
class InterfaceFrame:
    """The interface reference point and axes in which the 6 components are delivered.

    Attributes:
        reference_point (str | Unset):  Default: 'centre of the mounting interface plane'.
        axes (str | Unset):  Default: 'Z along the spin/drive axis, X and Y in the mounting plane'.
    """

    reference_point: str | Unset = "centre of the mounting interface plane"
    axes: str | Unset = "Z along the spin/drive axis, X and Y in the mounting plane"

    def to_dict(self) -> dict[str, Any]:
        reference_point = self.reference_point

        axes = self.axes

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if reference_point is not UNSET:
            field_dict["reference_point"] = reference_point
        if axes is not UNSET:
            field_dict["axes"] = axes

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        reference_point = d.pop("reference_point", UNSET)

        axes = d.pop("axes", UNSET)

        interface_frame = cls(
            reference_point=reference_point,
            axes=axes,
        )

        return interface_frame
