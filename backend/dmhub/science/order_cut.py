"""Order cuts (§10.1.3.1): the level of one order h along its ray f = h·Ω/(2π) of a waterfall, against
speed — what a waterfall's reader asks first of a line ("how does the 1N line grow with speed?").

Pure numpy; the waterfall itself is :func:`dmhub.science.timefreq.waterfall`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class OrderCut:
    """The level of one order against speed, read from a waterfall (an *order section*).

    Attributes
    ----------
    speed_rad_s : NDArray[np.float64]
        ``(n_speeds,)`` the waterfall's speeds Ω [rad/s].
    freq_hz : NDArray[np.float64]
        ``(n_speeds,)`` the order's frequency ``f_h = h·Ω/(2π)`` at each speed [Hz].
    rms : NDArray[np.float64]
        ``(..., n_speeds)`` band RMS of the order [unit rms]: ``sqrt(Δf Σ PSD_k)`` over the bins
        ``|k − k_h| <= half_width_bins`` around the bin ``k_h`` nearest ``f_h`` (eq. 6.3.1.1-11 over the
        window's main lobe, so a tone's whole power is counted whatever the window); NaN where ``f_h``
        lies outside the frequency grid.
    order : float
        ``h``.
    half_width_bins : int
        Bins counted on each side of ``k_h``.
    """

    speed_rad_s: FloatArray
    freq_hz: FloatArray
    rms: FloatArray
    order: float
    half_width_bins: int


def order_cut(
    speed_rad_s: ArrayLike,
    freq_hz: ArrayLike,
    psd: ArrayLike,
    order: float,
    *,
    half_width_bins: int = 2,
) -> OrderCut:
    """The RMS of order ``h`` at each speed of a waterfall (§10.1.3.1: a line along its ray f = h·Ω).

    Parameters
    ----------
    speed_rad_s : array_like
        ``(n_speeds,)`` speeds [rad/s].
    freq_hz : array_like
        ``(n_freq,)`` uniformly spaced frequencies [Hz] (spacing Δf).
    psd : array_like
        ``(..., n_speeds, n_freq)`` one-sided PSD [unit²/Hz] (a :class:`WaterfallResult`'s ``psd``).
    order : float
        The order ``h`` (> 0).
    half_width_bins : int
        Bins on each side of the nearest bin summed (2 covers the Hann window's main lobe).

    Returns
    -------
    OrderCut
    """
    speed = np.asarray(speed_rad_s, dtype=np.float64).ravel()
    freq = np.asarray(freq_hz, dtype=np.float64).ravel()
    values = np.asarray(psd, dtype=np.float64)
    if values.ndim < 2 or values.shape[-2:] != (speed.size, freq.size):
        raise ValueError(
            f"psd has shape {values.shape}, expected (..., n_speeds, n_freq) = (..., {speed.size}, {freq.size})"
        )
    if freq.size < 2 or np.any(np.diff(freq) <= 0):
        raise ValueError("freq_hz must hold at least two increasing frequencies")
    h = float(order)
    if not (math.isfinite(h) and h > 0):
        raise ValueError(f"order={order!r} must be positive and finite")
    if isinstance(half_width_bins, bool) or int(half_width_bins) != half_width_bins or half_width_bins < 0:
        raise ValueError(f"half_width_bins={half_width_bins!r} must be an integer >= 0")
    half = int(half_width_bins)
    df = float(freq[1] - freq[0])
    f_h = h * speed / (2.0 * math.pi)
    k_h = np.rint((f_h - freq[0]) / df).astype(np.int64)
    inside = (f_h >= freq[0] - 0.5 * df) & (f_h <= freq[-1] + 0.5 * df)
    lead = values.shape[:-2]
    rms = np.full((*lead, speed.size), np.nan, dtype=np.float64)
    for row in np.flatnonzero(inside):
        lo = max(int(k_h[row]) - half, 0)
        hi = min(int(k_h[row]) + half, freq.size - 1)
        rms[..., row] = np.sqrt(df * np.sum(values[..., row, lo : hi + 1], axis=-1))
    return OrderCut(speed_rad_s=speed, freq_hz=f_h, rms=rms, order=h, half_width_bins=half)
