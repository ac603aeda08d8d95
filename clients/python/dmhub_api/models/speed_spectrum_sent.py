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

from ..models.speed_spectrum_sent_form import SpeedSpectrumSentForm
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.speed_spectrum_sent_variation_type_0 import (
        SpeedSpectrumSentVariationType0,
    )


T = TypeVar("T", bound="SpeedSpectrumSent")


@_attrs_define
class SpeedSpectrumSent:
    """``speed_spectrum``: Speed-dependent continuous spectrum of one axis: one spectrum per measured speed — the
    continuous     spectrum of §6.3.1.2(2) / §9.2 at each speed of a waterfall (§10.1.3.1, fig. 9.2-2).

        Attributes:
            kind (Literal['speed_spectrum']): the representation kind (the discriminator)
            axis (str): component
            unit (str): unit of the disturbance
            form (SpeedSpectrumSentForm): 'psd' [unit²/Hz] or 'narrowband_rms' [unit rms per Δf]: the quantity of values
            speeds_rad_s (list[float]): list: the measured speeds Ω_j [rad/s], >= 0, increasing
            freq_hz (list[float]): list: frequencies f_i [Hz], >= 0, increasing, shared by every speed
            values (list[list[float]]): list of rows, one per speed (n_speed × n_freq), in the form's quantity [(unit)²/Hz
                (psd) or unit rms per Δf (narrowband_rms)]; between two speeds each bin is interpolated linearly in PSD / rms²,
                outside them the model is not defined
            version (int | Unset): layout of the object Default: 1.
            delta_f_hz (float | None | Unset): bin width Δf [Hz] (null for a PSD)
            sources (list[str] | Unset): list of strings, one per speed (may be empty): the run id or speed bin of each row
            variation (None | SpeedSpectrumSentVariationType0 | Unset): variation record or null
    """

    kind: Literal["speed_spectrum"]
    axis: str
    unit: str
    form: SpeedSpectrumSentForm
    speeds_rad_s: list[float]
    freq_hz: list[float]
    values: list[list[float]]
    version: int | Unset = 1
    delta_f_hz: float | None | Unset = UNSET
    sources: list[str] | Unset = UNSET
    variation: None | SpeedSpectrumSentVariationType0 | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.speed_spectrum_sent_variation_type_0 import (
            SpeedSpectrumSentVariationType0,
        )

        kind = self.kind

        axis = self.axis

        unit = self.unit

        form = self.form.value

        speeds_rad_s = self.speeds_rad_s

        freq_hz = self.freq_hz

        values = []
        for values_item_data in self.values:
            values_item = values_item_data

            values.append(values_item)

        version = self.version

        delta_f_hz: float | None | Unset
        if isinstance(self.delta_f_hz, Unset):
            delta_f_hz = UNSET
        else:
            delta_f_hz = self.delta_f_hz

        sources: list[str] | Unset = UNSET
        if not isinstance(self.sources, Unset):
            sources = self.sources

        variation: dict[str, Any] | None | Unset
        if isinstance(self.variation, Unset):
            variation = UNSET
        elif isinstance(self.variation, SpeedSpectrumSentVariationType0):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "form": form,
                "speeds_rad_s": speeds_rad_s,
                "freq_hz": freq_hz,
                "values": values,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if delta_f_hz is not UNSET:
            field_dict["delta_f_hz"] = delta_f_hz
        if sources is not UNSET:
            field_dict["sources"] = sources
        if variation is not UNSET:
            field_dict["variation"] = variation

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.speed_spectrum_sent_variation_type_0 import (
            SpeedSpectrumSentVariationType0,
        )

        d = dict(src_dict)
        kind = cast(Literal["speed_spectrum"], d.pop("kind"))
        if kind != "speed_spectrum":
            raise ValueError(f"kind must match const 'speed_spectrum', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        form = SpeedSpectrumSentForm(d.pop("form"))

        speeds_rad_s = cast(list[float], d.pop("speeds_rad_s"))

        freq_hz = cast(list[float], d.pop("freq_hz"))

        values = []
        _values = d.pop("values")
        for values_item_data in _values:
            values_item = cast(list[float], values_item_data)

            values.append(values_item)

        version = d.pop("version", UNSET)

        def _parse_delta_f_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz", UNSET))

        sources = cast(list[str], d.pop("sources", UNSET))

        def _parse_variation(
            data: object,
        ) -> None | SpeedSpectrumSentVariationType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = SpeedSpectrumSentVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpeedSpectrumSentVariationType0 | Unset, data)

        variation = _parse_variation(d.pop("variation", UNSET))

        speed_spectrum_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            form=form,
            speeds_rad_s=speeds_rad_s,
            freq_hz=freq_hz,
            values=values,
            version=version,
            delta_f_hz=delta_f_hz,
            sources=sources,
            variation=variation,
        )

        return speed_spectrum_sent
