from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.evaluation_output_quantity import EvaluationOutputQuantity
from ..models.evaluation_output_unit import EvaluationOutputUnit
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.stability_requirement import StabilityRequirement


T = TypeVar("T", bound="EvaluationOutput")


@_attrs_define
class EvaluationOutput:
    """
    Attributes:
        name (str): e.g. los_x; the transfer function's output is '<point>.<name>'
        quantity (EvaluationOutputQuantity):
        unit (EvaluationOutputUnit): rad for los_angle, m/s^2 for acceleration
        requirements (list[StabilityRequirement] | Unset):
    """

    name: str
    quantity: EvaluationOutputQuantity
    unit: EvaluationOutputUnit
    requirements: list[StabilityRequirement] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        quantity = self.quantity.value

        unit = self.unit.value

        requirements: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.requirements, Unset):
            requirements = []
            for requirements_item_data in self.requirements:
                requirements_item = requirements_item_data.to_dict()
                requirements.append(requirements_item)

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "quantity": quantity,
                "unit": unit,
            }
        )
        if requirements is not UNSET:
            field_dict["requirements"] = requirements

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.stability_requirement import StabilityRequirement

        d = dict(src_dict)
        name = d.pop("name")

        quantity = EvaluationOutputQuantity(d.pop("quantity"))

        unit = EvaluationOutputUnit(d.pop("unit"))

        _requirements = d.pop("requirements", UNSET)
        requirements: list[StabilityRequirement] | Unset = UNSET
        if _requirements is not UNSET:
            requirements = []
            for requirements_item_data in _requirements:
                requirements_item = StabilityRequirement.from_dict(
                    requirements_item_data
                )

                requirements.append(requirements_item)

        evaluation_output = cls(
            name=name,
            quantity=quantity,
            unit=unit,
            requirements=requirements,
        )

        return evaluation_output
