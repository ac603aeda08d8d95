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

from ..models.line_spectrum_sent_amplitude_meaning import (
    LineSpectrumSentAmplitudeMeaning,
)
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.line_spectrum_sent_variation_type_0 import (
        LineSpectrumSentVariationType0,
    )


T = TypeVar("T", bound="LineSpectrumSent")


@_attrs_define
class LineSpectrumSent:
    """``line_spectrum``: Line spectrum of one axis, T_D(t) = Σ A_k sin(2π f_k t + φ_k) (§6.3.1.2(1), eq. 6.3.1.2-1).

    Attributes:
        kind (Literal['line_spectrum']): the representation kind (the discriminator)
        axis (str): component (Fx … Mz)
        unit (str): unit of the disturbance (N, N m)
        freq_hz (list[float]): list: line frequencies f_k [Hz], > 0, increasing
        amplitude (list[float]): list: A_k [unit] in the sense of amplitude_meaning
        amplitude_meaning (LineSpectrumSentAmplitudeMeaning): '0-p worst window', '3sigma' or 'rms' (§6.3.1.2(1))
        version (int | Unset): layout of the object Default: 1.
        phase_rad (list[float] | None | Unset): list or null: φ_k [rad] of A_k sin(2π f_k t + φ_k)
        labels (list[str] | Unset): list of strings (may be empty): 1N, cage …
        variation (LineSpectrumSentVariationType0 | None | Unset): variation record or null
    """

    kind: Literal["line_spectrum"]
    axis: str
    unit: str
    freq_hz: list[float]
    amplitude: list[float]
    amplitude_meaning: LineSpectrumSentAmplitudeMeaning
    version: int | Unset = 1
    phase_rad: list[float] | None | Unset = UNSET
    labels: list[str] | Unset = UNSET
    variation: LineSpectrumSentVariationType0 | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.line_spectrum_sent_variation_type_0 import (
            LineSpectrumSentVariationType0,
        )

        kind = self.kind

        axis = self.axis

        unit = self.unit

        freq_hz = self.freq_hz

        amplitude = self.amplitude

        amplitude_meaning = self.amplitude_meaning.value

        version = self.version

        phase_rad: list[float] | None | Unset
        if isinstance(self.phase_rad, Unset):
            phase_rad = UNSET
        elif isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        labels: list[str] | Unset = UNSET
        if not isinstance(self.labels, Unset):
            labels = self.labels

        variation: dict[str, Any] | None | Unset
        if isinstance(self.variation, Unset):
            variation = UNSET
        elif isinstance(self.variation, LineSpectrumSentVariationType0):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "freq_hz": freq_hz,
                "amplitude": amplitude,
                "amplitude_meaning": amplitude_meaning,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if phase_rad is not UNSET:
            field_dict["phase_rad"] = phase_rad
        if labels is not UNSET:
            field_dict["labels"] = labels
        if variation is not UNSET:
            field_dict["variation"] = variation

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.line_spectrum_sent_variation_type_0 import (
            LineSpectrumSentVariationType0,
        )

        d = dict(src_dict)
        kind = cast(Literal["line_spectrum"], d.pop("kind"))
        if kind != "line_spectrum":
            raise ValueError(f"kind must match const 'line_spectrum', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        freq_hz = cast(list[float], d.pop("freq_hz"))

        amplitude = cast(list[float], d.pop("amplitude"))

        amplitude_meaning = LineSpectrumSentAmplitudeMeaning(d.pop("amplitude_meaning"))

        version = d.pop("version", UNSET)

        def _parse_phase_rad(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad", UNSET))

        labels = cast(list[str], d.pop("labels", UNSET))

        def _parse_variation(
            data: object,
        ) -> LineSpectrumSentVariationType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = LineSpectrumSentVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LineSpectrumSentVariationType0 | None | Unset, data)

        variation = _parse_variation(d.pop("variation", UNSET))

        line_spectrum_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            freq_hz=freq_hz,
            amplitude=amplitude,
            amplitude_meaning=amplitude_meaning,
            version=version,
            phase_rad=phase_rad,
            labels=labels,
            variation=variation,
        )

        return line_spectrum_sent
