from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.analysis_defaults_read_param_bounds_additional_property import (
        AnalysisDefaultsReadParamBoundsAdditionalProperty,
    )


T = TypeVar("T", bound="AnalysisDefaultsReadParamBounds")


@_attrs_define
class AnalysisDefaultsReadParamBounds:
    """per analysis kind: field → the bounds the server checks (ge, gt, le, lt)"""

    additional_properties: dict[
        str, AnalysisDefaultsReadParamBoundsAdditionalProperty
    ] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:

        field_dict: dict[str, Any] = {}
        for prop_name, prop in self.additional_properties.items():
            field_dict[prop_name] = prop.to_dict()

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.analysis_defaults_read_param_bounds_additional_property import (
            AnalysisDefaultsReadParamBoundsAdditionalProperty,
        )

        d = dict(src_dict)
        analysis_defaults_read_param_bounds = cls()

        additional_properties = {}
        for prop_name, prop_dict in d.items():
            additional_property = (
                AnalysisDefaultsReadParamBoundsAdditionalProperty.from_dict(prop_dict)
            )

            additional_properties[prop_name] = additional_property

        analysis_defaults_read_param_bounds.additional_properties = (
            additional_properties
        )
        return analysis_defaults_read_param_bounds

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(
        self, key: str
    ) -> AnalysisDefaultsReadParamBoundsAdditionalProperty:
        return self.additional_properties[key]

    def __setitem__(
        self, key: str, value: AnalysisDefaultsReadParamBoundsAdditionalProperty
    ) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
