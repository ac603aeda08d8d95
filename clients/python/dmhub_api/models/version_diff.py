from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.axis_diff import AxisDiff
    from ..models.field_change import FieldChange
    from ..models.section_diff import SectionDiff
    from ..models.version_ref import VersionRef


T = TypeVar("T", bound="VersionDiff")


@_attrs_define
class VersionDiff:
    """
    Attributes:
        from_ (VersionRef):
        to (VersionRef):
        conditions (list[FieldChange]):
        axes (list[AxisDiff]):
        document (list[SectionDiff]):
    """

    from_: VersionRef
    to: VersionRef
    conditions: list[FieldChange]
    axes: list[AxisDiff]
    document: list[SectionDiff]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from_ = self.from_.to_dict()

        to = self.to.to_dict()

        conditions = []
        for conditions_item_data in self.conditions:
            conditions_item = conditions_item_data.to_dict()
            conditions.append(conditions_item)

        axes = []
        for axes_item_data in self.axes:
            axes_item = axes_item_data.to_dict()
            axes.append(axes_item)

        document = []
        for document_item_data in self.document:
            document_item = document_item_data.to_dict()
            document.append(document_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "from": from_,
                "to": to,
                "conditions": conditions,
                "axes": axes,
                "document": document,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.axis_diff import AxisDiff
        from ..models.field_change import FieldChange
        from ..models.section_diff import SectionDiff
        from ..models.version_ref import VersionRef

        d = dict(src_dict)
        from_ = VersionRef.from_dict(d.pop("from"))

        to = VersionRef.from_dict(d.pop("to"))

        conditions = []
        _conditions = d.pop("conditions")
        for conditions_item_data in _conditions:
            conditions_item = FieldChange.from_dict(conditions_item_data)

            conditions.append(conditions_item)

        axes = []
        _axes = d.pop("axes")
        for axes_item_data in _axes:
            axes_item = AxisDiff.from_dict(axes_item_data)

            axes.append(axes_item)

        document = []
        _document = d.pop("document")
        for document_item_data in _document:
            document_item = SectionDiff.from_dict(document_item_data)

            document.append(document_item)

        version_diff = cls(
            from_=from_,
            to=to,
            conditions=conditions,
            axes=axes,
            document=document,
        )

        version_diff.additional_properties = d
        return version_diff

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
