from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.anchor_read_figure_type_0 import AnchorReadFigureType0
from ..models.anchor_read_kind import AnchorReadKind
from ..types import UNSET, Unset

T = TypeVar("T", bound="AnchorRead")


@_attrs_define
class AnchorRead:
    """
    Attributes:
        kind (AnchorReadKind):
        figure (AnchorReadFigureType0 | None | Unset):
        axis (None | str | Unset):
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        freq_hz (float | None | Unset):
        section (None | str | Unset):
    """

    kind: AnchorReadKind
    figure: AnchorReadFigureType0 | None | Unset = UNSET
    axis: None | str | Unset = UNSET
    f_min_hz: float | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET
    freq_hz: float | None | Unset = UNSET
    section: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        figure: None | str | Unset
        if isinstance(self.figure, Unset):
            figure = UNSET
        elif isinstance(self.figure, AnchorReadFigureType0):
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
        field_dict.update(self.additional_properties)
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
        kind = AnchorReadKind(d.pop("kind"))

        def _parse_figure(data: object) -> AnchorReadFigureType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                figure_type_0 = AnchorReadFigureType0(data)

                return figure_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AnchorReadFigureType0 | None | Unset, data)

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

        anchor_read = cls(
            kind=kind,
            figure=figure,
            axis=axis,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            freq_hz=freq_hz,
            section=section,
        )

        anchor_read.additional_properties = d
        return anchor_read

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
