from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="PreviewChannel")


@_attrs_define
class PreviewChannel:
    """
    Attributes:
        name (str):
        unit (str):
        time_s (list[float]):
        values (list[float]):
    """

    name: str
    unit: str
    time_s: list[float]
    values: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        unit = self.unit

        time_s = self.time_s

        values = self.values

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "unit": unit,
                "time_s": time_s,
                "values": values,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        name = d.pop("name")

        unit = d.pop("unit")

        time_s = cast(list[float], d.pop("time_s"))

        values = cast(list[float], d.pop("values"))

        preview_channel = cls(
            name=name,
            unit=unit,
            time_s=time_s,
            values=values,
        )

        preview_channel.additional_properties = d
        return preview_channel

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
