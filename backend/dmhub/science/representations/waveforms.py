"""Time-domain waveforms (§6.3.2): the ideal waveforms of fig. 9.2-3 (step a·h(t), impulse a·δ(t), ramp a·t,
rectangular and trapezoidal h_D; the torque is dh_D/dt) and a measured waveform with its max and max
rate of change (§6.3.2 <擾乱時間波形>).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.dynamics.stepper import ideal_waveform, ideal_waveform_fourier
from dmhub.science.representations.adapters import spectrum_from_psd
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    _grid,
    convert_lines,
)
from dmhub.science.representations.line_based import LineBased, _n_samples
from dmhub.science.representations.quantities import (
    BIN_QUANTITY_KINDS,
    GRID_RTOL,
    IDEAL_SHAPES,
    BinQuantityKind,
    IdealOutput,
    IdealShape,
    LineQuantityKind,
    SpectralQuantity,
    _same_df,
)
from dmhub.science.representations.schema import SCHEMA_VERSION, JsonFields
from dmhub.science.spectra import psd_welch
from dmhub.science.validate import (
    check_choice,
    check_finite,
    check_name,
    check_non_negative,
    check_positive,
    float_tuple,
)


def _momentum_unit(unit: str) -> str:
    return f"{unit} s"


@dataclass(frozen=True)
class IdealWaveformModel(LineBased, JsonFields):
    """Ideal waveform approximation (§6.3.2 <理想波形近似表現>, fig. 9.2-3).

    Transients (``amplitude`` = a, ``onset_s`` = t_0, ``unit`` the unit of f):

    * ``"step"`` f(t) = a·h(t − t_0) [a in unit], with h(0) = 1;
    * ``"impulse"`` f(t) = a·δ(t − t_0) [a in unit·s]; sampled as a pulse of ``pulse_width_s`` (rounded to
      whole samples, at least one; default one sample) and height a / width, so that Σ f·Δt = a exactly;
    * ``"ramp"`` f(t) = a·(t − t_0)·h(t − t_0) [a in unit/s].

    Periodic momentum profiles (fig. 9.2-3; ``unit`` is the torque/force unit, h_D is in unit·s):

    * ``"rectangular"`` h_D = h_M for 0 ≤ t ≤ τ_M, 0 for τ_M < t < T, period T;
    * ``"trapezoidal"`` rise h_M·t/τ_0 on [0, τ_0), plateau h_M to τ_M, fall h_M(τ_M + τ_0 − t)/τ_0 to
      τ_M + τ_0, then 0 to T (the OCR garbles the intervals of fig. 9.2-3; this is the consistent reading,
      as in :mod:`dmhub.science.dynamics.stepper`).

    ``output`` selects the torque dh_D/dt (default) or the angular momentum h_D for the periodic shapes;
    their spectra are the Fourier lines at n/T (closed form, eq. 6.3.2-2 convention). Transients have no
    line spectrum or PSD and refuse those evaluations.
    """

    kind: ClassVar[str] = "ideal_waveform"

    axis: str
    unit: str
    shape: IdealShape
    amplitude: float | None = None
    onset_s: float = 0.0
    pulse_width_s: float | None = None
    h_m: float | None = None
    tau_m_s: float | None = None
    tau_0_s: float | None = None
    period_s: float | None = None
    output: IdealOutput = "torque"

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        check_choice("shape", self.shape, IDEAL_SHAPES)
        check_choice("output", self.output, ("torque", "angular_momentum"))
        object.__setattr__(self, "onset_s", check_non_negative("onset_s", self.onset_s))
        periodic_fields = {
            "h_m": self.h_m,
            "tau_m_s": self.tau_m_s,
            "tau_0_s": self.tau_0_s,
            "period_s": self.period_s,
        }
        if self.shape in ("step", "impulse", "ramp"):
            object.__setattr__(self, "amplitude", check_finite("amplitude", self.amplitude))
            given = [k for k, v in periodic_fields.items() if v is not None]
            if given:
                raise ValueError(f"{given} belong to the rectangular/trapezoidal shapes, not {self.shape!r}")
            if self.output != "torque":
                raise ValueError(f"output={self.output!r} applies to rectangular/trapezoidal shapes only")
            if self.pulse_width_s is not None:
                if self.shape != "impulse":
                    raise ValueError("pulse_width_s applies to the impulse only")
                object.__setattr__(self, "pulse_width_s", check_positive("pulse_width_s", self.pulse_width_s))
            return
        if self.amplitude is not None or self.pulse_width_s is not None:
            raise ValueError(
                f"amplitude / pulse_width_s do not apply to {self.shape!r}: give h_m, tau_m_s, period_s"
            )
        if self.onset_s != 0.0:
            raise ValueError(f"onset_s applies to transients; the {self.shape} profile starts at t = 0")
        for name in ("h_m", "tau_m_s", "period_s"):
            if periodic_fields[name] is None:
                raise ValueError(f"{name} is required for shape={self.shape!r}")
        object.__setattr__(self, "h_m", check_finite("h_m", self.h_m))
        object.__setattr__(self, "tau_m_s", check_positive("tau_m_s", self.tau_m_s))
        object.__setattr__(self, "period_s", check_positive("period_s", self.period_s))
        if self.shape == "trapezoidal":
            if self.tau_0_s is None:
                raise ValueError("tau_0_s (rise/fall time) is required for shape='trapezoidal'")
            object.__setattr__(self, "tau_0_s", check_positive("tau_0_s", self.tau_0_s))
        elif self.tau_0_s is not None:
            raise ValueError("tau_0_s applies to the trapezoidal shape only")
        ideal_waveform_fourier(self.shape, n_harmonics=1, **self._profile())  # type: ignore[arg-type]

    def _profile(self) -> dict[str, float]:
        assert self.h_m is not None and self.tau_m_s is not None and self.period_s is not None
        return {
            "h_m_n_m_s": self.h_m,
            "tau_m_s": self.tau_m_s,
            "period_s": self.period_s,
            "tau_0_s": 0.0 if self.tau_0_s is None else self.tau_0_s,
        }

    @property
    def periodic(self) -> bool:
        return self.shape in ("rectangular", "trapezoidal")

    @property
    def output_unit(self) -> str:
        return _momentum_unit(self.unit) if self.output == "angular_momentum" else self.unit

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Fourier lines n/T ≤ ``f_max_hz`` (required: the rectangle's torque lines do not decay)."""
        if not self.periodic:
            raise ValueError(
                f"a {self.shape} is a transient: it has no line spectrum ({quantity}) or PSD; "
                "evaluate it as a time series"
            )
        if f_max_hz is None:
            raise ValueError("f_max_hz is required: the ideal waveform has infinitely many Fourier lines")
        assert self.period_s is not None
        n_harm = math.floor(check_positive("f_max_hz", f_max_hz) * self.period_s + 1e-9)
        if n_harm < 1:
            raise ValueError(f"f_max_hz={f_max_hz!r} is below the first line 1/T = {1 / self.period_s:g} Hz")
        fourier = ideal_waveform_fourier(self.shape, n_harmonics=n_harm, **self._profile())  # type: ignore[arg-type]
        if self.output == "torque":
            a, b, dc = fourier.torque_a_n, fourier.torque_b_n, 0.0
        else:
            a, b, dc = fourier.momentum_a_n, fourier.momentum_b_n, 0.5 * fourier.momentum_a0
        amp = np.hypot(a, b)
        keep = amp > 1e-12 * max(float(np.max(amp)), 1e-300)  # harmonics that vanish analytically
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.output_unit),
            freq_hz=fourier.freq_hz[keep],
            amplitude=amp[keep],
            phase_rad=np.arctan2(a, b)[keep],
            amplitude_meaning="0-p",
            dc_value=dc,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """Sampled waveform; the phase is fixed by the shape (``phase_seed`` must be ``None``)."""
        if phase_seed is not None:
            raise ValueError("an ideal waveform has no free phases: phase_seed does not apply")
        fs, n = _n_samples(fs_hz, duration_s)
        t = np.arange(n, dtype=np.float64) / fs
        note = ""
        if self.periodic:
            wave = ideal_waveform(self.shape, fs, n / fs, **self._profile())  # type: ignore[arg-type]
            data = wave.torque_n_m if self.output == "torque" else wave.angular_momentum_n_m_s
            if self.shape == "rectangular" and self.output == "torque":
                note = "torque impulses ±h_M sampled as one sample of height h_M·fs"
        else:
            a = float(self.amplitude or 0.0)
            shifted = t - self.onset_s
            if self.shape == "step":
                data = np.where(shifted >= -1e-12 / fs, a, 0.0)
            elif self.shape == "ramp":
                data = np.where(shifted >= 0.0, a * shifted, 0.0)
            else:
                width = 1.0 / fs if self.pulse_width_s is None else self.pulse_width_s
                n_width = max(1, round(width * fs))
                first = math.ceil(self.onset_s * fs - 1e-9)
                data = np.zeros(n, dtype=np.float64)
                data[first : first + n_width] = a * fs / n_width
                note = f"impulse of area {a:g} as a pulse of {n_width} sample(s) = {n_width / fs:g} s"
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.output_unit,
            fs_hz=fs,
            t0_s=0.0,
            data=np.asarray(data, dtype=np.float64),
            phase_source="none",
            source_kind=self.kind,
            note=note,
        )


