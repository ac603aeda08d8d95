"""The kinds made of lines and the evaluation they share (§6.3.1.2(1), eq. 6.3.1.2-1; §6.3.2, eq. 6.3.2-1, 6.3.2-2).

:class:`LineSpectrum` (f_k [Hz], A_k and what A means), :class:`SineSeries` f(t) = Σ A_i sin(ω_i t + φ_i)
(eq. 6.3.2-1) and :class:`FourierSeries` f(t) = a_0/2 + Σ a_n cos ω_n t + b_n sin ω_n t, ω_n = 2πn/T
(eq. 6.3.2-2). A kind that states its lines gets from :class:`LineBased` the narrowband RMS per bin of Δf —
each line's rms in the bin whose cell ``[f_i − Δf/2, f_i + Δf/2)`` holds it, lines in one bin adding in power
(``sqrt(PSD·Δf)`` of eq. 6.3.1.1-11 has no meaning for δ functions, so a PSD is refused) — and the time
series ``Σ A_k sin(2π f_k t + φ_k)`` with the lines' phases or phases drawn uniformly in [0, 2π) from a
recorded seed; a kind whose waveform is not a free sum of sines overrides :meth:`LineBased.to_time_series`.

**Fourier coefficients.** The seed prints ``a_n = (T/2)∫_0^T f cos ω_n t dt``; the Fourier series of
eq. 6.3.2-2 needs ``a_n = (2/T)∫_0^T f cos ω_n t dt`` (and the same for ``b_n``) — an OCR/typesetting slip,
corrected here (:meth:`FourierSeries.from_samples`). §9.2's table writes the series as
``a_n sin + b_n cos``, swapping the names; eq. 6.3.2-2 (``a_n cos + b_n sin``) is followed.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar, Final

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science._lazy import lazy_module
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    _grid,
    _uniform_spacing,
    convert_lines,
    lines_to_narrowband,
)
from dmhub.science.representations.quantities import (
    AMPLITUDE_MEANINGS,
    BIN_QUANTITY_KINDS,
    AmplitudeMeaning,
    BinQuantityKind,
    FloatArray,
    LineQuantityKind,
    SpectralQuantity,
    line_quantity,
)
from dmhub.science.representations.schema import (
    JsonFields,
    VariationRecord,
)
from dmhub.science.validate import (
    check_choice,
    check_finite,
    check_name,
    check_positive,
    float_tuple,
    optional_float_tuple,
)

sp_fft = lazy_module("scipy.fft")

#: Largest number of float64 elements a temporary (sinusoids × samples) block may hold.
_BLOCK_ELEMENTS: Final[int] = 2_000_000


def _n_samples(fs_hz: float, duration_s: float) -> tuple[float, int]:
    fs = check_positive("fs_hz", fs_hz)
    n = round(check_positive("duration_s", duration_s) * fs)
    if n < 1:
        raise ValueError(f"duration_s={duration_s!r} is shorter than one sample at fs_hz={fs:g}")
    return fs, int(n)


def _sum_sinusoids(
    freq_hz: FloatArray, amplitude: FloatArray, phase_rad: FloatArray, t: FloatArray, *, cosine: bool = False
) -> FloatArray:
    """Σ A_k sin(2π f_k t + φ_k) (or cos), in blocks of bounded memory."""
    out = np.zeros(t.size, dtype=np.float64)
    keep = amplitude != 0.0
    f, a, p = freq_hz[keep], amplitude[keep], phase_rad[keep]
    block = max(1, _BLOCK_ELEMENTS // max(t.size, 1))
    trig = np.cos if cosine else np.sin
    for start in range(0, f.size, block):
        arg = 2.0 * math.pi * f[start : start + block, None] * t[None, :] + p[start : start + block, None]
        out += a[start : start + block] @ trig(arg)
    return out


def _phases(
    given: tuple[float, ...] | FloatArray | None, n: int, phase_seed: int | None
) -> tuple[FloatArray, str, int | None]:
    """Phases to use: random from ``phase_seed`` if a seed is given, else the given ones (required)."""
    if phase_seed is not None:
        if isinstance(phase_seed, bool) or not isinstance(phase_seed, (int, np.integer)):
            raise ValueError(f"phase_seed={phase_seed!r} must be an integer")
        rng = np.random.default_rng(int(phase_seed))
        return rng.uniform(0.0, 2.0 * math.pi, size=n), "random", int(phase_seed)
    if given is None:
        raise ValueError("this model has no phases: give phase_seed to draw random phases (it is recorded)")
    phase = np.asarray(given, dtype=np.float64)
    if np.any(~np.isfinite(phase)):
        raise ValueError("some phases are unknown (NaN): give phase_seed to draw random phases")
    return phase, "given", None


def _check_below_nyquist(freq_hz: FloatArray, fs_hz: float) -> None:
    if freq_hz.size and float(np.max(freq_hz)) >= 0.5 * fs_hz:
        raise ValueError(
            f"a line at {float(np.max(freq_hz)):g} Hz is at or above the Nyquist frequency "
            f"{0.5 * fs_hz:g} Hz of fs_hz={fs_hz:g}: it would alias"
        )


def _lines_time_series(
    lines: EvaluatedLines,
    *,
    fs_hz: float,
    duration_s: float,
    given_phase: tuple[float, ...] | FloatArray | None,
    phase_seed: int | None,
    source_kind: str,
) -> EvaluatedTimeSeries:
    fs, n = _n_samples(fs_hz, duration_s)
    _check_below_nyquist(lines.freq_hz, fs)
    phase, source, seed = _phases(given_phase, lines.freq_hz.size, phase_seed)
    t = np.arange(n, dtype=np.float64) / fs
    data = _sum_sinusoids(lines.freq_hz, lines.amplitude_0p, phase, t)
    if lines.dc_value:
        data = data + lines.dc_value
    return EvaluatedTimeSeries(
        axis=lines.axis,
        unit=lines.quantity.unit,
        fs_hz=fs,
        t0_s=0.0,
        data=data,
        phase_source=source,
        phase_seed=seed,
        phase_rad=phase,
        speed_rad_s=lines.speed_rad_s,
        source_kind=source_kind,
    )


def _narrowband_from_lines(
    kind: str,
    to_lines: Any,
    *,
    quantity: str,
    freq_hz: ArrayLike | None,
    delta_f_hz: float | None,
    speed_rad_s: float | None,
) -> EvaluatedSpectrum:
    """Narrowband RMS per bin of a sum of sines (a line's rms in its bin); a PSD of lines is refused."""
    check_choice("quantity", quantity, BIN_QUANTITY_KINDS)
    if quantity == "psd":
        raise ValueError(
            f"a {kind} is made of lines (δ functions in frequency): it has no psd [unit²/Hz]; "
            "evaluate it as narrowband_rms with a Δf or as lines (line_0p / line_rms)"
        )
    grid = _grid(freq_hz)
    df = delta_f_hz if delta_f_hz is not None else _uniform_spacing(grid)
    if df is None:
        raise ValueError("give delta_f_hz (or a uniform freq_hz grid) for a narrowband RMS")
    lines: EvaluatedLines = to_lines(
        quantity="line_rms",
        speed_rad_s=speed_rad_s,
        f_max_hz=float(grid[-1]) + 0.5 * check_positive("delta_f_hz", df),
    )
    return lines_to_narrowband(lines, freq_hz=grid, delta_f_hz=df)


class LineBased(ABC):
    """Spectrum and time series of a representation from its lines (a mixin of the frozen dataclasses)."""

    kind: ClassVar[str]

    @abstractmethod
    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """The kind's lines at ``speed_rad_s`` up to ``f_max_hz``: what every line-based kind defines."""

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin of ``delta_f_hz`` (each line's rms in its cell); ``psd`` is refused."""
        return _narrowband_from_lines(
            self.kind,
            self.to_lines,
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
            speed_rad_s=speed_rad_s,
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """Σ A_k sin(2π f_k t + φ_k) at t = k/fs; A_k as 0-p (rms × √2). Random phases if ``phase_seed``."""
        lines = self.to_lines()
        return _lines_time_series(
            lines,
            fs_hz=fs_hz,
            duration_s=duration_s,
            given_phase=lines.phase_rad,
            phase_seed=phase_seed,
            source_kind=self.kind,
        )


@dataclass(frozen=True)
class LineSpectrum(LineBased, JsonFields):
    """Line spectrum of one axis, T_D(t) = Σ A_k sin(2π f_k t + φ_k) (§6.3.1.2(1), eq. 6.3.1.2-1).

    Attributes
    ----------
    axis : str
        Component (``"Fx"`` … ``"Mz"``).
    unit : str
        ``"N"`` or ``"N m"``.
    freq_hz : tuple[float, ...]
        Line frequencies f_k [Hz] (> 0, strictly increasing).
    amplitude : tuple[float, ...]
        A_k [unit] (≥ 0) in the sense of ``amplitude_meaning``.
    amplitude_meaning : str
        ``"0-p worst window"`` (0-p in the worst time window), ``"3sigma"`` (3σ of a fluctuating 0-p
        amplitude) or ``"rms"`` — §6.3.1.2(1) asks that this be explicit.
    phase_rad : tuple[float, ...] | None
        φ_k [rad], or ``None`` when the phases are not specified (often the case).
    labels : tuple[str, ...]
        Optional per-line labels (``"1N"``, ``"cage"``).
    variation : VariationRecord | None
        How unit/run variation was covered, if the model was built across several.
    """

    kind: ClassVar[str] = "line_spectrum"

    axis: str
    unit: str
    freq_hz: tuple[float, ...]
    amplitude: tuple[float, ...]
    amplitude_meaning: AmplitudeMeaning
    phase_rad: tuple[float, ...] | None = None
    labels: tuple[str, ...] = ()
    variation: VariationRecord | None = None

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        freq = float_tuple("freq_hz", self.freq_hz, positive=True, increasing=True)
        amp = float_tuple("amplitude", self.amplitude, non_negative=True)
        if len(amp) != len(freq):
            raise ValueError(f"amplitude has {len(amp)} values but freq_hz has {len(freq)}")
        check_choice("amplitude_meaning", self.amplitude_meaning, AMPLITUDE_MEANINGS)
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "phase_rad", optional_float_tuple("phase_rad", self.phase_rad, len(freq)))
        labels = tuple(str(s) for s in self.labels)
        if labels and len(labels) != len(freq):
            raise ValueError(f"labels has {len(labels)} entries but there are {len(freq)} lines")
        object.__setattr__(self, "labels", labels)

    @property
    def quantity(self) -> SpectralQuantity:
        return line_quantity(self.amplitude_meaning, self.unit)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """The lines in ``quantity`` (0-p ↔ rms by √2). ``f_max_hz`` is not needed (the list is finite)."""
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=self.quantity,
            freq_hz=np.array(self.freq_hz),
            amplitude=np.array(self.amplitude),
            phase_rad=None if self.phase_rad is None else np.array(self.phase_rad),
            amplitude_meaning=self.amplitude_meaning,
            labels=self.labels,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)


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
