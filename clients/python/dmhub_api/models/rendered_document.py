from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.rendered_document_figures import RenderedDocumentFigures


T = TypeVar("T", bound="RenderedDocument")


@_attrs_define
class RenderedDocument:
    """
    Attributes:
        html (str): the document as an HTML fragment; a figure is <div class="dmhub-figure" data-figure="fig-1"></div>
        figures (RenderedDocumentFigures): plotly figure dicts by id (fig-1, fig-2 …)
    """

    html: str
    figures: RenderedDocumentFigures
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        html = self.html

        figures = self.figures.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "html": html,
                "figures": figures,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.rendered_document_figures import RenderedDocumentFigures

        d = dict(src_dict)
        html = d.pop("html")

        figures = RenderedDocumentFigures.from_dict(d.pop("figures"))

        rendered_document = cls(
            html=html,
            figures=figures,
        )

        rendered_document.additional_properties = d
        return rendered_document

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
