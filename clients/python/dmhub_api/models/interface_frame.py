from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="InterfaceFrame")


@_attrs_define
class InterfaceFrame:
    """The interface frame: its origin (the reference point, where the 6 components and the mass properties
    refer to) and axes. The text fields describe them for people; the optional numbers place the frame in
    the unit's mechanical (drawing) frame for a system model: ``origin_m`` is the reference point and the
    rows of ``axes_in_mechanical_frame`` are the interface X, Y, Z unit vectors, both in the mechanical
    frame (a right-handed rotation, so ``v_mech = Rᵀ·v_if`` with R the matrix as given).

        Attributes:
            reference_point (str | Unset):  Default: 'centre of the mounting interface plane'.
            axes (str | Unset):  Default: 'Z along the spin/drive axis, X and Y in the mounting plane'.
            mechanical_frame (None | str | Unset): the unit's mechanical (drawing) frame the numbers refer to
            origin_m (list[float] | None | Unset): reference point (interface origin) in the mechanical frame [m]
            axes_in_mechanical_frame (list[list[float]] | None | Unset): rotation R [1]: row i is interface axis i (X, Y, Z)
                as a unit vector in the mechanical frame; orthonormal with det R = +1
    """

    reference_point: str | Unset = "centre of the mounting interface plane"
    axes: str | Unset = "Z along the spin/drive axis, X and Y in the mounting plane"
    mechanical_frame: None | str | Unset = UNSET
    origin_m: list[float] | None | Unset = UNSET
    axes_in_mechanical_frame: list[list[float]] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        reference_point = self.reference_point

        axes = self.axes

        mechanical_frame: None | str | Unset
        if isinstance(self.mechanical_frame, Unset):
            mechanical_frame = UNSET
        else:
            mechanical_frame = self.mechanical_frame

        origin_m: list[float] | None | Unset
        if isinstance(self.origin_m, Unset):
            origin_m = UNSET
        elif isinstance(self.origin_m, list):
            origin_m = self.origin_m

        else:
            origin_m = self.origin_m

        axes_in_mechanical_frame: list[list[float]] | None | Unset
        if isinstance(self.axes_in_mechanical_frame, Unset):
            axes_in_mechanical_frame = UNSET
        elif isinstance(self.axes_in_mechanical_frame, list):
            axes_in_mechanical_frame = []
            for (
                axes_in_mechanical_frame_type_0_item_data
            ) in self.axes_in_mechanical_frame:
                axes_in_mechanical_frame_type_0_item = (
                    axes_in_mechanical_frame_type_0_item_data
                )

                axes_in_mechanical_frame.append(axes_in_mechanical_frame_type_0_item)

        else:
            axes_in_mechanical_frame = self.axes_in_mechanical_frame

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if reference_point is not UNSET:
            field_dict["reference_point"] = reference_point
        if axes is not UNSET:
            field_dict["axes"] = axes
        if mechanical_frame is not UNSET:
            field_dict["mechanical_frame"] = mechanical_frame
        if origin_m is not UNSET:
            field_dict["origin_m"] = origin_m
        if axes_in_mechanical_frame is not UNSET:
            field_dict["axes_in_mechanical_frame"] = axes_in_mechanical_frame

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        reference_point = d.pop("reference_point", UNSET)

        axes = d.pop("axes", UNSET)

        def _parse_mechanical_frame(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        mechanical_frame = _parse_mechanical_frame(d.pop("mechanical_frame", UNSET))

        def _parse_origin_m(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                origin_m_type_0 = cast(list[float], data)

                return origin_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        origin_m = _parse_origin_m(d.pop("origin_m", UNSET))

        def _parse_axes_in_mechanical_frame(
            data: object,
        ) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                axes_in_mechanical_frame_type_0 = []
                _axes_in_mechanical_frame_type_0 = data
                for (
                    axes_in_mechanical_frame_type_0_item_data
                ) in _axes_in_mechanical_frame_type_0:
                    axes_in_mechanical_frame_type_0_item = cast(
                        list[float], axes_in_mechanical_frame_type_0_item_data
                    )

                    axes_in_mechanical_frame_type_0.append(
                        axes_in_mechanical_frame_type_0_item
                    )

                return axes_in_mechanical_frame_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        axes_in_mechanical_frame = _parse_axes_in_mechanical_frame(
            d.pop("axes_in_mechanical_frame", UNSET)
        )

        interface_frame = cls(
            reference_point=reference_point,
            axes=axes,
            mechanical_frame=mechanical_frame,
            origin_m=origin_m,
            axes_in_mechanical_frame=axes_in_mechanical_frame,
        )

        return interface_frame
