from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.model_create_item import ModelCreateItem
from ..types import UNSET, Unset

T = TypeVar("T", bound="ModelCreate")


@_attrs_define
class ModelCreate:
    """
    Attributes:
        item (ModelCreateItem): the requirement item the model answers (§9.1 ②)
        name (str):
        description (str | Unset):  Default: ''.
    """

    item: ModelCreateItem
    name: str
    description: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        item = self.item.value

        name = self.name

        description = self.description

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "item": item,
                "name": name,
            }
        )
        if description is not UNSET:
            field_dict["description"] = description

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        item = ModelCreateItem(d.pop("item"))

        name = d.pop("name")

        description = d.pop("description", UNSET)

        model_create = cls(
            item=item,
            name=name,
            description=description,
        )

        return model_create
