from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="FieldDefinition")


@_attrs_define
class FieldDefinition:
    """What one field of the electronic data means and its unit (``—`` for text and dimensionless values).

    Attributes:
        name (str): e.g. conditions.speed_max_rpm
        definition (str | Unset):  Default: ''.
        unit (str | Unset):  Default: ''.
    """

    name: str
    definition: str | Unset = ""
    unit: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        definition = self.definition

        unit = self.unit

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
            }
        )
        if definition is not UNSET:
            field_dict["definition"] = definition
        if unit is not UNSET:
            field_dict["unit"] = unit

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        name = d.pop("name")

        definition = d.pop("definition", UNSET)

        unit = d.pop("unit", UNSET)

        field_definition = cls(
            name=name,
            definition=definition,
            unit=unit,
        )

        return field_definition
