"""Windowed pointing-error metrics (DOMAIN.md §9: Lucke, Sirlin and San Martin 1992; ECSS-E-ST-60-10C's
APE/RPE/PDE windows; ESA pointing error engineering handbook ESSB-HB-E-003) as weights on a one-sided
PSD, and the cumulative RMS.

With x = π·f·T and sinc(x) = sin x / x (sinc(0) = 1):

* windowed mean over T_d (the displacement of the window's mean): sinc²(π f T_d);
* jitter over T_j (the RMS within a window of length T_j, the RPE kind): 1 − sinc²(π f T_j);
* stability over T_s (the change x(t + T_s) − x(t)): 4·sin²(π f T_s);
* windowed stability (the change of the T_d-window mean over T_s): 4·sin²(π f T_s)·sinc²(π f T_d).

A metric's mean square is ∫ w(f)·S(f) df over the one-sided PSD plus, for periodic lines of 0-peak
amplitude A_k, Σ w(f_k)·A_k²/2 (:func:`metric_rms`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.budget._arrays import FloatArray, complex_array, frequency_grid, real_array
from dmhub.science.validate import check_positive

#: A weight on the one-sided PSD: frequencies [Hz] → dimensionless weights.
Weight = Callable[[FloatArray], FloatArray]


def _f(f: ArrayLike) -> FloatArray:
    return real_array("f", f)


def windowed_mean_weight(f: ArrayLike, T_d: float) -> FloatArray:
    """sinc²(π f T_d): the weight of the mean over a window of T_d [s] (1 at f → 0, → 0 as f → ∞)."""
    t = check_positive("T_d", T_d)
    return np.asarray(np.sinc(_f(f) * t) ** 2, dtype=np.float64)


def jitter_weight(f: ArrayLike, T_j: float) -> FloatArray:
    """1 − sinc²(π f T_j): the weight of the RMS within a window of T_j [s] (0 at f → 0, → 1 as f → ∞)."""
    t = check_positive("T_j", T_j)
    return np.asarray(1.0 - np.sinc(_f(f) * t) ** 2, dtype=np.float64)


def stability_weight(f: ArrayLike, T_s: float) -> FloatArray:
    """4·sin²(π f T_s): the weight of the change over T_s [s] (0 at f → 0; mean 2 as f → ∞)."""
    t = check_positive("T_s", T_s)
    return np.asarray(4.0 * np.sin(np.pi * _f(f) * t) ** 2, dtype=np.float64)


def windowed_stability_weight(f: ArrayLike, T_s: float, T_d: float) -> FloatArray:
    """4·sin²(π f T_s)·sinc²(π f T_d): the change over T_s [s] of the mean over a window of T_d [s]."""
    return np.asarray(stability_weight(f, T_s) * windowed_mean_weight(f, T_d), dtype=np.float64)


def _psd(f: ArrayLike, S: ArrayLike) -> tuple[FloatArray, FloatArray]:
    grid = frequency_grid("f", f)
    s = real_array("S", S)
    if s.ndim == 0 or s.shape[0] != grid.size:
        raise ValueError(f"S must have {grid.size} frequencies on its first axis, got shape {s.shape}")
    if np.any(s < 0.0):
        raise ValueError(f"S must be a one-sided PSD (>= 0), got min {float(s.min()):g}")
    return grid, s


def cumulative_rms(f: ArrayLike, S: ArrayLike) -> FloatArray:
    """√∫_{f[0]}^{f} S df by the trapezoid rule, at every point of ``f`` (nf,) [Hz]; ``S`` (nf, ...) a
    one-sided PSD [unit²/Hz] → [unit rms], 0 at f[0] (what lies below the grid is not counted)."""
    grid, s = _psd(f, S)
    df = np.diff(grid).reshape((-1,) + (1,) * (s.ndim - 1))
    steps = 0.5 * (s[1:] + s[:-1]) * df
    integral = np.concatenate([np.zeros((1, *s.shape[1:])), np.cumsum(steps, axis=0)], axis=0)
    return np.asarray(np.sqrt(integral), dtype=np.float64)


def metric_rms(
    f: ArrayLike | None,
    S: ArrayLike | None,
    weight: Weight,
    line_f: ArrayLike | None = None,
    line_amp0p: ArrayLike | None = None,
) -> float:
    """√(∫ w(f)·S(f) df + Σ_k w(f_k)·|A_k|²/2): a windowed metric's RMS (DOMAIN.md §9).

    ``f`` (nf,) [Hz] and ``S`` (nf,) a one-sided PSD (trapezoid rule; both ``None`` for lines only);
    ``weight`` one of this module's weights with its window bound, e.g.
    ``lambda f: jitter_weight(f, 0.1)``; ``line_f`` (n,) [Hz] and ``line_amp0p`` (n,) 0-peak amplitudes
    (complex accepted; the magnitude counts) of periodic lines at distinct frequencies.
    """
    total = 0.0
    if (f is None) != (S is None):
        raise ValueError("give both f and S, or neither")
    if f is not None and S is not None:
        grid, s = _psd(f, S)
        if s.ndim != 1:
            raise ValueError(f"S must be one-dimensional (nf,), got shape {s.shape}")
        w = real_array("weight(f)", weight(grid))
        if w.shape != grid.shape:
            raise ValueError(f"weight(f) must return one weight per frequency, got shape {w.shape}")
        total += float(np.sum(0.5 * (w[1:] * s[1:] + w[:-1] * s[:-1]) * np.diff(grid)))
    if (line_f is None) != (line_amp0p is None):
        raise ValueError("give both line_f and line_amp0p, or neither")
    if line_f is not None and line_amp0p is not None:
        lf = real_array("line_f", line_f, ndim=1)
        amp = np.abs(complex_array("line_amp0p", line_amp0p, ndim=1))
        if amp.size != lf.size:
            raise ValueError(f"line_amp0p has {amp.size} values but line_f has {lf.size}")
        if lf.size:
            wl = real_array("weight(line_f)", weight(lf))
            if wl.shape != lf.shape:
                raise ValueError(f"weight(line_f) must return one weight per line, got {wl.shape}")
            total += float(np.sum(wl * amp * amp) / 2.0)
    return float(np.sqrt(max(total, 0.0)))


__all__ = [
    "Weight",
    "cumulative_rms",
    "jitter_weight",
    "metric_rms",
    "stability_weight",
    "windowed_mean_weight",
    "windowed_stability_weight",
]
