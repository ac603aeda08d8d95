"""Gyro-speed lines carried through the IRU's shock isolator as a representation (§10.2.2.2, §10.2.3):
each gyro's imbalance line through the isolator's transmissibility (eq. 10.2.2.2-5).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from dmhub.science.dynamics.isolator import isolated_line, isolator_parameters, transmissibility_peak_ratio
from dmhub.science.representations._dynamics import (
    _floats,
    _labels,
    _optional_floats,
    _random_phases,
)
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedTimeSeries,
    convert_lines,
)
from dmhub.science.representations.line_based import LineBased
from dmhub.science.representations.quantities import (
    FloatArray,
    LineQuantityKind,
    SpectralQuantity,
)
from dmhub.science.representations.schema import JsonFields
from dmhub.science.representations.synthesis import _check_below_nyquist, _n_samples, _sum_sinusoids
from dmhub.science.validate import check_name, check_non_negative, check_positive


@dataclass(frozen=True)
class IsolatedGyroLines(LineBased, JsonFields):
    """Gyro-speed lines of one axis carried through the IRU's shock isolator (§10.2.2.2, §10.2.3).

    Gyro k spins at ``spin_rate_hz[k]`` and its rotor imbalance puts a line of 0-p amplitude
    ``imbalance_force_n[k]`` (the component along this axis, before the isolator) on the isolated
    mass; the housing receives |T(f_k)|·A_k with the phase shifted by arg T(f_k),
    T = (1 + 2jζr)/(1 − r² + 2jζr), r = f/f_n (eq. 10.2.2.2-5 with the numerator's 2ζ). Gyros at slightly
    different speeds beat: the time series shows the envelope, whose largest value along the axis is
    :attr:`peak_sum_n` = Σ |T(f_k)|·A_k (all in phase).
    """

    kind: ClassVar[str] = "isolated_gyro_lines"

    axis: str
    unit: str
    spin_rate_hz: tuple[float, ...]
    imbalance_force_n: tuple[float, ...]
    natural_freq_hz: float
    damping_ratio: float
    phase_rad: tuple[float, ...] | None = None
    labels: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        if self.unit != "N":
            raise ValueError(f"unit={self.unit!r} must be 'N' (an imbalance force)")
        rates = _floats("spin_rate_hz", self.spin_rate_hz, positive=True, increasing=True, min_size=1)
        force = _floats("imbalance_force_n", self.imbalance_force_n, non_negative=True)
        if len(force) != len(rates):
            raise ValueError(f"imbalance_force_n has {len(force)} values but spin_rate_hz has {len(rates)}")
        object.__setattr__(self, "spin_rate_hz", rates)
        object.__setattr__(self, "imbalance_force_n", force)
        object.__setattr__(self, "natural_freq_hz", check_positive("natural_freq_hz", self.natural_freq_hz))
        zeta = check_non_negative("damping_ratio", self.damping_ratio)
        if zeta >= 1.0:
            raise ValueError(f"damping_ratio={zeta!r} must be below 1 (an under-damped isolator)")
        object.__setattr__(self, "damping_ratio", zeta)
        if zeta == 0.0 and any(abs(r - self.natural_freq_hz) <= 1e-12 * r for r in rates):
            raise ValueError(
                "an undamped isolator (damping_ratio=0) has infinite gain at spin_rate_hz = natural_freq_hz"
            )
        object.__setattr__(
            self, "phase_rad", _optional_floats("phase_rad", self.phase_rad, len(rates), "spin_rate_hz")
        )
        object.__setattr__(self, "labels", _labels(self.labels, len(rates), "spin_rate_hz"))

    def _isolated(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(freq, output amplitude, phase shift arg T) per gyro."""
        out = [
            isolated_line(f, a, natural_freq_hz=self.natural_freq_hz, damping_ratio=self.damping_ratio)
            for f, a in zip(self.spin_rate_hz, self.imbalance_force_n, strict=True)
        ]
        return (
            np.array([o.freq_hz for o in out], dtype=np.float64),
            np.array([o.output_amplitude for o in out], dtype=np.float64),
            np.array([o.phase_shift_rad for o in out], dtype=np.float64),
        )

    @property
    def gain(self) -> tuple[float, ...]:
        """|T(f_k)| of each gyro."""
        _, amplitude, _ = self._isolated()
        return tuple(
            float(o / a) if a > 0.0 else float("nan")
            for o, a in zip(amplitude, self.imbalance_force_n, strict=True)
        )

    @property
    def peak_sum_n(self) -> float:
        """Largest envelope of the sum along the axis, Σ |T(f_k)|·A_k [N 0-p]."""
        return float(np.sum(self._isolated()[1]))

    @property
    def resonance_freq_hz(self) -> float:
        """Frequency of the maximum of |T| (below f_n, see :mod:`~dmhub.science.dynamics.isolator`)."""
        return self.natural_freq_hz * transmissibility_peak_ratio(self.damping_ratio)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """One line per gyro at its spin rate, |T|·A, phase φ + arg T (``speed_rad_s`` is ignored)."""
        freq, amplitude, shift = self._isolated()
        phase = None if self.phase_rad is None else np.array(self.phase_rad) + shift
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=freq,
            amplitude=amplitude,
            phase_rad=phase,
            amplitude_meaning="0-p",
            labels=self.labels,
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
        """The beating sum Σ |T|·A_k sin(2π f_k t + φ_k + arg T); phases given or uniform from the seed."""
        fs, n = _n_samples(fs_hz, duration_s)
        freq, amplitude, shift = self._isolated()
        _check_below_nyquist(freq, fs)
        drawn = _random_phases(freq.size, phase_seed)
        if drawn is None and self.phase_rad is None:
            raise ValueError(
                "this model has no phases: give phase_seed to draw random phases (it is recorded)"
            )
        applied = drawn if drawn is not None else np.array(self.phase_rad, dtype=np.float64)
        t = np.arange(n, dtype=np.float64) / fs
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=_sum_sinusoids(freq, amplitude, applied + shift, t),
            phase_source="random" if drawn is not None else "given",
            phase_seed=None if drawn is None else int(phase_seed),  # type: ignore[arg-type]
            phase_rad=applied,
            source_kind=self.kind,
            note="phase_rad are the phases before the isolator",
        )

    @classmethod
    def from_isolator(
        cls,
        *,
        axis: str,
        spin_rate_hz: Sequence[float],
        imbalance_force_n: Sequence[float],
        mass_kg: float,
        stiffness_n_m: float,
        damping_n_s_m: float,
        phase_rad: Sequence[float] | None = None,
    ) -> IsolatedGyroLines:
        """The same from the isolator's m, k, c (ω_n = sqrt(k/m), ζ = c/(2 sqrt(km)), eqs. 10.2.2.2-6/-8)."""
        params = isolator_parameters(
            mass_kg=mass_kg, stiffness_n_m=stiffness_n_m, damping_n_s_m=damping_n_s_m
        )
        return cls(
            axis=axis,
            unit="N",
            spin_rate_hz=tuple(spin_rate_hz),
            imbalance_force_n=tuple(imbalance_force_n),
            natural_freq_hz=params.natural_freq_hz,
            damping_ratio=params.damping_ratio,
            phase_rad=None if phase_rad is None else tuple(phase_rad),
        )
