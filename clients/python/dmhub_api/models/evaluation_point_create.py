from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.evaluation_output import EvaluationOutput


T = TypeVar("T", bound="EvaluationPointCreate")


@_attrs_define
class EvaluationPointCreate:
    """
    Attributes:
        name (str):
        outputs (list[EvaluationOutput]):
        description (str | Unset):  Default: ''.
    """

    name: str
    outputs: list[EvaluationOutput]
    description: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        outputs = []
        for outputs_item_data in self.outputs:
            outputs_item = outputs_item_data.to_dict()
            outputs.append(outputs_item)

        description = self.description

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "outputs": outputs,
            }
        )
        if description is not UNSET:
            field_dict["description"] = description

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.evaluation_output import EvaluationOutput

        d = dict(src_dict)
        name = d.pop("name")

        outputs = []
        _outputs = d.pop("outputs")
        for outputs_item_data in _outputs:
            outputs_item = EvaluationOutput.from_dict(outputs_item_data)

            outputs.append(outputs_item)

        description = d.pop("description", UNSET)

        evaluation_point_create = cls(
            name=name,
            outputs=outputs,
            description=description,
        )

        return evaluation_point_create
