from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="DocumentSections")


@_attrs_define
class DocumentSections:
    """The four sections of §9.1 B, Markdown each. HTML comments (``<!-- … -->``) are guidance for the
    author: never shown and not counted as content.

        Attributes:
            overview (str | Unset): ① device overview Default: ''.
            requirements (str | Unset): ② the requirement items the model answers Default: ''.
            representation (str | Unset): ③ the representation of each item (dynamics models: the mathematical model and the
                meaning of each parameter) Default: ''.
            usage (str | Unset): ④ how to use the model: conditions of use, the fields of the electronic data and how to
                read them Default: ''.
    """

    overview: str | Unset = ""
    requirements: str | Unset = ""
    representation: str | Unset = ""
    usage: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        overview = self.overview

        requirements = self.requirements

        representation = self.representation

        usage = self.usage

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if overview is not UNSET:
            field_dict["overview"] = overview
        if requirements is not UNSET:
            field_dict["requirements"] = requirements
        if representation is not UNSET:
            field_dict["representation"] = representation
        if usage is not UNSET:
            field_dict["usage"] = usage

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        overview = d.pop("overview", UNSET)

        requirements = d.pop("requirements", UNSET)

        representation = d.pop("representation", UNSET)

        usage = d.pop("usage", UNSET)

        document_sections = cls(
            overview=overview,
            requirements=requirements,
            representation=representation,
            usage=usage,
        )

        return document_sections
