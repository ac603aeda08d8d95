from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.euler_angles_order import EulerAnglesOrder
from ..types import UNSET, Unset

T = TypeVar("T", bound="EulerAngles")


@_attrs_define
class EulerAngles:
    """
    Attributes:
        roll_deg (float | Unset):  Default: 0.0.
        pitch_deg (float | Unset):  Default: 0.0.
        yaw_deg (float | Unset):  Default: 0.0.
        order (EulerAnglesOrder | Unset): intrinsic rotation order (ZYX: yaw, then pitch, then roll) Default:
            EulerAnglesOrder.ZYX.
    """

    roll_deg: float | Unset = 0.0
    pitch_deg: float | Unset = 0.0
    yaw_deg: float | Unset = 0.0
    order: EulerAnglesOrder | Unset = EulerAnglesOrder.ZYX

    def to_dict(self) -> dict[str, Any]:
        roll_deg = self.roll_deg

        pitch_deg = self.pitch_deg

        yaw_deg = self.yaw_deg

        order: str | Unset = UNSET
        if not isinstance(self.order, Unset):
            order = self.order.value

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if roll_deg is not UNSET:
            field_dict["roll_deg"] = roll_deg
        if pitch_deg is not UNSET:
            field_dict["pitch_deg"] = pitch_deg
        if yaw_deg is not UNSET:
            field_dict["yaw_deg"] = yaw_deg
        if order is not UNSET:
            field_dict["order"] = order

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        roll_deg = d.pop("roll_deg", UNSET)

        pitch_deg = d.pop("pitch_deg", UNSET)

        yaw_deg = d.pop("yaw_deg", UNSET)

        _order = d.pop("order", UNSET)
        order: EulerAnglesOrder | Unset
        if isinstance(_order, Unset):
            order = UNSET
        else:
            order = EulerAnglesOrder(_order)

        euler_angles = cls(
            roll_deg=roll_deg,
            pitch_deg=pitch_deg,
            yaw_deg=yaw_deg,
            order=order,
        )

        return euler_angles
