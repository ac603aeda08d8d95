from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="AttachmentRead")


@_attrs_define
class AttachmentRead:
    """
    Attributes:
        id (UUID):
        version_id (UUID):
        filename (str):
        media_type (str): from the content: application/pdf, image/png, image/jpeg, text/…
        kind (str): certificate, report, drawing or other
        description (str):
        size_bytes (int):
        sha256 (str):
        uploaded_by_id (None | UUID):
        created_at (datetime.datetime):
    """

    id: UUID
    version_id: UUID
    filename: str
    media_type: str
    kind: str
    description: str
    size_bytes: int
    sha256: str
    uploaded_by_id: None | UUID
    created_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        version_id = str(self.version_id)

        filename = self.filename

        media_type = self.media_type

        kind = self.kind

        description = self.description

        size_bytes = self.size_bytes

        sha256 = self.sha256

        uploaded_by_id: None | str
        if isinstance(self.uploaded_by_id, UUID):
            uploaded_by_id = str(self.uploaded_by_id)
        else:
            uploaded_by_id = self.uploaded_by_id

        created_at = self.created_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "version_id": version_id,
                "filename": filename,
                "media_type": media_type,
                "kind": kind,
                "description": description,
                "size_bytes": size_bytes,
                "sha256": sha256,
                "uploaded_by_id": uploaded_by_id,
                "created_at": created_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        id = UUID(d.pop("id"))

        version_id = UUID(d.pop("version_id"))

        filename = d.pop("filename")

        media_type = d.pop("media_type")

        kind = d.pop("kind")

        description = d.pop("description")

        size_bytes = d.pop("size_bytes")

        sha256 = d.pop("sha256")

        def _parse_uploaded_by_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                uploaded_by_id_type_0 = UUID(data)

                return uploaded_by_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        uploaded_by_id = _parse_uploaded_by_id(d.pop("uploaded_by_id"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        attachment_read = cls(
            id=id,
            version_id=version_id,
            filename=filename,
            media_type=media_type,
            kind=kind,
            description=description,
            size_bytes=size_bytes,
            sha256=sha256,
            uploaded_by_id=uploaded_by_id,
            created_at=created_at,
        )

        attachment_read.additional_properties = d
        return attachment_read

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
