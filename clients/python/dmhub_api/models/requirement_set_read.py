from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.requirement_set_read_item import RequirementSetReadItem

if TYPE_CHECKING:
    from ..models.line_summary import LineSummary
    from ..models.requirement_set_read_lines_item import RequirementSetReadLinesItem


T = TypeVar("T", bound="RequirementSetRead")


@_attrs_define
class RequirementSetRead:
    """
    Attributes:
        id (UUID):
        project_id (UUID):
        item (RequirementSetReadItem):
        name (str):
        description (str):
        source (str):
        lines (list[RequirementSetReadLinesItem]):
        summary (list[LineSummary]):
        content_sha256 (str):
        created_by_id (None | UUID):
        created_at (datetime.datetime):
        updated_at (datetime.datetime):
    """

    id: UUID
    project_id: UUID
    item: RequirementSetReadItem
    name: str
    description: str
    source: str
    lines: list[RequirementSetReadLinesItem]
    summary: list[LineSummary]
    content_sha256: str
    created_by_id: None | UUID
    created_at: datetime.datetime
    updated_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        project_id = str(self.project_id)

        item = self.item.value

        name = self.name

        description = self.description

        source = self.source

        lines = []
        for lines_item_data in self.lines:
            lines_item = lines_item_data.to_dict()
            lines.append(lines_item)

        summary = []
        for summary_item_data in self.summary:
            summary_item = summary_item_data.to_dict()
            summary.append(summary_item)

        content_sha256 = self.content_sha256

        created_by_id: None | str
        if isinstance(self.created_by_id, UUID):
            created_by_id = str(self.created_by_id)
        else:
            created_by_id = self.created_by_id

        created_at = self.created_at.isoformat()

        updated_at = self.updated_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "project_id": project_id,
                "item": item,
                "name": name,
                "description": description,
                "source": source,
                "lines": lines,
                "summary": summary,
                "content_sha256": content_sha256,
                "created_by_id": created_by_id,
                "created_at": created_at,
                "updated_at": updated_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.line_summary import LineSummary
        from ..models.requirement_set_read_lines_item import RequirementSetReadLinesItem

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        project_id = UUID(d.pop("project_id"))

        item = RequirementSetReadItem(d.pop("item"))

        name = d.pop("name")

        description = d.pop("description")

        source = d.pop("source")

        lines = []
        _lines = d.pop("lines")
        for lines_item_data in _lines:
            lines_item = RequirementSetReadLinesItem.from_dict(lines_item_data)

            lines.append(lines_item)

        summary = []
        _summary = d.pop("summary")
        for summary_item_data in _summary:
            summary_item = LineSummary.from_dict(summary_item_data)

            summary.append(summary_item)

        content_sha256 = d.pop("content_sha256")

        def _parse_created_by_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                created_by_id_type_0 = UUID(data)

                return created_by_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        created_by_id = _parse_created_by_id(d.pop("created_by_id"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        updated_at = datetime.datetime.fromisoformat(d.pop("updated_at"))

        requirement_set_read = cls(
            id=id,
            project_id=project_id,
            item=item,
            name=name,
            description=description,
            source=source,
            lines=lines,
            summary=summary,
            content_sha256=content_sha256,
            created_by_id=created_by_id,
            created_at=created_at,
            updated_at=updated_at,
        )

        requirement_set_read.additional_properties = d
        return requirement_set_read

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
