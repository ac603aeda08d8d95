from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.document_read_source import DocumentReadSource
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.document_sections import DocumentSections
    from ..models.field_definition import FieldDefinition
    from ..models.missing_item import MissingItem


T = TypeVar("T", bound="DocumentRead")


@_attrs_define
class DocumentRead:
    """
    Attributes:
        version_id (UUID):
        title (str):
        sections (DocumentSections): The four sections of §9.1 B, Markdown each. HTML comments (``<!-- … -->``) are
            guidance for the
            author: never shown and not counted as content.
        fields (list[FieldDefinition]):
        complete (bool): nothing is missing: the version may be submitted
        missing (list[MissingItem]): what is missing, as the submit refusal lists it
        editable (bool): the caller may change it now (a draft, and model:write)
        stored (bool): false: nothing saved yet, this is the proposal below
        source (DocumentReadSource): stored; or, before the first save, a copy of the previous version's document or the
            template
        based_on_version (int | None | Unset): number of the version whose document was copied (source previous_version)
        updated_at (datetime.datetime | None | Unset):
    """

    version_id: UUID
    title: str
    sections: DocumentSections
    fields: list[FieldDefinition]
    complete: bool
    missing: list[MissingItem]
    editable: bool
    stored: bool
    source: DocumentReadSource
    based_on_version: int | None | Unset = UNSET
    updated_at: datetime.datetime | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        version_id = str(self.version_id)

        title = self.title

        sections = self.sections.to_dict()

        fields = []
        for fields_item_data in self.fields:
            fields_item = fields_item_data.to_dict()
            fields.append(fields_item)

        complete = self.complete

        missing = []
        for missing_item_data in self.missing:
            missing_item = missing_item_data.to_dict()
            missing.append(missing_item)

        editable = self.editable

        stored = self.stored

        source = self.source.value

        based_on_version: int | None | Unset
        if isinstance(self.based_on_version, Unset):
            based_on_version = UNSET
        else:
            based_on_version = self.based_on_version

        updated_at: None | str | Unset
        if isinstance(self.updated_at, Unset):
            updated_at = UNSET
        elif isinstance(self.updated_at, datetime.datetime):
            updated_at = self.updated_at.isoformat()
        else:
            updated_at = self.updated_at

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "version_id": version_id,
                "title": title,
                "sections": sections,
                "fields": fields,
                "complete": complete,
                "missing": missing,
                "editable": editable,
                "stored": stored,
                "source": source,
            }
        )
        if based_on_version is not UNSET:
            field_dict["based_on_version"] = based_on_version
        if updated_at is not UNSET:
            field_dict["updated_at"] = updated_at

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.document_sections import DocumentSections
        from ..models.field_definition import FieldDefinition
        from ..models.missing_item import MissingItem

        d = dict(src_dict)
        version_id = UUID(d.pop("version_id"))

        title = d.pop("title")

        sections = DocumentSections.from_dict(d.pop("sections"))

        fields = []
        _fields = d.pop("fields")
        for fields_item_data in _fields:
            fields_item = FieldDefinition.from_dict(fields_item_data)

            fields.append(fields_item)

        complete = d.pop("complete")

        missing = []
        _missing = d.pop("missing")
        for missing_item_data in _missing:
            missing_item = MissingItem.from_dict(missing_item_data)

            missing.append(missing_item)

        editable = d.pop("editable")

        stored = d.pop("stored")

        source = DocumentReadSource(d.pop("source"))

        def _parse_based_on_version(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        based_on_version = _parse_based_on_version(d.pop("based_on_version", UNSET))

        def _parse_updated_at(data: object) -> datetime.datetime | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                updated_at_type_0 = datetime.datetime.fromisoformat(data)

                return updated_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None | Unset, data)

        updated_at = _parse_updated_at(d.pop("updated_at", UNSET))

        document_read = cls(
            version_id=version_id,
            title=title,
            sections=sections,
            fields=fields,
            complete=complete,
            missing=missing,
            editable=editable,
            stored=stored,
            source=source,
            based_on_version=based_on_version,
            updated_at=updated_at,
        )

        document_read.additional_properties = d
        return document_read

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
