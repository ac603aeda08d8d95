from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.anchor_in_figure_type_0 import AnchorInFigureType0
from ..models.anchor_in_kind import AnchorInKind
from ..types import UNSET, Unset

T = TypeVar("T", bound="AnchorIn")


@_attrs_define
class AnchorIn:
    """Where a comment points: ``axis`` {axis}; ``frequency_range`` {f_min_hz, f_max_hz, axis?};
    ``line`` {axis, freq_hz}; ``section`` {section: overview | requirements | representation | usage};
    ``figure`` {figure: lines | spectrum | speed | speed_map, axis, freq_hz} — a point clicked in one of
    the version's figures.

        Attributes:
            kind (AnchorInKind):
            figure (AnchorInFigureType0 | None | Unset): figure anchors: the figure clicked
            axis (None | str | Unset):
            f_min_hz (float | None | Unset): [Hz], ≥ 0
            f_max_hz (float | None | Unset): [Hz], > f_min_hz
            freq_hz (float | None | Unset): the line's frequency [Hz]
            section (None | str | Unset): a section of the document
    """

    kind: AnchorInKind
    figure: AnchorInFigureType0 | None | Unset = UNSET
    axis: None | str | Unset = UNSET
    f_min_hz: float | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET
    freq_hz: float | None | Unset = UNSET
    section: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        figure: None | str | Unset
        if isinstance(self.figure, Unset):
            figure = UNSET
        elif isinstance(self.figure, AnchorInFigureType0):
            figure = self.figure.value
        else:
            figure = self.figure

        axis: None | str | Unset
        if isinstance(self.axis, Unset):
            axis = UNSET
        else:
            axis = self.axis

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

        freq_hz: float | None | Unset
        if isinstance(self.freq_hz, Unset):
            freq_hz = UNSET
        else:
            freq_hz = self.freq_hz

        section: None | str | Unset
        if isinstance(self.section, Unset):
            section = UNSET
        else:
            section = self.section

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
            }
        )
        if figure is not UNSET:
            field_dict["figure"] = figure
        if axis is not UNSET:
            field_dict["axis"] = axis
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz
        if freq_hz is not UNSET:
            field_dict["freq_hz"] = freq_hz
        if section is not UNSET:
            field_dict["section"] = section

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = AnchorInKind(d.pop("kind"))

        def _parse_figure(data: object) -> AnchorInFigureType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                figure_type_0 = AnchorInFigureType0(data)

                return figure_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AnchorInFigureType0 | None | Unset, data)

        figure = _parse_figure(d.pop("figure", UNSET))

        def _parse_axis(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        axis = _parse_axis(d.pop("axis", UNSET))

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

        def _parse_freq_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        freq_hz = _parse_freq_hz(d.pop("freq_hz", UNSET))

        def _parse_section(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        section = _parse_section(d.pop("section", UNSET))

        anchor_in = cls(
            kind=kind,
            figure=figure,
            axis=axis,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            freq_hz=freq_hz,
            section=section,
        )

        return anchor_in
