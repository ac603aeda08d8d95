"""Time-domain series sums (§6.3.2): the sine series f(t) = Σ A_i sin(ω_i t + φ_i) (eq. 6.3.2-1) and the
Fourier series f(t) = a_0/2 + Σ a_n cos ω_n t + b_n sin ω_n t, ω_n = 2πn/T (eq. 6.3.2-2).

**Fourier coefficients.** The seed prints ``a_n = (T/2)∫_0^T f cos ω_n t dt``; the Fourier series of
eq. 6.3.2-2 needs ``a_n = (2/T)∫_0^T f cos ω_n t dt`` (and the same for ``b_n``) — an OCR/typesetting slip,
corrected here (:meth:`FourierSeries.from_samples`). §9.2's table writes the series as
``a_n sin + b_n cos``, swapping the names; eq. 6.3.2-2 (``a_n cos + b_n sin``) is followed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.representations.continuous import sp_fft
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    convert_lines,
)
from dmhub.science.representations.line_based import LineBased
from dmhub.science.representations.quantities import LineQuantityKind, SpectralQuantity
from dmhub.science.representations.schema import JsonFields
from dmhub.science.validate import check_finite, check_name, check_positive, float_tuple, optional_float_tuple


@dataclass(frozen=True)
class SineSeries(LineBased, JsonFields):
    """Series sum f(t) = Σ A_i sin(ω_i t + φ_i) (eq. 6.3.2-1): A_i [unit, 0-p], ω_i [rad/s], φ_i [rad]."""

    kind: ClassVar[str] = "sine_series"

    axis: str
    unit: str
    omega_rad_s: tuple[float, ...]
    amplitude: tuple[float, ...]
    phase_rad: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        omega = float_tuple("omega_rad_s", self.omega_rad_s, positive=True, increasing=True)
        amp = float_tuple("amplitude", self.amplitude, non_negative=True)
        if len(amp) != len(omega):
            raise ValueError(f"amplitude has {len(amp)} values but omega_rad_s has {len(omega)}")
        object.__setattr__(self, "omega_rad_s", omega)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "phase_rad", optional_float_tuple("phase_rad", self.phase_rad, len(omega)))

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Lines at f_i = ω_i/(2π) with 0-p amplitude A_i and phase φ_i."""
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=np.asarray(self.omega_rad_s) / (2.0 * math.pi),
            amplitude=np.array(self.amplitude),
            phase_rad=None if self.phase_rad is None else np.array(self.phase_rad),
            amplitude_meaning="0-p",
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)


@dataclass(frozen=True)
class FourierSeries(LineBased, JsonFields):
    """Fourier series f(t) = a_0/2 + Σ_{n=1}^{N} (a_n cos ω_n t + b_n sin ω_n t), ω_n = 2πn/T (eq. 6.3.2-2).

    ``a_n`` and ``b_n`` hold n = 1 … N (``a0`` apart), in ``unit``; ``period_s`` is T. The coefficients
    are ``a_n = (2/T)∫_0^T f cos ω_n t dt``, ``b_n = (2/T)∫_0^T f sin ω_n t dt`` (the seed's ``T/2`` is a
    slip: with it a unit cosine would get ``a_1 = T²/4`` instead of 1).
    """

    kind: ClassVar[str] = "fourier_series"

    axis: str
    unit: str
    period_s: float
    a0: float
    a_n: tuple[float, ...]
    b_n: tuple[float, ...]

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        object.__setattr__(self, "period_s", check_positive("period_s", self.period_s))
        object.__setattr__(self, "a0", check_finite("a0", self.a0))
        a = float_tuple("a_n", self.a_n)
        b = float_tuple("b_n", self.b_n)
        if len(a) != len(b):
            raise ValueError(f"a_n has {len(a)} coefficients but b_n has {len(b)}")
        object.__setattr__(self, "a_n", a)
        object.__setattr__(self, "b_n", b)

    @classmethod
    def from_samples(
        cls, x: ArrayLike, fs: float, *, n_harmonics: int, axis: str, unit: str
    ) -> FourierSeries:
        """Coefficients of one period sampled as ``x`` (N samples at ``fs``, T = N/fs).

        ``a_n = (2/N) Σ x_k cos(ω_n t_k)``, ``b_n = (2/N) Σ x_k sin(ω_n t_k)`` — the rectangle rule for
        ``(2/T)∫_0^T``, exact for a trigonometric polynomial of order < N/2 — via ``scipy.fft.rfft``.
        """
        arr = np.asarray(x, dtype=np.float64)
        if arr.ndim != 1 or arr.size < 3 or not np.all(np.isfinite(arr)):
            raise ValueError("x must be a finite 1-D record of one period (>= 3 samples)")
        fs_hz = check_positive("fs", fs)
        if isinstance(n_harmonics, bool) or not isinstance(n_harmonics, (int, np.integer)) or n_harmonics < 1:
            raise ValueError(f"n_harmonics={n_harmonics!r} must be a positive integer")
        n = arr.size
        if n_harmonics >= n / 2:
            raise ValueError(f"n_harmonics={n_harmonics} must be below N/2 = {n / 2:g} for {n} samples")
        spectrum = np.asarray(sp_fft.rfft(arr), dtype=np.complex128)
        coeff = 2.0 * spectrum / n
        return cls(
            axis=axis,
            unit=unit,
            period_s=n / fs_hz,
            a0=float(coeff[0].real),
            a_n=tuple(float(v) for v in coeff[1 : n_harmonics + 1].real),
            b_n=tuple(float(-v) for v in coeff[1 : n_harmonics + 1].imag),
        )

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Lines at n/T: 0-p ``sqrt(a_n² + b_n²)``, phase ``atan2(a_n, b_n)`` (a cos + b sin = A sin(ωt + φ));
        ``a_0/2`` goes to ``dc_value``; zero harmonics are left out."""
        a = np.asarray(self.a_n, dtype=np.float64)
        b = np.asarray(self.b_n, dtype=np.float64)
        order = np.arange(1, a.size + 1, dtype=np.float64)
        amp = np.hypot(a, b)
        keep = amp > 0.0
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=order[keep] / self.period_s,
            amplitude=amp[keep],
            phase_rad=np.arctan2(a, b)[keep],
            amplitude_meaning="0-p",
            dc_value=0.5 * self.a0,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)
