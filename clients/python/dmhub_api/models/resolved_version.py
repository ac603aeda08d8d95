from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ResolvedVersion")


@_attrs_define
class ResolvedVersion:
    """
    Attributes:
        id (UUID):
        number (int):
        state (str):
        content_sha256 (str):
        draft (bool): true when the version used is not an approved one
    """

    id: UUID
    number: int
    state: str
    content_sha256: str
    draft: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        number = self.number

        state = self.state

        content_sha256 = self.content_sha256

        draft = self.draft

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "number": number,
                "state": state,
                "content_sha256": content_sha256,
                "draft": draft,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        id = UUID(d.pop("id"))

        number = d.pop("number")

        state = d.pop("state")

        content_sha256 = d.pop("content_sha256")

        draft = d.pop("draft")

        resolved_version = cls(
            id=id,
            number=number,
            state=state,
            content_sha256=content_sha256,
            draft=draft,
        )

        resolved_version.additional_properties = d
        return resolved_version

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