@dataclass(frozen=True)
class MeasuredWaveform(JsonFields):
    """Disturbance time waveform at the interface (§6.3.2 <擾乱時間波形>), with its max and max rate.

    Spectra are Welch estimates (Hanning, 50 % overlap, segments of ``fs/Δf`` samples, App. VI.2); the
    time series is the record itself (no resampling).
    """

    kind: ClassVar[str] = "measured_waveform"

    axis: str
    unit: str
    fs_hz: float
    samples: tuple[float, ...]
    t0_s: float = 0.0

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        object.__setattr__(self, "fs_hz", check_positive("fs_hz", self.fs_hz))
        object.__setattr__(self, "t0_s", check_finite("t0_s", self.t0_s))
        object.__setattr__(self, "samples", float_tuple("samples", self.samples, min_size=2))

    @property
    def max_abs(self) -> float:
        """max |x| [unit]."""
        return float(np.max(np.abs(np.asarray(self.samples))))

    @property
    def max_rate_per_s(self) -> float:
        """max |Δx|·fs [unit/s] — the largest change between consecutive samples per second."""
        return float(np.max(np.abs(np.diff(np.asarray(self.samples))))) * self.fs_hz

    @property
    def duration_s(self) -> float:
        return len(self.samples) / self.fs_hz

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise ValueError(
            f"a measured waveform does not state lines ({quantity}): extract a line table with "
            "dmhub.science.lines.extract_lines and build a LineSpectrum"
        )

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Welch PSD / narrowband RMS with bins of ``delta_f_hz`` (segments of ``fs/Δf`` samples, which
        must be a whole number). ``freq_hz``, if given, must pick bins of that grid."""
        check_choice("quantity", quantity, BIN_QUANTITY_KINDS)
        if delta_f_hz is None:
            raise ValueError("a measured waveform's spectrum needs delta_f_hz, the Welch bin width [Hz]")
        df = check_positive("delta_f_hz", delta_f_hz)
        segment = round(self.fs_hz / df)
        if segment < 2 or not _same_df(self.fs_hz / segment, df, GRID_RTOL):
            raise ValueError(
                f"delta_f_hz={df:g} does not divide fs_hz={self.fs_hz:g} into whole segments "
                f"(nearest: {self.fs_hz / max(segment, 1):g} Hz)"
            )
        psd = psd_welch(np.asarray(self.samples), self.fs_hz, segment_samples=segment, unit=self.unit)
        spectrum = spectrum_from_psd(psd, axis=self.axis, quantity=quantity)
        if freq_hz is not None:
            grid = _grid(freq_hz)
            index = np.rint(grid / psd.df_hz).astype(np.int64)
            if np.any(np.abs(index * psd.df_hz - grid) > 1e-6 * psd.df_hz) or np.any(
                index >= psd.freq_hz.size
            ):
                raise ValueError(f"freq_hz must be bins of the Welch grid k·{psd.df_hz:g} Hz up to Nyquist")
            spectrum = replace(spectrum, freq_hz=psd.freq_hz[index], value=spectrum.value[index])
        return replace(spectrum, source_kind=self.kind)

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """The first ``duration_s`` of the record; ``fs_hz`` must be the record's (no resampling)."""
        if phase_seed is not None:
            raise ValueError("a measured waveform has no free phases: phase_seed does not apply")
        fs, n = _n_samples(fs_hz, duration_s)
        if not _same_df(fs, self.fs_hz, 1e-12):
            raise ValueError(
                f"fs_hz={fs:g} differs from the record's {self.fs_hz:g} Hz; resample the record upstream "
                "(e.g. scipy.signal.resample_poly) and store that instead"
            )
        if n > len(self.samples):
            raise ValueError(f"duration_s={duration_s!r} is longer than the record ({self.duration_s:g} s)")
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=self.fs_hz,
            t0_s=self.t0_s,
            data=np.asarray(self.samples[:n], dtype=np.float64),
            phase_source="none",
            source_kind=self.kind,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "fs_hz": self.fs_hz,
            "t0_s": self.t0_s,
            "samples": list(self.samples),
            "max_abs": self.max_abs,
            "max_rate_per_s": self.max_rate_per_s,
        }
