from __future__ import annotations

from collections.abc import Mapping
from typing import (
    TYPE_CHECKING,
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..models.line_spectrum_body_amplitude_meaning import (
    LineSpectrumBodyAmplitudeMeaning,
)

if TYPE_CHECKING:
    from ..models.line_spectrum_body_variation_type_0 import (
        LineSpectrumBodyVariationType0,
    )


T = TypeVar("T", bound="LineSpectrumBody")


@_attrs_define
class LineSpectrumBody:
    """``line_spectrum``: Line spectrum of one axis, T_D(t) = Σ A_k sin(2π f_k t + φ_k) (§6.3.1.2(1), eq. 6.3.1.2-1).

    Attributes:
        kind (Literal['line_spectrum']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component (Fx … Mz)
        unit (str): unit of the disturbance (N, N m)
        freq_hz (list[float]): list: line frequencies f_k [Hz], > 0, increasing
        amplitude (list[float]): list: A_k [unit] in the sense of amplitude_meaning
        amplitude_meaning (LineSpectrumBodyAmplitudeMeaning): '0-p worst window', '3sigma' or 'rms' (§6.3.1.2(1))
        phase_rad (list[float] | None): list or null: φ_k [rad] of A_k sin(2π f_k t + φ_k)
        labels (list[str]): list of strings (may be empty): 1N, cage …
        variation (LineSpectrumBodyVariationType0 | None): variation record or null
    """

    kind: Literal["line_spectrum"]
    axis: str
    unit: str
    freq_hz: list[float]
    amplitude: list[float]
    amplitude_meaning: LineSpectrumBodyAmplitudeMeaning
    phase_rad: list[float] | None
    labels: list[str]
    variation: LineSpectrumBodyVariationType0 | None
    version: int = 1

    def to_dict(self) -> dict[str, Any]:
        from ..models.line_spectrum_body_variation_type_0 import (
            LineSpectrumBodyVariationType0,
        )

        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        freq_hz = self.freq_hz

        amplitude = self.amplitude

        amplitude_meaning = self.amplitude_meaning.value

        phase_rad: list[float] | None
        if isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        labels = self.labels

        variation: dict[str, Any] | None
        if isinstance(self.variation, LineSpectrumBodyVariationType0):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "freq_hz": freq_hz,
                "amplitude": amplitude,
                "amplitude_meaning": amplitude_meaning,
                "phase_rad": phase_rad,
                "labels": labels,
                "variation": variation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.line_spectrum_body_variation_type_0 import (
            LineSpectrumBodyVariationType0,
        )

        d = dict(src_dict)
        kind = cast(Literal["line_spectrum"], d.pop("kind"))
        if kind != "line_spectrum":
            raise ValueError(f"kind must match const 'line_spectrum', got '{kind}'")

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        freq_hz = cast(list[float], d.pop("freq_hz"))

        amplitude = cast(list[float], d.pop("amplitude"))

        amplitude_meaning = LineSpectrumBodyAmplitudeMeaning(d.pop("amplitude_meaning"))

        def _parse_phase_rad(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad"))

        labels = cast(list[str], d.pop("labels"))

        def _parse_variation(data: object) -> LineSpectrumBodyVariationType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = LineSpectrumBodyVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LineSpectrumBodyVariationType0 | None, data)

        variation = _parse_variation(d.pop("variation"))

        line_spectrum_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            freq_hz=freq_hz,
            amplitude=amplitude,
            amplitude_meaning=amplitude_meaning,
            phase_rad=phase_rad,
            labels=labels,
            variation=variation,
        )

        return line_spectrum_body
