from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.requirement_set_create_item import RequirementSetCreateItem
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.requirement_set_create_lines_item import RequirementSetCreateLinesItem


T = TypeVar("T", bound="RequirementSetCreate")


@_attrs_define
class RequirementSetCreate:
    """
    Attributes:
        item (RequirementSetCreateItem): the requirement item (disturbance vibration, ripple …)
        name (str):
        lines (list[RequirementSetCreateLinesItem]): envelope lines (e.g. manufacturing target, specification)
        description (str | Unset):  Default: ''.
        source (str | Unset): where the requirement comes from Default: ''.
    """

    item: RequirementSetCreateItem
    name: str
    lines: list[RequirementSetCreateLinesItem]
    description: str | Unset = ""
    source: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        item = self.item.value

        name = self.name

        lines = []
        for lines_item_data in self.lines:
            lines_item = lines_item_data.to_dict()
            lines.append(lines_item)

        description = self.description

        source = self.source

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "item": item,
                "name": name,
                "lines": lines,
            }
        )
        if description is not UNSET:
            field_dict["description"] = description
        if source is not UNSET:
            field_dict["source"] = source

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.requirement_set_create_lines_item import (
            RequirementSetCreateLinesItem,
        )

        d = dict(src_dict)
        item = RequirementSetCreateItem(d.pop("item"))

        name = d.pop("name")

        lines = []
        _lines = d.pop("lines")
        for lines_item_data in _lines:
            lines_item = RequirementSetCreateLinesItem.from_dict(lines_item_data)

            lines.append(lines_item)

        description = d.pop("description", UNSET)

        source = d.pop("source", UNSET)

        requirement_set_create = cls(
            item=item,
            name=name,
            lines=lines,
            description=description,
            source=source,
        )

        return requirement_set_create
