"""Least-squares lines: ``Σ A_i sin(2π f_i t + φ_i)`` fitted to the time data, seeded from the PSD lines,
with the Cramér-Rao standard deviations of frequency, amplitude and phase.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.lines._common import least_squares
from dmhub.science.lines.extraction import LineExtraction, LineTable
from dmhub.science.validate import check_positive


def _sine_fit(
    t: NDArray[np.float64],
    y: NDArray[np.float64],
    freq_hz: NDArray[np.float64],
    *,
    bound_hz: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Least squares ``y ≈ c + Σ a_i sin(2π f_i t) + b_i cos(2π f_i t)`` over ``f_i`` (within ``±bound_hz``
    of the seeds), ``a_i``, ``b_i`` and ``c``; returns ``(f, a, b)``. Seeds of ``a, b`` are the linear
    least-squares solution at the seed frequencies."""
    n_lines = freq_hz.size
    # the least-squares cost has local minima 1/T apart: seed each frequency at the peak of the
    # zero-padded periodogram of the whole record within ±bound_hz of the PSD line
    nfft = 1 << (8 * t.size - 1).bit_length()
    spectrum = np.abs(np.fft.rfft(y, nfft))
    grid = np.fft.rfftfreq(nfft, float(t[1] - t[0]))
    freq_hz = freq_hz.copy()
    for i, f in enumerate(freq_hz):
        near = np.flatnonzero(np.abs(grid - f) <= bound_hz)
        if near.size:
            freq_hz[i] = grid[near[np.argmax(spectrum[near])]]

    def design(f: NDArray[np.float64]) -> NDArray[np.float64]:
        arg = 2.0 * np.pi * np.outer(t, f)
        return np.hstack([np.sin(arg), np.cos(arg), np.ones((t.size, 1))])

    coefficients, *_ = np.linalg.lstsq(design(freq_hz), y, rcond=None)
    x0 = np.concatenate([freq_hz, coefficients])

    def unpack(theta: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
        return (
            theta[:n_lines],
            theta[n_lines : 2 * n_lines],
            theta[2 * n_lines : 3 * n_lines],
            theta[3 * n_lines :],
        )

    def residual(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        f, a, b, c = unpack(theta)
        arg = 2.0 * np.pi * np.outer(t, f)
        return np.sin(arg) @ a + np.cos(arg) @ b + c[0] - y  # type: ignore[no-any-return]

    def jacobian(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        f, a, b, _ = unpack(theta)
        arg = 2.0 * np.pi * np.outer(t, f)
        s, c = np.sin(arg), np.cos(arg)
        d_f = 2.0 * np.pi * t[:, None] * (c * a - s * b)
        return np.hstack([d_f, s, c, np.ones((t.size, 1))])

    lower = np.full(x0.size, -np.inf)
    upper = np.full(x0.size, np.inf)
    lower[:n_lines] = freq_hz - bound_hz / 4
    upper[:n_lines] = freq_hz + bound_hz / 4
    solution = least_squares(residual, x0, jac=jacobian, bounds=(lower, upper), method="trf", x_scale="jac")
    f, a, b, _ = unpack(np.asarray(solution.x, dtype=np.float64))
    return f, a, b


#: Largest design matrix (samples × parameters) :func:`refine_lines_lsq` builds per channel.
MAX_LSQ_VALUES: Final[int] = 60_000_000


def _time_signal(x: ArrayLike, fs_hz: float) -> tuple[NDArray[np.float64], float]:
    samples = np.asarray(x, dtype=np.float64)
    fs = check_positive("fs_hz", fs_hz)
    if samples.ndim < 1 or samples.shape[-1] < 8:
        raise ValueError(f"x must have at least 8 samples on its last axis, got shape {samples.shape}")
    if not np.all(np.isfinite(samples)):
        raise ValueError("x must be finite")
    return samples, fs


def refine_lines_lsq(x: ArrayLike, fs_hz: float, extraction: LineExtraction) -> LineExtraction:
    """Frequency, amplitude and phase of every extracted line by least squares on the time data.

    Fits ``x(t) ≈ c + Σ_i A_i sin(2π f_i t + φ_i)`` (``t = 0`` at the first sample) to each channel with
    ``scipy.optimize.least_squares``, all lines of the channel together, seeded from the PSD lines
    (frequency within ±1 bin). This is the estimator bound for sines in white noise: with ``N̂`` the
    (mean) floor PSD at the line and ``T = n/fs`` the record length, the Cramér-Rao standard deviations
    ``σ_A = sqrt(N̂/T)`` (= ``sqrt(2σ²/n)``), ``σ_φ = 2·σ_A/A`` (the phase at ``t = 0``, the start of the
    record: twice the σ at its centre, because a frequency error turns the phase there) and ``σ_f = sqrt(3·N̂/(π²·A²·T³))`` are
    stored with each line (Kay 1993, §3.11, with ``σ² = N̂·fs/2``).

    Parameters
    ----------
    x : array_like, shape (..., n)
        The samples the PSD of ``extraction`` was computed from (same leading axes) [unit].
    fs_hz : float
        Sampling frequency [Hz].
    extraction : LineExtraction
        Lines from :func:`extract_lines` (labels are kept).

    Returns
    -------
    LineExtraction
        A copy with ``method="lsq"``; the band-power S/N, bins and labels are unchanged.
    """
    samples, fs = _time_signal(x, fs_hz)
    if samples.shape[:-1] != extraction.channel_shape:
        raise ValueError(
            f"x has leading shape {samples.shape[:-1]}, the extraction's channels {extraction.channel_shape}"
        )
    n = samples.shape[-1]
    duration = n / fs
    t = np.arange(n, dtype=np.float64) / fs
    flat = samples.reshape(-1, n)
    floor = extraction.floor_psd.reshape(-1, extraction.freq_hz.size)
    tables: list[LineTable] = []
    for row, table in enumerate(extraction.tables):
        if not table.lines:
            tables.append(table)
            continue
        if n * (3 * len(table.lines) + 1) > MAX_LSQ_VALUES:
            raise ValueError(
                f"a least-squares fit of {len(table.lines)} lines to {n} samples exceeds {MAX_LSQ_VALUES:.0e} "
                "values; shorten the record or narrow f_min_hz / f_max_hz"
            )
        seeds = table.frequency_hz
        f, a, b = _sine_fit(t, flat[row] - float(np.mean(flat[row])), seeds, bound_hz=extraction.df_hz)
        lines = []
        for i, line in enumerate(table.lines):
            amplitude = float(math.hypot(a[i], b[i]))
            n0 = float(floor[row, line.peak_bin])
            sigma_a = math.sqrt(n0 / duration)
            lines.append(
                dataclasses.replace(
                    line,
                    frequency_hz=float(f[i]),
                    amplitude_0p=amplitude,
                    rms=amplitude / math.sqrt(2.0),
                    amplitude_0p_std=sigma_a,
                    rms_std=sigma_a / math.sqrt(2.0),
                    frequency_std_hz=math.sqrt(3.0 * n0 / (math.pi**2 * amplitude**2 * duration**3))
                    if amplitude > 0
                    else math.inf,
                    phase_rad=float(math.atan2(b[i], a[i])),
                    phase_std_rad=2.0 * sigma_a / amplitude if amplitude > 0 else math.inf,
                )
            )
        tables.append(LineTable(channel=table.channel, lines=tuple(lines)))
    return dataclasses.replace(extraction, tables=tuple(tables), method="lsq")
