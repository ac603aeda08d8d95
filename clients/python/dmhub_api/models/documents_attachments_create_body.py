from __future__ import annotations

from collections.abc import Mapping
from io import BytesIO
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from .. import types
from ..models.documents_attachments_create_body_kind import (
    DocumentsAttachmentsCreateBodyKind,
)
from ..types import UNSET, File, Unset

T = TypeVar("T", bound="DocumentsAttachmentsCreateBody")


@_attrs_define
class DocumentsAttachmentsCreateBody:
    """
    Attributes:
        file (File): the file
        kind (DocumentsAttachmentsCreateBodyKind | Unset):  Default: DocumentsAttachmentsCreateBodyKind.OTHER.
        description (str | Unset):  Default: ''.
    """

    file: File
    kind: DocumentsAttachmentsCreateBodyKind | Unset = (
        DocumentsAttachmentsCreateBodyKind.OTHER
    )
    description: str | Unset = ""
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        file = self.file.to_tuple()

        kind: str | Unset = UNSET
        if not isinstance(self.kind, Unset):
            kind = self.kind.value

        description = self.description

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "file": file,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind
        if description is not UNSET:
            field_dict["description"] = description

        return field_dict

    def to_multipart(self) -> types.RequestFiles:
        files: types.RequestFiles = []

        files.append(("file", self.file.to_tuple()))

        if not isinstance(self.kind, Unset):
            files.append(("kind", (None, str(self.kind.value).encode(), "text/plain")))

        if not isinstance(self.description, Unset):
            files.append(
                ("description", (None, str(self.description).encode(), "text/plain"))
            )

        for prop_name, prop in self.additional_properties.items():
            files.append((prop_name, (None, str(prop).encode(), "text/plain")))

        return files

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        file = File(payload=BytesIO(d.pop("file")))

        _kind = d.pop("kind", UNSET)
        kind: DocumentsAttachmentsCreateBodyKind | Unset
        if isinstance(_kind, Unset):
            kind = UNSET
        else:
            kind = DocumentsAttachmentsCreateBodyKind(_kind)

        description = d.pop("description", UNSET)

        documents_attachments_create_body = cls(
            file=file,
            kind=kind,
            description=description,
        )

        documents_attachments_create_body.additional_properties = d
        return documents_attachments_create_body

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
