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

from ..models.ideal_waveform_model_body_output import IdealWaveformModelBodyOutput
from ..models.ideal_waveform_model_body_shape import IdealWaveformModelBodyShape

T = TypeVar("T", bound="IdealWaveformModelBody")


@_attrs_define
class IdealWaveformModelBody:
    """``ideal_waveform``: Ideal waveform approximation (§6.3.2 <理想波形近似表現>, fig. 9.2-3).

    Attributes:
        kind (Literal['ideal_waveform']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component
        unit (str): unit of the torque/force
        shape (IdealWaveformModelBodyShape): 'step', 'impulse', 'ramp', 'rectangular' or 'trapezoidal' (fig. 9.2-3)
        amplitude (float | None): a: step [unit], impulse [unit s], ramp [unit/s] (transients only)
        onset_s (float): t_0 [s] of a transient Default: 0.0.
        pulse_width_s (float | None): impulse sampling width [s] or null
        h_m (float | None): plateau h_M of the momentum profile [unit s]
        tau_m_s (float | None): τ_M [s]
        tau_0_s (float | None): rise/fall time τ_0 [s] (trapezoidal)
        period_s (float | None): T [s]
        output (IdealWaveformModelBodyOutput): 'torque' (dh_D/dt) or 'angular_momentum' (h_D) Default:
            IdealWaveformModelBodyOutput.TORQUE.
    """

    kind: Literal["ideal_waveform"]
    axis: str
    unit: str
    shape: IdealWaveformModelBodyShape
    amplitude: float | None
    pulse_width_s: float | None
    h_m: float | None
    tau_m_s: float | None
    tau_0_s: float | None
    period_s: float | None
    version: int = 1
    onset_s: float = 0.0
    output: IdealWaveformModelBodyOutput = IdealWaveformModelBodyOutput.TORQUE

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        shape = self.shape.value

        amplitude: float | None
        amplitude = self.amplitude

        onset_s = self.onset_s

        pulse_width_s: float | None
        pulse_width_s = self.pulse_width_s

        h_m: float | None
        h_m = self.h_m

        tau_m_s: float | None
        tau_m_s = self.tau_m_s

        tau_0_s: float | None
        tau_0_s = self.tau_0_s

        period_s: float | None
        period_s = self.period_s

        output = self.output.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "shape": shape,
                "amplitude": amplitude,
                "onset_s": onset_s,
                "pulse_width_s": pulse_width_s,
                "h_m": h_m,
                "tau_m_s": tau_m_s,
                "tau_0_s": tau_0_s,
                "period_s": period_s,
                "output": output,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["ideal_waveform"], d.pop("kind"))
        if kind != "ideal_waveform":
            raise ValueError(f"kind must match const 'ideal_waveform', got '{kind}'")

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        shape = IdealWaveformModelBodyShape(d.pop("shape"))

        def _parse_amplitude(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        amplitude = _parse_amplitude(d.pop("amplitude"))

        onset_s = d.pop("onset_s")

        def _parse_pulse_width_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        pulse_width_s = _parse_pulse_width_s(d.pop("pulse_width_s"))

        def _parse_h_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        h_m = _parse_h_m(d.pop("h_m"))

        def _parse_tau_m_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        tau_m_s = _parse_tau_m_s(d.pop("tau_m_s"))

        def _parse_tau_0_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        tau_0_s = _parse_tau_0_s(d.pop("tau_0_s"))

        def _parse_period_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        period_s = _parse_period_s(d.pop("period_s"))

        output = IdealWaveformModelBodyOutput(d.pop("output"))

        ideal_waveform_model_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            shape=shape,
            amplitude=amplitude,
            onset_s=onset_s,
            pulse_width_s=pulse_width_s,
            h_m=h_m,
            tau_m_s=tau_m_s,
            tau_0_s=tau_0_s,
            period_s=period_s,
            output=output,
        )

        return ideal_waveform_model_body
