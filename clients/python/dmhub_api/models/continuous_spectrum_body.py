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

from ..models.continuous_spectrum_body_form import ContinuousSpectrumBodyForm
from ..models.continuous_spectrum_body_interpolation import (
    ContinuousSpectrumBodyInterpolation,
)

if TYPE_CHECKING:
    from ..models.continuous_spectrum_body_variation_type_0 import (
        ContinuousSpectrumBodyVariationType0,
    )


T = TypeVar("T", bound="ContinuousSpectrumBody")


@_attrs_define
class ContinuousSpectrumBody:
    """``continuous_spectrum``: Continuous spectrum of one axis (§6.3.1.2(2), §9.2).

    Attributes:
        kind (Literal['continuous_spectrum']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component
        unit (str): unit of the disturbance
        form (ContinuousSpectrumBodyForm): 'psd' [unit²/Hz], 'narrowband_rms' [unit rms per Δf] or 'amplitude_phase'
            [unit 0-p per Δf]
        freq_hz (list[float]): list: frequencies f_i [Hz], >= 0, increasing
        values (list[float]): list: values in the form's quantity
        delta_f_hz (float | None): bin width Δf [Hz] (null for a PSD)
        phase_rad (list[float] | None): list or null: ∠Y(f_i) [rad] (amplitude_phase only)
        interpolation (ContinuousSpectrumBodyInterpolation): 'linear' or 'log-log' between the f_i Default:
            ContinuousSpectrumBodyInterpolation.LINEAR.
        variation (ContinuousSpectrumBodyVariationType0 | None): variation record or null
    """

    kind: Literal["continuous_spectrum"]
    axis: str
    unit: str
    form: ContinuousSpectrumBodyForm
    freq_hz: list[float]
    values: list[float]
    delta_f_hz: float | None
    phase_rad: list[float] | None
    variation: ContinuousSpectrumBodyVariationType0 | None
    version: int = 1
    interpolation: ContinuousSpectrumBodyInterpolation = (
        ContinuousSpectrumBodyInterpolation.LINEAR
    )

    def to_dict(self) -> dict[str, Any]:
        from ..models.continuous_spectrum_body_variation_type_0 import (
            ContinuousSpectrumBodyVariationType0,
        )

        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        form = self.form.value

        freq_hz = self.freq_hz

        values = self.values

        delta_f_hz: float | None
        delta_f_hz = self.delta_f_hz

        phase_rad: list[float] | None
        if isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        interpolation = self.interpolation.value

        variation: dict[str, Any] | None
        if isinstance(self.variation, ContinuousSpectrumBodyVariationType0):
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
                "form": form,
                "freq_hz": freq_hz,
                "values": values,
                "delta_f_hz": delta_f_hz,
                "phase_rad": phase_rad,
                "interpolation": interpolation,
                "variation": variation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.continuous_spectrum_body_variation_type_0 import (
            ContinuousSpectrumBodyVariationType0,
        )

        d = dict(src_dict)
        kind = cast(Literal["continuous_spectrum"], d.pop("kind"))
        if kind != "continuous_spectrum":
            raise ValueError(
                f"kind must match const 'continuous_spectrum', got '{kind}'"
            )

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        form = ContinuousSpectrumBodyForm(d.pop("form"))

        freq_hz = cast(list[float], d.pop("freq_hz"))

        values = cast(list[float], d.pop("values"))

        def _parse_delta_f_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz"))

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

        interpolation = ContinuousSpectrumBodyInterpolation(d.pop("interpolation"))

        def _parse_variation(
            data: object,
        ) -> ContinuousSpectrumBodyVariationType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = ContinuousSpectrumBodyVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ContinuousSpectrumBodyVariationType0 | None, data)

        variation = _parse_variation(d.pop("variation"))

        continuous_spectrum_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            form=form,
            freq_hz=freq_hz,
            values=values,
            delta_f_hz=delta_f_hz,
            phase_rad=phase_rad,
            interpolation=interpolation,
            variation=variation,
        )

        return continuous_spectrum_body
