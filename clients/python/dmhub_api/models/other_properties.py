from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="OtherProperties")


@_attrs_define
class OtherProperties:
    """
    Attributes:
        kind (Literal['other'] | Unset):  Default: 'other'.
        description (str | Unset):  Default: ''.
    """

    kind: Literal["other"] | Unset = "other"
    description: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        description = self.description

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if kind is not UNSET:
            field_dict["kind"] = kind
        if description is not UNSET:
            field_dict["description"] = description

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["other"] | Unset, d.pop("kind", UNSET))
        if kind != "other" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'other', got '{kind}'")

        description = d.pop("description", UNSET)

        other_properties = cls(
            kind=kind,
            description=description,
        )

        return other_properties
