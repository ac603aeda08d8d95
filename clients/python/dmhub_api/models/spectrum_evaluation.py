from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.evaluated_axis import EvaluatedAxis


T = TypeVar("T", bound="SpectrumEvaluation")


@_attrs_define
class SpectrumEvaluation:
    """
    Attributes:
        version_id (UUID):
        quantity (str):
        speed_rpm (float | None):
        axes (list[EvaluatedAxis]):
    """

    version_id: UUID
    quantity: str
    speed_rpm: float | None
    axes: list[EvaluatedAxis]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        version_id = str(self.version_id)

        quantity = self.quantity

        speed_rpm: float | None
        speed_rpm = self.speed_rpm

        axes = []
        for axes_item_data in self.axes:
            axes_item = axes_item_data.to_dict()
            axes.append(axes_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "version_id": version_id,
                "quantity": quantity,
                "speed_rpm": speed_rpm,
                "axes": axes,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.evaluated_axis import EvaluatedAxis

        d = dict(src_dict)
        version_id = UUID(d.pop("version_id"))

        quantity = d.pop("quantity")

        def _parse_speed_rpm(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm"))

        axes = []
        _axes = d.pop("axes")
        for axes_item_data in _axes:
            axes_item = EvaluatedAxis.from_dict(axes_item_data)

            axes.append(axes_item)

        spectrum_evaluation = cls(
            version_id=version_id,
            quantity=quantity,
            speed_rpm=speed_rpm,
            axes=axes,
        )

        spectrum_evaluation.additional_properties = d
        return spectrum_evaluation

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
