from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ChannelRead")


@_attrs_define
class ChannelRead:
    """
    Attributes:
        index (int):
        name (str):
        quantity (str):
        unit (str): SI unit the samples are stored in
        original_unit (str): unit in the uploaded file
        scale_to_si (float):
        sensor (None | str):
        axis (None | str):
    """

    index: int
    name: str
    quantity: str
    unit: str
    original_unit: str
    scale_to_si: float
    sensor: None | str
    axis: None | str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        index = self.index

        name = self.name

        quantity = self.quantity

        unit = self.unit

        original_unit = self.original_unit

        scale_to_si = self.scale_to_si

        sensor: None | str
        sensor = self.sensor

        axis: None | str
        axis = self.axis

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "index": index,
                "name": name,
                "quantity": quantity,
                "unit": unit,
                "original_unit": original_unit,
                "scale_to_si": scale_to_si,
                "sensor": sensor,
                "axis": axis,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        index = d.pop("index")

        name = d.pop("name")

        quantity = d.pop("quantity")

        unit = d.pop("unit")

        original_unit = d.pop("original_unit")

        scale_to_si = d.pop("scale_to_si")

        def _parse_sensor(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        sensor = _parse_sensor(d.pop("sensor"))

        def _parse_axis(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        axis = _parse_axis(d.pop("axis"))

        channel_read = cls(
            index=index,
            name=name,
            quantity=quantity,
            unit=unit,
            original_unit=original_unit,
            scale_to_si=scale_to_si,
            sensor=sensor,
            axis=axis,
        )

        channel_read.additional_properties = d
        return channel_read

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
