"""Cross spectra, coherence and the H1 transfer function estimate on the segment grid (App. VI.2)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.spectra.segments import (
    ComplexArray,
    FloatArray,
    SegmentGrid,
    _one_sided_factor,
    _segment_ffts,
    _validate_average,
    make_segment_grid,
    median_bias,
)
from dmhub.science.validate import as_signal, check_fs
from dmhub.science.windows import WindowName


@dataclass(frozen=True)
class CrossSpectrumResult:
    """One-sided cross-spectral density ``P_xy = c_k ⟨X* Y⟩ / (fs Σw²)`` (eq. VI.1.3-10).

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
    csd : NDArray[np.complex128]
        ``(..., n_freq)`` [unit_x·unit_y/Hz]; ``X*·Y`` as ``scipy.signal.csd``.
    grid : SegmentGrid
    average : str
        ``"mean"`` or ``"median"`` (real and imaginary parts separately, bias-corrected, as scipy).
    unit_x, unit_y : str
    """

    freq_hz: FloatArray
    csd: ComplexArray
    grid: SegmentGrid
    average: str
    unit_x: str
    unit_y: str


@dataclass(frozen=True)
class CoherenceResult:
    """Magnitude-squared coherence ``|P_xy|² / (P_xx P_yy)``, mean-averaged on one segment grid.

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
    coherence : NDArray[np.float64]
        ``(..., n_freq)`` in [0, 1] (NaN where ``P_xx P_yy = 0``).
    grid : SegmentGrid
    """

    freq_hz: FloatArray
    coherence: FloatArray
    grid: SegmentGrid


@dataclass(frozen=True)
class TransferFunctionResult:
    """H1 transfer-function estimate ``H1 = P_xy / P_xx`` (x input, y output).

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
    h1 : NDArray[np.complex128]
        ``(..., n_freq)`` [unit_y/unit_x] (NaN where ``P_xx = 0``).
    coherence : NDArray[np.float64]
        ``(..., n_freq)`` magnitude-squared coherence on the same grid.
    pxx, pyy : NDArray[np.float64]
        Auto spectra [unit²/Hz].
    pxy : NDArray[np.complex128]
        Cross spectrum ``⟨X* Y⟩``-based [unit_x·unit_y/Hz].
    grid : SegmentGrid
    unit_x, unit_y : str
    """

    freq_hz: FloatArray
    h1: ComplexArray
    coherence: FloatArray
    pxx: FloatArray
    pyy: FloatArray
    pxy: ComplexArray
    grid: SegmentGrid
    unit_x: str
    unit_y: str


def _pair(
    x: ArrayLike,
    y: ArrayLike,
    fs: float,
    segment_samples: int | None,
    segment_s: float | None,
    overlap: float,
    nfft: int | None,
    window: str,
    periodic: bool,
) -> tuple[FloatArray, FloatArray, SegmentGrid]:
    fs_value = check_fs(fs)
    xs = as_signal(x, "x")
    ys = as_signal(y, "y")
    if xs.shape[-1] != ys.shape[-1]:
        raise ValueError(f"x has {xs.shape[-1]} samples but y has {ys.shape[-1]}; they must match")
    try:
        xb, yb = np.broadcast_arrays(xs, ys)
    except ValueError as error:
        raise ValueError(f"x shape {xs.shape} and y shape {ys.shape} do not broadcast") from error
    grid = make_segment_grid(
        xb.shape[-1],
        fs_value,
        segment_samples=segment_samples,
        segment_s=segment_s,
        overlap=overlap,
        nfft=nfft,
        window=window,
        periodic=periodic,
    )
    return np.asarray(xb), np.asarray(yb), grid


def _cross_from_grid(
    xb: FloatArray, yb: FloatArray, grid: SegmentGrid, average: str
) -> tuple[FloatArray, FloatArray, ComplexArray]:
    """Mean (or median) ``Pxx``, ``Pyy``, ``Pxy`` on the grid, shape ``(channels, n_freq)``."""
    x2d = np.ascontiguousarray(xb.reshape(-1, xb.shape[-1]))
    y2d = np.ascontiguousarray(yb.reshape(-1, yb.shape[-1]))
    n_channels = x2d.shape[0]
    n_freq = grid.nfft // 2 + 1
    factor = _one_sided_factor(grid)
    if average == "median":
        every = np.empty((n_channels, grid.n_segments, n_freq), dtype=np.complex128)
        start = 0
        for sx, sy in zip(_segment_ffts(x2d, grid), _segment_ffts(y2d, grid), strict=True):
            k = sx.shape[1]
            every[:, start : start + k] = np.conj(sx) * sy
            start += k
        bias = median_bias(grid.n_segments)
        pxy = (np.median(every.real, axis=1) + 1j * np.median(every.imag, axis=1)) / bias
        return np.empty(0), np.empty(0), np.asarray(pxy * factor, dtype=np.complex128)
    sxx = np.zeros((n_channels, n_freq), dtype=np.float64)
    syy = np.zeros((n_channels, n_freq), dtype=np.float64)
    sxy = np.zeros((n_channels, n_freq), dtype=np.complex128)
    for sx, sy in zip(_segment_ffts(x2d, grid), _segment_ffts(y2d, grid), strict=True):
        sxx += (np.square(sx.real) + np.square(sx.imag)).sum(axis=1)
        syy += (np.square(sy.real) + np.square(sy.imag)).sum(axis=1)
        sxy += (np.conj(sx) * sy).sum(axis=1)
    scale = factor / grid.n_segments
    return sxx * scale, syy * scale, sxy * scale


def csd_welch(
    x: ArrayLike,
    y: ArrayLike,
    fs: float,
    *,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
    average: Literal["mean", "median"] = "mean",
    unit_x: str = "",
    unit_y: str = "",
) -> CrossSpectrumResult:
    """One-sided cross-spectral density on the :func:`psd_welch` grid (eq. VI.1.3-10).

    Equals ``scipy.signal.csd(x, y, fs, window=w, nperseg=n, noverlap=⌊r·n⌋, nfft=Nfft,
    detrend=False, scaling='density', average=average)``. ``x`` and ``y`` must have the same number of
    samples; their leading (channel) shapes broadcast (e.g. one reference against many responses).
    """
    _validate_average(average, ("mean", "median"))
    xb, yb, grid = _pair(x, y, fs, segment_samples, segment_s, overlap, nfft, window, periodic)
    _, _, pxy = _cross_from_grid(xb, yb, grid, average)
    n_freq = grid.nfft // 2 + 1
    return CrossSpectrumResult(
        freq_hz=grid.freq_hz,
        csd=pxy.reshape((*xb.shape[:-1], n_freq)),
        grid=grid,
        average=average,
        unit_x=unit_x,
        unit_y=unit_y,
    )


def _coherence(pxx: FloatArray, pyy: FloatArray, pxy: ComplexArray) -> FloatArray:
    denominator = pxx * pyy
    with np.errstate(divide="ignore", invalid="ignore"):
        value = np.where(
            denominator > 0, np.abs(pxy) ** 2 / np.where(denominator > 0, denominator, 1.0), np.nan
        )
    return np.asarray(value, dtype=np.float64)


def coherence(
    x: ArrayLike,
    y: ArrayLike,
    fs: float,
    *,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
) -> CoherenceResult:
    """Magnitude-squared coherence ``|P_xy|²/(P_xx P_yy)`` (mean averaging) on one segment grid.

    Equals ``scipy.signal.coherence(x, y, fs, window=w, nperseg=n, noverlap=⌊r·n⌋, nfft=Nfft,
    detrend=False)``. With a single segment it is identically 1 — use several segments.
    """
    xb, yb, grid = _pair(x, y, fs, segment_samples, segment_s, overlap, nfft, window, periodic)
    pxx, pyy, pxy = _cross_from_grid(xb, yb, grid, "mean")
    n_freq = grid.nfft // 2 + 1
    return CoherenceResult(
        freq_hz=grid.freq_hz,
        coherence=_coherence(pxx, pyy, pxy).reshape((*xb.shape[:-1], n_freq)),
        grid=grid,
    )


def transfer_function_h1(
    x: ArrayLike,
    y: ArrayLike,
    fs: float,
    *,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
    unit_x: str = "",
    unit_y: str = "",
) -> TransferFunctionResult:
    """H1 estimate ``H1(f) = P_xy(f) / P_xx(f)`` (x = input, y = output), with its coherence.

    All three spectra come from one pass over the same segment grid (mean averaging), so they are
    mutually consistent; H1 is unbiased by noise on the output ``y``.
    """
    xb, yb, grid = _pair(x, y, fs, segment_samples, segment_s, overlap, nfft, window, periodic)
    pxx, pyy, pxy = _cross_from_grid(xb, yb, grid, "mean")
    shape = (*xb.shape[:-1], grid.nfft // 2 + 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        h1 = np.where(pxx > 0, pxy / np.where(pxx > 0, pxx, 1.0), np.nan + 0j)
    return TransferFunctionResult(
        freq_hz=grid.freq_hz,
        h1=np.asarray(h1, dtype=np.complex128).reshape(shape),
        coherence=_coherence(pxx, pyy, pxy).reshape(shape),
        pxx=pxx.reshape(shape),
        pyy=pyy.reshape(shape),
        pxy=pxy.reshape(shape),
        grid=grid,
        unit_x=unit_x,
        unit_y=unit_y,
    )
