"""Time series and narrowband spectra of sums of sines, shared by the line-based kinds.

``Σ A_k sin(2π f_k t + φ_k)`` (eq. 6.3.1.2-1, 6.3.2-1), with the phases as given or drawn uniformly in
[0, 2π) from a recorded seed; a line puts its rms in its narrowband bin, and lines have no PSD.
"""

from __future__ import annotations

import math
from typing import Any, Final

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    _grid,
    _uniform_spacing,
    lines_to_narrowband,
)
from dmhub.science.representations.quantities import BIN_QUANTITY_KINDS, FloatArray
from dmhub.science.validate import check_choice, check_positive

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
