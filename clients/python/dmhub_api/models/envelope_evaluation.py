from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.envelope_evaluation_figure_type_0 import EnvelopeEvaluationFigureType0
    from ..models.line_envelope_read import LineEnvelopeRead


T = TypeVar("T", bound="EnvelopeEvaluation")


@_attrs_define
class EnvelopeEvaluation:
    """
    Attributes:
        lines (list[LineEnvelopeRead]):
        figure (EnvelopeEvaluationFigureType0 | None | Unset): the requirement figure (log-log, one row per unit) when
            asked for
    """

    lines: list[LineEnvelopeRead]
    figure: EnvelopeEvaluationFigureType0 | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.envelope_evaluation_figure_type_0 import (
            EnvelopeEvaluationFigureType0,
        )

        lines = []
        for lines_item_data in self.lines:
            lines_item = lines_item_data.to_dict()
            lines.append(lines_item)

        figure: dict[str, Any] | None | Unset
        if isinstance(self.figure, Unset):
            figure = UNSET
        elif isinstance(self.figure, EnvelopeEvaluationFigureType0):
            figure = self.figure.to_dict()
        else:
            figure = self.figure

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "lines": lines,
            }
        )
        if figure is not UNSET:
            field_dict["figure"] = figure

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.envelope_evaluation_figure_type_0 import (
            EnvelopeEvaluationFigureType0,
        )
        from ..models.line_envelope_read import LineEnvelopeRead

        d = dict(src_dict)
        lines = []
        _lines = d.pop("lines")
        for lines_item_data in _lines:
            lines_item = LineEnvelopeRead.from_dict(lines_item_data)

            lines.append(lines_item)

        def _parse_figure(data: object) -> EnvelopeEvaluationFigureType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                figure_type_0 = EnvelopeEvaluationFigureType0.from_dict(data)

                return figure_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EnvelopeEvaluationFigureType0 | None | Unset, data)

        figure = _parse_figure(d.pop("figure", UNSET))

        envelope_evaluation = cls(
            lines=lines,
            figure=figure,
        )

        envelope_evaluation.additional_properties = d
        return envelope_evaluation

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
