"""One-sided PSD by Welch averaging or the periodogram (§6.3.1.1, App. VI.2), with mean, median or
max-hold averaging.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.spectra.segments import (
    AverageName,
    FloatArray,
    SegmentGrid,
    _floor_tolerant,
    _one_sided_factor,
    _segment_ffts,
    _validate_average,
    make_segment_grid,
    median_bias,
)
from dmhub.science.validate import as_signal, check_fs
from dmhub.science.windows import WindowName


@dataclass(frozen=True)
class PsdResult:
    """One-sided power spectral density (eq. 6.3.1.1-7/-9, App. VI.2).

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        ``(n_freq,)`` = ``rfftfreq(nfft, 1/fs)`` [Hz].
    psd : NDArray[np.float64]
        ``(..., n_freq)`` one-sided PSD [unit²/Hz]; leading axes are the channels of ``x``.
    df_hz : float
        Bin spacing ``fs / nfft`` [Hz].
    fs_hz : float
        Sampling frequency [Hz].
    window : str
        Window of table VI.1-1 (power loss compensated by ``Σw²``).
    periodic : bool
        Periodic window variant used.
    segment_samples : int
        Segment length ``n`` [samples].
    nfft : int
        FFT length.
    overlap : float
        Overlap ratio ``r``.
    n_segments : int
        Segments averaged.
    average : str
        ``"mean"``, ``"median"`` (bias-corrected) or ``"max-hold"``.
    unit : str
        Unit of ``x`` (e.g. ``"N"``); ``psd`` is in unit²/Hz.
    processing : tuple[str, ...]
        Later operations applied to this spectrum (smoothing, recolouring), in order; empty for a
        plain estimate.
    """

    freq_hz: FloatArray
    psd: FloatArray
    df_hz: float
    fs_hz: float
    window: str
    periodic: bool
    segment_samples: int
    nfft: int
    overlap: float
    n_segments: int
    average: str
    unit: str
    processing: tuple[str, ...] = ()

    @property
    def overlap_samples(self) -> int:
        """``⌊r·n⌋`` samples shared by consecutive segments."""
        return min(_floor_tolerant(self.overlap * self.segment_samples), self.segment_samples - 1)

    @property
    def segment_s(self) -> float:
        """Segment duration ``n / fs`` [s]."""
        return self.segment_samples / self.fs_hz


def _psd_from_grid(x: FloatArray, grid: SegmentGrid, average: str) -> FloatArray:
    lead = x.shape[:-1]
    x2d = np.ascontiguousarray(x.reshape(-1, x.shape[-1]))
    n_channels = x2d.shape[0]
    n_freq = grid.nfft // 2 + 1
    if average == "median":
        every = np.empty((n_channels, grid.n_segments, n_freq), dtype=np.float64)
    else:
        accumulated = np.zeros((n_channels, n_freq), dtype=np.float64)
    start = 0
    for spectra in _segment_ffts(x2d, grid):
        power = np.square(spectra.real)
        power += np.square(spectra.imag)
        k = power.shape[1]
        if average == "mean":
            accumulated += power.sum(axis=1)
        elif average == "max-hold":
            np.maximum(accumulated, power.max(axis=1), out=accumulated)
        else:
            every[:, start : start + k] = power
        start += k
    if average == "mean":
        result = accumulated / grid.n_segments
    elif average == "max-hold":
        result = accumulated
    else:
        result = np.median(every, axis=1) / median_bias(grid.n_segments)
    result *= _one_sided_factor(grid)
    return result.reshape((*lead, n_freq))


def psd_welch(
    x: ArrayLike,
    fs: float,
    *,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
    average: AverageName = "mean",
    unit: str = "",
) -> PsdResult:
    """One-sided PSD by the direct (periodogram / Welch) method of App. VI.2 (eq. 6.3.1.1-7, -9).

    ``PSD_k = c_k ⟨|FFT_Nfft(x_seg · w)_k|²⟩ / (fs Σw²)`` with ``c_k = 1`` at DC and Nyquist and 2
    elsewhere — the manual's ``psd_average`` (``Nfft = n``) and
    ``scipy.signal.welch(..., scaling='density', detrend=False)`` on the same grid.

    Parameters
    ----------
    x : array_like
        ``(..., n_samples)`` real signal(s) [unit]; all leading axes (channels) are processed at once.
    fs : float
        Sampling frequency [Hz].
    segment_samples, segment_s : optional
        Segment length ``n`` in samples, or ``t_ave`` in seconds (``n = fix(t_ave·fs)``). At most one;
        default the whole record (periodogram).
    overlap : float
        Overlap ratio ``r``, ``0 <= r < 1`` (default 0.5). ``⌊r·n⌋`` samples are shared.
    nfft : int, optional
        FFT length ``>= n``; zero padding when larger. Default ``n``.
    window : {"hanning", "rectangular", "hamming", "blackman-harris", "flattop"}
        Window of table VI.1-1; its power loss is compensated (``Σw²``).
    periodic : bool
        Use the periodic window variant (default: the table's symmetric form).
    average : {"mean", "median", "max-hold"}
        Segment averaging; see the module notes (median is bias-corrected as scipy's).
    unit : str
        Unit of ``x`` for the record (the PSD is in unit²/Hz).

    Returns
    -------
    PsdResult

    Raises
    ------
    ValueError
        Naming the parameter: empty or non-finite ``x``, ``fs <= 0``, unknown ``window`` or
        ``average``, ``overlap`` outside [0, 1), segment longer than the record, ``nfft < segment``.
    """
    return _psd_with_grid(
        x,
        fs,
        segment_samples=segment_samples,
        segment_s=segment_s,
        overlap=overlap,
        nfft=nfft,
        window=window,
        periodic=periodic,
        average=average,
        unit=unit,
    )[0]


def _psd_with_grid(
    x: ArrayLike,
    fs: float,
    *,
    segment_samples: int | None,
    segment_s: float | None,
    overlap: float,
    nfft: int | None,
    window: str,
    periodic: bool,
    average: str,
    unit: str,
) -> tuple[PsdResult, SegmentGrid]:
    fs_value = check_fs(fs)
    signal = as_signal(x)
    _validate_average(average)
    grid = make_segment_grid(
        signal.shape[-1],
        fs_value,
        segment_samples=segment_samples,
        segment_s=segment_s,
        overlap=overlap,
        nfft=nfft,
        window=window,
        periodic=periodic,
    )
    psd = PsdResult(
        freq_hz=grid.freq_hz,
        psd=_psd_from_grid(signal, grid, average),
        df_hz=grid.df_hz,
        fs_hz=grid.fs_hz,
        window=grid.window,
        periodic=grid.periodic,
        segment_samples=grid.segment_samples,
        nfft=grid.nfft,
        overlap=grid.overlap,
        n_segments=grid.n_segments,
        average=average,
        unit=unit,
    )
    return psd, grid


def _grid_of(psd: PsdResult) -> SegmentGrid:
    n_overlap = psd.overlap_samples
    return SegmentGrid(
        fs_hz=psd.fs_hz,
        n_samples=(psd.n_segments - 1) * (psd.segment_samples - n_overlap) + psd.segment_samples,
        segment_samples=psd.segment_samples,
        nfft=psd.nfft,
        overlap=psd.overlap,
        overlap_samples=n_overlap,
        step_samples=psd.segment_samples - n_overlap,
        n_segments=psd.n_segments,
        window=psd.window,
        periodic=psd.periodic,
    )


def _enbw_hz(grid: SegmentGrid) -> float:
    win = grid.window_samples()
    return grid.fs_hz * float(np.dot(win, win)) / float(np.sum(win)) ** 2
