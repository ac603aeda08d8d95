from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.document_sections import DocumentSections
    from ..models.field_definition import FieldDefinition


T = TypeVar("T", bound="DocumentWrite")


@_attrs_define
class DocumentWrite:
    """
    Attributes:
        sections (DocumentSections): The four sections of §9.1 B, Markdown each. HTML comments (``<!-- … -->``) are
            guidance for the
            author: never shown and not counted as content.
        title (str | Unset):  Default: ''.
        fields (list[FieldDefinition] | Unset):
    """

    sections: DocumentSections
    title: str | Unset = ""
    fields: list[FieldDefinition] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        sections = self.sections.to_dict()

        title = self.title

        fields: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.fields, Unset):
            fields = []
            for fields_item_data in self.fields:
                fields_item = fields_item_data.to_dict()
                fields.append(fields_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "sections": sections,
            }
        )
        if title is not UNSET:
            field_dict["title"] = title
        if fields is not UNSET:
            field_dict["fields"] = fields

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.document_sections import DocumentSections
        from ..models.field_definition import FieldDefinition

        d = dict(src_dict)
        sections = DocumentSections.from_dict(d.pop("sections"))

        title = d.pop("title", UNSET)

        _fields = d.pop("fields", UNSET)
        fields: list[FieldDefinition] | Unset = UNSET
        if _fields is not UNSET:
            fields = []
            for fields_item_data in _fields:
                fields_item = FieldDefinition.from_dict(fields_item_data)

                fields.append(fields_item)

        document_write = cls(
            sections=sections,
            title=title,
            fields=fields,
        )

        return document_write
