from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.envelope_preview_scale import EnvelopePreviewScale
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.envelope_preview_lines_item import EnvelopePreviewLinesItem


T = TypeVar("T", bound="EnvelopePreview")


@_attrs_define
class EnvelopePreview:
    """Evaluate lines that are not saved yet (the editor's live plot).

    Attributes:
        lines (list[EnvelopePreviewLinesItem]):
        f_min_hz (float | None | Unset): default: the lowest band edge
        f_max_hz (float | None | Unset): default: the highest band edge
        n_points (int | Unset):  Default: 400.
        scale (EnvelopePreviewScale | Unset):  Default: EnvelopePreviewScale.LOG.
        delta_f_hz (float | None | Unset): instead of n_points: the bins k·Δf
        figure (bool | Unset): also return the plotly figure of the lines (dmhub.figures.envelope) Default: False.
    """

    lines: list[EnvelopePreviewLinesItem]
    f_min_hz: float | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET
    n_points: int | Unset = 400
    scale: EnvelopePreviewScale | Unset = EnvelopePreviewScale.LOG
    delta_f_hz: float | None | Unset = UNSET
    figure: bool | Unset = False

    def to_dict(self) -> dict[str, Any]:
        lines = []
        for lines_item_data in self.lines:
            lines_item = lines_item_data.to_dict()
            lines.append(lines_item)

        f_min_hz: float | None | Unset
        if isinstance(self.f_min_hz, Unset):
            f_min_hz = UNSET
        else:
            f_min_hz = self.f_min_hz

        f_max_hz: float | None | Unset
        if isinstance(self.f_max_hz, Unset):
            f_max_hz = UNSET
        else:
            f_max_hz = self.f_max_hz

        n_points = self.n_points

        scale: str | Unset = UNSET
        if not isinstance(self.scale, Unset):
            scale = self.scale.value

        delta_f_hz: float | None | Unset
        if isinstance(self.delta_f_hz, Unset):
            delta_f_hz = UNSET
        else:
            delta_f_hz = self.delta_f_hz

        figure = self.figure

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "lines": lines,
            }
        )
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz
        if n_points is not UNSET:
            field_dict["n_points"] = n_points
        if scale is not UNSET:
            field_dict["scale"] = scale
        if delta_f_hz is not UNSET:
            field_dict["delta_f_hz"] = delta_f_hz
        if figure is not UNSET:
            field_dict["figure"] = figure

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.envelope_preview_lines_item import EnvelopePreviewLinesItem

        d = dict(src_dict)
        lines = []
        _lines = d.pop("lines")
        for lines_item_data in _lines:
            lines_item = EnvelopePreviewLinesItem.from_dict(lines_item_data)

            lines.append(lines_item)

        def _parse_f_min_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_min_hz = _parse_f_min_hz(d.pop("f_min_hz", UNSET))

        def _parse_f_max_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_max_hz = _parse_f_max_hz(d.pop("f_max_hz", UNSET))

        n_points = d.pop("n_points", UNSET)

        _scale = d.pop("scale", UNSET)
        scale: EnvelopePreviewScale | Unset
        if isinstance(_scale, Unset):
            scale = UNSET
        else:
            scale = EnvelopePreviewScale(_scale)

        def _parse_delta_f_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz", UNSET))

        figure = d.pop("figure", UNSET)

        envelope_preview = cls(
            lines=lines,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            n_points=n_points,
            scale=scale,
            delta_f_hz=delta_f_hz,
            figure=figure,
        )

        return envelope_preview
