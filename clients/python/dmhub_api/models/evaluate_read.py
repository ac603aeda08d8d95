from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.lines_read import LinesRead
    from ..models.series_read import SeriesRead
    from ..models.spectrum_read import SpectrumRead


T = TypeVar("T", bound="EvaluateRead")


@_attrs_define
class EvaluateRead:
    """
    Attributes:
        kind (str):
        lines (LinesRead | None | Unset):
        spectrum (None | SpectrumRead | Unset):
        time_series (None | SeriesRead | Unset):
    """

    kind: str
    lines: LinesRead | None | Unset = UNSET
    spectrum: None | SpectrumRead | Unset = UNSET
    time_series: None | SeriesRead | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.lines_read import LinesRead
        from ..models.series_read import SeriesRead
        from ..models.spectrum_read import SpectrumRead

        kind = self.kind

        lines: dict[str, Any] | None | Unset
        if isinstance(self.lines, Unset):
            lines = UNSET
        elif isinstance(self.lines, LinesRead):
            lines = self.lines.to_dict()
        else:
            lines = self.lines

        spectrum: dict[str, Any] | None | Unset
        if isinstance(self.spectrum, Unset):
            spectrum = UNSET
        elif isinstance(self.spectrum, SpectrumRead):
            spectrum = self.spectrum.to_dict()
        else:
            spectrum = self.spectrum

        time_series: dict[str, Any] | None | Unset
        if isinstance(self.time_series, Unset):
            time_series = UNSET
        elif isinstance(self.time_series, SeriesRead):
            time_series = self.time_series.to_dict()
        else:
            time_series = self.time_series

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "kind": kind,
            }
        )
        if lines is not UNSET:
            field_dict["lines"] = lines
        if spectrum is not UNSET:
            field_dict["spectrum"] = spectrum
        if time_series is not UNSET:
            field_dict["time_series"] = time_series

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.lines_read import LinesRead
        from ..models.series_read import SeriesRead
        from ..models.spectrum_read import SpectrumRead

        d = dict(src_dict)
        kind = d.pop("kind")

        def _parse_lines(data: object) -> LinesRead | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                lines_type_0 = LinesRead.from_dict(data)

                return lines_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LinesRead | None | Unset, data)

        lines = _parse_lines(d.pop("lines", UNSET))

        def _parse_spectrum(data: object) -> None | SpectrumRead | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                spectrum_type_0 = SpectrumRead.from_dict(data)

                return spectrum_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpectrumRead | Unset, data)

        spectrum = _parse_spectrum(d.pop("spectrum", UNSET))

        def _parse_time_series(data: object) -> None | SeriesRead | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                time_series_type_0 = SeriesRead.from_dict(data)

                return time_series_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SeriesRead | Unset, data)

        time_series = _parse_time_series(d.pop("time_series", UNSET))

        evaluate_read = cls(
            kind=kind,
            lines=lines,
            spectrum=spectrum,
            time_series=time_series,
        )

        evaluate_read.additional_properties = d
        return evaluate_read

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
