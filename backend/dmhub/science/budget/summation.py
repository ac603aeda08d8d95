"""Summation of the sources' contributions at an evaluation point (manual §6.4; DOMAIN.md §9).

* Lines of different frequency add in power: RMS² = Σ A_0p²/2.
* Lines at the same frequency from sources of identical speed (e.g. four identical wheels commanded to
  one speed): ``"coherent_worst"`` — the phases may align, the worst case is Σ|A|; ``"power"`` — random
  relative phases, the amplitude of equal power is √Σ|A|². The rule must be stated with the result.
* Independent sources (continuous spectra, RMS metrics): :func:`rss`; a linear worst case:
  :func:`linear_sum`.
* Time-domain summation (the manual's suggestion for several sources): :func:`time_domain_sum`, the sum
  of sines with seeded random phases, from which any windowed metric can be evaluated.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.budget._arrays import FloatArray, complex_array, real_array
from dmhub.science.validate import check_choice, check_fs, check_integer, check_positive

#: The rules of :func:`combine_lines`.
LINE_RULES = ("coherent_worst", "power")


def combine_lines(groups: Sequence[ArrayLike], rule: str) -> FloatArray:
    """One 0-peak amplitude per group of lines at one frequency (DOMAIN.md §9).

    Each group is an array (n_i, ...) of the complex (or real) 0-peak amplitudes of the n_i lines that
    fall on one frequency from sources of identical speed (trailing axes, e.g. the M outputs, are kept);
    ``rule`` is ``"coherent_worst"`` (Σ|A|) or ``"power"`` (√Σ|A|²). Returns (len(groups), ...), ≥ 0.
    """
    check_choice("rule", rule, LINE_RULES)
    if len(groups) == 0:
        raise ValueError("groups is empty: give at least one group of line amplitudes")
    out: list[FloatArray] = []
    for i, group in enumerate(groups):
        a = np.abs(complex_array(f"groups[{i}]", group))
        if a.ndim == 0 or a.shape[0] == 0:
            raise ValueError(f"groups[{i}] must hold at least one line amplitude (shape {a.shape})")
        out.append(a.sum(axis=0) if rule == "coherent_worst" else np.sqrt(np.sum(a * a, axis=0)))
    shapes = {o.shape for o in out}
    if len(shapes) != 1:
        raise ValueError(f"the groups' trailing shapes differ: {sorted(shapes)}")
    return np.asarray(np.stack(out), dtype=np.float64)


def rss(values: ArrayLike) -> FloatArray:
    """The root sum of squares over the first axis, √Σ v² — independent sources (trailing axes kept)."""
    v = np.abs(complex_array("values", values))
    if v.ndim == 0 or v.shape[0] == 0:
        raise ValueError("values must hold at least one value on its first axis")
    return np.asarray(np.sqrt(np.sum(v * v, axis=0)), dtype=np.float64)


def linear_sum(values: ArrayLike) -> FloatArray:
    """The linear worst-case sum over the first axis, Σ|v| (trailing axes kept)."""
    v = np.abs(complex_array("values", values))
    if v.ndim == 0 or v.shape[0] == 0:
        raise ValueError("values must hold at least one value on its first axis")
    return np.asarray(np.sum(v, axis=0), dtype=np.float64)


#: Upper bound on n_lines × n_samples × outputs of one :func:`time_domain_sum` (working memory).
MAX_TIME_DOMAIN_POINTS = 200_000_000


def time_domain_sum(
    f_lines: ArrayLike, amplitudes: ArrayLike, duration_s: float, fs: float, seed: int
) -> FloatArray:
    """The time series x(t) = Σ_k |A_k|·sin(2π f_k t + arg A_k + φ_k) at t = n/fs, n = 0 … N−1,
    N = round(duration_s·fs), with φ_k uniform on [0, 2π) from ``numpy.random.default_rng(seed)``.

    ``f_lines`` (n,) [Hz]; ``amplitudes`` (n,) or (n, M) the lines' 0-peak amplitudes, complex to carry
    a fixed phase between the outputs of one line (one random phase per line, shared by its outputs).
    Returns (N,) or (M, N) (samples on the last axis). Its mean square tends to Σ|A_k|²/2 for lines
    of distinct frequencies resolved by the duration; the same seed gives the same series.
    """
    fl = real_array("f_lines", f_lines, ndim=1)
    if np.any(fl < 0.0):
        raise ValueError(f"f_lines must be >= 0 Hz, got min {float(fl.min()):g}")
    a = complex_array("amplitudes", amplitudes)
    if a.ndim not in (1, 2) or a.shape[0] != fl.size:
        raise ValueError(f"amplitudes must have shape ({fl.size},) or ({fl.size}, M), got {a.shape}")
    duration = check_positive("duration_s", duration_s)
    rate = check_fs(fs)
    check_integer("seed", seed, minimum=0)
    n = round(duration * rate)
    if n < 1:
        raise ValueError(f"duration_s·fs = {float(duration * rate):g} gives no sample")
    outputs = 1 if a.ndim == 1 else a.shape[1]
    if fl.size * n * outputs > MAX_TIME_DOMAIN_POINTS:
        raise ValueError(
            f"{fl.size} lines × {n} samples × {outputs} outputs exceeds {MAX_TIME_DOMAIN_POINTS}"
        )
    phases = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, size=fl.size)
    t = np.arange(n, dtype=np.float64) / rate
    a2 = a.reshape(fl.size, outputs)
    x = np.zeros((outputs, n), dtype=np.float64)
    for k in range(fl.size):  # |A| sin(θ + arg A) = Re(A)·sin θ + Im(A)·cos θ, all outputs at once
        arg = 2.0 * np.pi * fl[k] * t + phases[k]
        x += np.outer(a2[k].real, np.sin(arg)) + np.outer(a2[k].imag, np.cos(arg))
    return x[0] if a.ndim == 1 else x


__all__ = ["LINE_RULES", "MAX_TIME_DOMAIN_POINTS", "combine_lines", "linear_sum", "rss", "time_domain_sum"]
