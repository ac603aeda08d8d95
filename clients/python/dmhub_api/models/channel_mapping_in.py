from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.channel_mapping_in_axis_type_0 import ChannelMappingInAxisType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="ChannelMappingIn")


@_attrs_define
class ChannelMappingIn:
    """How one raw channel of the file is to be stored (the mapping step).

    Attributes:
        key (str): the raw channel's key as reported by the upload inspection
        name (None | str | Unset):
        quantity (None | str | Unset): force, torque, acceleration, … or time: the column is the time axis (unit s, ms
            or µs; default s) and the sample rate is derived from it
        unit (None | str | Unset):
        axis (ChannelMappingInAxisType0 | None | Unset):
        sensor (None | str | Unset):
        skip (bool | Unset):  Default: False.
    """

    key: str
    name: None | str | Unset = UNSET
    quantity: None | str | Unset = UNSET
    unit: None | str | Unset = UNSET
    axis: ChannelMappingInAxisType0 | None | Unset = UNSET
    sensor: None | str | Unset = UNSET
    skip: bool | Unset = False

    def to_dict(self) -> dict[str, Any]:
        key = self.key

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        quantity: None | str | Unset
        if isinstance(self.quantity, Unset):
            quantity = UNSET
        else:
            quantity = self.quantity

        unit: None | str | Unset
        if isinstance(self.unit, Unset):
            unit = UNSET
        else:
            unit = self.unit

        axis: None | str | Unset
        if isinstance(self.axis, Unset):
            axis = UNSET
        elif isinstance(self.axis, ChannelMappingInAxisType0):
            axis = self.axis.value
        else:
            axis = self.axis

        sensor: None | str | Unset
        if isinstance(self.sensor, Unset):
            sensor = UNSET
        else:
            sensor = self.sensor

        skip = self.skip

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "key": key,
            }
        )
        if name is not UNSET:
            field_dict["name"] = name
        if quantity is not UNSET:
            field_dict["quantity"] = quantity
        if unit is not UNSET:
            field_dict["unit"] = unit
        if axis is not UNSET:
            field_dict["axis"] = axis
        if sensor is not UNSET:
            field_dict["sensor"] = sensor
        if skip is not UNSET:
            field_dict["skip"] = skip

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        key = d.pop("key")

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        def _parse_quantity(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        quantity = _parse_quantity(d.pop("quantity", UNSET))

        def _parse_unit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        unit = _parse_unit(d.pop("unit", UNSET))

        def _parse_axis(data: object) -> ChannelMappingInAxisType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                axis_type_0 = ChannelMappingInAxisType0(data)

                return axis_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ChannelMappingInAxisType0 | None | Unset, data)

        axis = _parse_axis(d.pop("axis", UNSET))

        def _parse_sensor(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        sensor = _parse_sensor(d.pop("sensor", UNSET))

        skip = d.pop("skip", UNSET)

        channel_mapping_in = cls(
            key=key,
            name=name,
            quantity=quantity,
            unit=unit,
            axis=axis,
            sensor=sensor,
            skip=skip,
        )

        return channel_mapping_in
