from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.axis_envelope_read import AxisEnvelopeRead


T = TypeVar("T", bound="LineEnvelopeRead")


@_attrs_define
class LineEnvelopeRead:
    """
    Attributes:
        name (str):
        description (str):
        axes (list[AxisEnvelopeRead]):
    """

    name: str
    description: str
    axes: list[AxisEnvelopeRead]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        description = self.description

        axes = []
        for axes_item_data in self.axes:
            axes_item = axes_item_data.to_dict()
            axes.append(axes_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "description": description,
                "axes": axes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.axis_envelope_read import AxisEnvelopeRead

        d = dict(src_dict)
        name = d.pop("name")

        description = d.pop("description")

        axes = []
        _axes = d.pop("axes")
        for axes_item_data in _axes:
            axes_item = AxisEnvelopeRead.from_dict(axes_item_data)

            axes.append(axes_item)

        line_envelope_read = cls(
            name=name,
            description=description,
            axes=axes,
        )

        line_envelope_read.additional_properties = d
        return line_envelope_read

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
