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

from ..models.speed_spectrum_body_form import SpeedSpectrumBodyForm

if TYPE_CHECKING:
    from ..models.speed_spectrum_body_variation_type_0 import (
        SpeedSpectrumBodyVariationType0,
    )


T = TypeVar("T", bound="SpeedSpectrumBody")


@_attrs_define
class SpeedSpectrumBody:
    """``speed_spectrum``: Speed-dependent continuous spectrum of one axis: one spectrum per measured speed — the
    continuous     spectrum of §6.3.1.2(2) / §9.2 at each speed of a waterfall (§10.1.3.1, fig. 9.2-2).

        Attributes:
            kind (Literal['speed_spectrum']): the representation kind (the discriminator)
            version (int): layout of the object Default: 1.
            axis (str): component
            unit (str): unit of the disturbance
            form (SpeedSpectrumBodyForm): 'psd' [unit²/Hz] or 'narrowband_rms' [unit rms per Δf]: the quantity of values
            speeds_rad_s (list[float]): list: the measured speeds Ω_j [rad/s], >= 0, increasing
            freq_hz (list[float]): list: frequencies f_i [Hz], >= 0, increasing, shared by every speed
            values (list[list[float]]): list of rows, one per speed (n_speed × n_freq), in the form's quantity [(unit)²/Hz
                (psd) or unit rms per Δf (narrowband_rms)]; between two speeds each bin is interpolated linearly in PSD / rms²,
                outside them the model is not defined
            delta_f_hz (float | None): bin width Δf [Hz] (null for a PSD)
            sources (list[str]): list of strings, one per speed (may be empty): the run id or speed bin of each row
            variation (None | SpeedSpectrumBodyVariationType0): variation record or null
    """

    kind: Literal["speed_spectrum"]
    axis: str
    unit: str
    form: SpeedSpectrumBodyForm
    speeds_rad_s: list[float]
    freq_hz: list[float]
    values: list[list[float]]
    delta_f_hz: float | None
    sources: list[str]
    variation: None | SpeedSpectrumBodyVariationType0
    version: int = 1

    def to_dict(self) -> dict[str, Any]:
        from ..models.speed_spectrum_body_variation_type_0 import (
            SpeedSpectrumBodyVariationType0,
        )

        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        form = self.form.value

        speeds_rad_s = self.speeds_rad_s

        freq_hz = self.freq_hz

        values = []
        for values_item_data in self.values:
            values_item = values_item_data

            values.append(values_item)

        delta_f_hz: float | None
        delta_f_hz = self.delta_f_hz

        sources = self.sources

        variation: dict[str, Any] | None
        if isinstance(self.variation, SpeedSpectrumBodyVariationType0):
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
                "speeds_rad_s": speeds_rad_s,
                "freq_hz": freq_hz,
                "values": values,
                "delta_f_hz": delta_f_hz,
                "sources": sources,
                "variation": variation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.speed_spectrum_body_variation_type_0 import (
            SpeedSpectrumBodyVariationType0,
        )

        d = dict(src_dict)
        kind = cast(Literal["speed_spectrum"], d.pop("kind"))
        if kind != "speed_spectrum":
            raise ValueError(f"kind must match const 'speed_spectrum', got '{kind}'")

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        form = SpeedSpectrumBodyForm(d.pop("form"))

        speeds_rad_s = cast(list[float], d.pop("speeds_rad_s"))

        freq_hz = cast(list[float], d.pop("freq_hz"))

        values = []
        _values = d.pop("values")
        for values_item_data in _values:
            values_item = cast(list[float], values_item_data)

            values.append(values_item)

        def _parse_delta_f_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz"))

        sources = cast(list[str], d.pop("sources"))

        def _parse_variation(data: object) -> None | SpeedSpectrumBodyVariationType0:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = SpeedSpectrumBodyVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpeedSpectrumBodyVariationType0, data)

        variation = _parse_variation(d.pop("variation"))

        speed_spectrum_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            form=form,
            speeds_rad_s=speeds_rad_s,
            freq_hz=freq_hz,
            values=values,
            delta_f_hz=delta_f_hz,
            sources=sources,
            variation=variation,
        )

        return speed_spectrum_body
