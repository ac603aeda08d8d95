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

from ..models.continuous_spectrum_sent_form import ContinuousSpectrumSentForm
from ..models.continuous_spectrum_sent_interpolation import (
    ContinuousSpectrumSentInterpolation,
)
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.continuous_spectrum_sent_variation_type_0 import (
        ContinuousSpectrumSentVariationType0,
    )


T = TypeVar("T", bound="ContinuousSpectrumSent")


@_attrs_define
class ContinuousSpectrumSent:
    """``continuous_spectrum``: Continuous spectrum of one axis (§6.3.1.2(2), §9.2).

    Attributes:
        kind (Literal['continuous_spectrum']): the representation kind (the discriminator)
        axis (str): component
        unit (str): unit of the disturbance
        form (ContinuousSpectrumSentForm): 'psd' [unit²/Hz], 'narrowband_rms' [unit rms per Δf] or 'amplitude_phase'
            [unit 0-p per Δf]
        freq_hz (list[float]): list: frequencies f_i [Hz], >= 0, increasing
        values (list[float]): list: values in the form's quantity
        version (int | Unset): layout of the object Default: 1.
        delta_f_hz (float | None | Unset): bin width Δf [Hz] (null for a PSD)
        phase_rad (list[float] | None | Unset): list or null: ∠Y(f_i) [rad] (amplitude_phase only)
        interpolation (ContinuousSpectrumSentInterpolation | Unset): 'linear' or 'log-log' between the f_i Default:
            ContinuousSpectrumSentInterpolation.LINEAR.
        variation (ContinuousSpectrumSentVariationType0 | None | Unset): variation record or null
    """

    kind: Literal["continuous_spectrum"]
    axis: str
    unit: str
    form: ContinuousSpectrumSentForm
    freq_hz: list[float]
    values: list[float]
    version: int | Unset = 1
    delta_f_hz: float | None | Unset = UNSET
    phase_rad: list[float] | None | Unset = UNSET
    interpolation: ContinuousSpectrumSentInterpolation | Unset = (
        ContinuousSpectrumSentInterpolation.LINEAR
    )
    variation: ContinuousSpectrumSentVariationType0 | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.continuous_spectrum_sent_variation_type_0 import (
            ContinuousSpectrumSentVariationType0,
        )

        kind = self.kind

        axis = self.axis

        unit = self.unit

        form = self.form.value

        freq_hz = self.freq_hz

        values = self.values

        version = self.version

        delta_f_hz: float | None | Unset
        if isinstance(self.delta_f_hz, Unset):
            delta_f_hz = UNSET
        else:
            delta_f_hz = self.delta_f_hz

        phase_rad: list[float] | None | Unset
        if isinstance(self.phase_rad, Unset):
            phase_rad = UNSET
        elif isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        interpolation: str | Unset = UNSET
        if not isinstance(self.interpolation, Unset):
            interpolation = self.interpolation.value

        variation: dict[str, Any] | None | Unset
        if isinstance(self.variation, Unset):
            variation = UNSET
        elif isinstance(self.variation, ContinuousSpectrumSentVariationType0):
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
                "freq_hz": freq_hz,
                "values": values,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if delta_f_hz is not UNSET:
            field_dict["delta_f_hz"] = delta_f_hz
        if phase_rad is not UNSET:
            field_dict["phase_rad"] = phase_rad
        if interpolation is not UNSET:
            field_dict["interpolation"] = interpolation
        if variation is not UNSET:
            field_dict["variation"] = variation

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.continuous_spectrum_sent_variation_type_0 import (
            ContinuousSpectrumSentVariationType0,
        )

        d = dict(src_dict)
        kind = cast(Literal["continuous_spectrum"], d.pop("kind"))
        if kind != "continuous_spectrum":
            raise ValueError(
                f"kind must match const 'continuous_spectrum', got '{kind}'"
            )

        axis = d.pop("axis")

        unit = d.pop("unit")

        form = ContinuousSpectrumSentForm(d.pop("form"))

        freq_hz = cast(list[float], d.pop("freq_hz"))

        values = cast(list[float], d.pop("values"))

        version = d.pop("version", UNSET)

        def _parse_delta_f_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz", UNSET))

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

        _interpolation = d.pop("interpolation", UNSET)
        interpolation: ContinuousSpectrumSentInterpolation | Unset
        if isinstance(_interpolation, Unset):
            interpolation = UNSET
        else:
            interpolation = ContinuousSpectrumSentInterpolation(_interpolation)

        def _parse_variation(
            data: object,
        ) -> ContinuousSpectrumSentVariationType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = ContinuousSpectrumSentVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ContinuousSpectrumSentVariationType0 | None | Unset, data)

        variation = _parse_variation(d.pop("variation", UNSET))

        continuous_spectrum_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            form=form,
            freq_hz=freq_hz,
            values=values,
            version=version,
            delta_f_hz=delta_f_hz,
            phase_rad=phase_rad,
            interpolation=interpolation,
            variation=variation,
        )

        return continuous_spectrum_sent
