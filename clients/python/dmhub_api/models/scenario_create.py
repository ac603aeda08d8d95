from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.scenario_entry import ScenarioEntry


T = TypeVar("T", bound="ScenarioCreate")


@_attrs_define
class ScenarioCreate:
    """
    Attributes:
        name (str):
        entries (list[ScenarioEntry]):
        description (str | Unset):  Default: ''.
    """

    name: str
    entries: list[ScenarioEntry]
    description: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        entries = []
        for entries_item_data in self.entries:
            entries_item = entries_item_data.to_dict()
            entries.append(entries_item)

        description = self.description

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "entries": entries,
            }
        )
        if description is not UNSET:
            field_dict["description"] = description

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.scenario_entry import ScenarioEntry

        d = dict(src_dict)
        name = d.pop("name")

        entries = []
        _entries = d.pop("entries")
        for entries_item_data in _entries:
            entries_item = ScenarioEntry.from_dict(entries_item_data)

            entries.append(entries_item)

        description = d.pop("description", UNSET)

        scenario_create = cls(
            name=name,
            entries=entries,
            description=description,
        )

        return scenario_create
