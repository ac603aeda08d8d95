from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..models.ideal_waveform_model_sent_output import IdealWaveformModelSentOutput
from ..models.ideal_waveform_model_sent_shape import IdealWaveformModelSentShape
from ..types import UNSET, Unset

T = TypeVar("T", bound="IdealWaveformModelSent")


@_attrs_define
class IdealWaveformModelSent:
    """``ideal_waveform``: Ideal waveform approximation (§6.3.2 <理想波形近似表現>, fig. 9.2-3).

    Attributes:
        kind (Literal['ideal_waveform']): the representation kind (the discriminator)
        axis (str): component
        unit (str): unit of the torque/force
        shape (IdealWaveformModelSentShape): 'step', 'impulse', 'ramp', 'rectangular' or 'trapezoidal' (fig. 9.2-3)
        version (int | Unset): layout of the object Default: 1.
        amplitude (float | None | Unset): a: step [unit], impulse [unit s], ramp [unit/s] (transients only)
        onset_s (float | Unset): t_0 [s] of a transient Default: 0.0.
        pulse_width_s (float | None | Unset): impulse sampling width [s] or null
        h_m (float | None | Unset): plateau h_M of the momentum profile [unit s]
        tau_m_s (float | None | Unset): τ_M [s]
        tau_0_s (float | None | Unset): rise/fall time τ_0 [s] (trapezoidal)
        period_s (float | None | Unset): T [s]
        output (IdealWaveformModelSentOutput | Unset): 'torque' (dh_D/dt) or 'angular_momentum' (h_D) Default:
            IdealWaveformModelSentOutput.TORQUE.
    """

    kind: Literal["ideal_waveform"]
    axis: str
    unit: str
    shape: IdealWaveformModelSentShape
    version: int | Unset = 1
    amplitude: float | None | Unset = UNSET
    onset_s: float | Unset = 0.0
    pulse_width_s: float | None | Unset = UNSET
    h_m: float | None | Unset = UNSET
    tau_m_s: float | None | Unset = UNSET
    tau_0_s: float | None | Unset = UNSET
    period_s: float | None | Unset = UNSET
    output: IdealWaveformModelSentOutput | Unset = IdealWaveformModelSentOutput.TORQUE

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        shape = self.shape.value

        version = self.version

        amplitude: float | None | Unset
        if isinstance(self.amplitude, Unset):
            amplitude = UNSET
        else:
            amplitude = self.amplitude

        onset_s = self.onset_s

        pulse_width_s: float | None | Unset
        if isinstance(self.pulse_width_s, Unset):
            pulse_width_s = UNSET
        else:
            pulse_width_s = self.pulse_width_s

        h_m: float | None | Unset
        if isinstance(self.h_m, Unset):
            h_m = UNSET
        else:
            h_m = self.h_m

        tau_m_s: float | None | Unset
        if isinstance(self.tau_m_s, Unset):
            tau_m_s = UNSET
        else:
            tau_m_s = self.tau_m_s

        tau_0_s: float | None | Unset
        if isinstance(self.tau_0_s, Unset):
            tau_0_s = UNSET
        else:
            tau_0_s = self.tau_0_s

        period_s: float | None | Unset
        if isinstance(self.period_s, Unset):
            period_s = UNSET
        else:
            period_s = self.period_s

        output: str | Unset = UNSET
        if not isinstance(self.output, Unset):
            output = self.output.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "shape": shape,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if amplitude is not UNSET:
            field_dict["amplitude"] = amplitude
        if onset_s is not UNSET:
            field_dict["onset_s"] = onset_s
        if pulse_width_s is not UNSET:
            field_dict["pulse_width_s"] = pulse_width_s
        if h_m is not UNSET:
            field_dict["h_m"] = h_m
        if tau_m_s is not UNSET:
            field_dict["tau_m_s"] = tau_m_s
        if tau_0_s is not UNSET:
            field_dict["tau_0_s"] = tau_0_s
        if period_s is not UNSET:
            field_dict["period_s"] = period_s
        if output is not UNSET:
            field_dict["output"] = output

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["ideal_waveform"], d.pop("kind"))
        if kind != "ideal_waveform":
            raise ValueError(f"kind must match const 'ideal_waveform', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        shape = IdealWaveformModelSentShape(d.pop("shape"))

        version = d.pop("version", UNSET)

        def _parse_amplitude(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        amplitude = _parse_amplitude(d.pop("amplitude", UNSET))

        onset_s = d.pop("onset_s", UNSET)

        def _parse_pulse_width_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        pulse_width_s = _parse_pulse_width_s(d.pop("pulse_width_s", UNSET))

        def _parse_h_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        h_m = _parse_h_m(d.pop("h_m", UNSET))

        def _parse_tau_m_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tau_m_s = _parse_tau_m_s(d.pop("tau_m_s", UNSET))

        def _parse_tau_0_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tau_0_s = _parse_tau_0_s(d.pop("tau_0_s", UNSET))

        def _parse_period_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        period_s = _parse_period_s(d.pop("period_s", UNSET))

        _output = d.pop("output", UNSET)
        output: IdealWaveformModelSentOutput | Unset
        if isinstance(_output, Unset):
            output = UNSET
        else:
            output = IdealWaveformModelSentOutput(_output)

        ideal_waveform_model_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            shape=shape,
            version=version,
            amplitude=amplitude,
            onset_s=onset_s,
            pulse_width_s=pulse_width_s,
            h_m=h_m,
            tau_m_s=tau_m_s,
            tau_0_s=tau_0_s,
            period_s=period_s,
            output=output,
        )

        return ideal_waveform_model_sent
