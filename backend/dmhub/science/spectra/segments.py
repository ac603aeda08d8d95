"""The segment grid of the manual's ``psd_average`` (App. VI.2) and the blocked segment FFT engine every
spectral estimate is built on.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Final, Literal, get_args

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view
from numpy.typing import NDArray

from dmhub.science._lazy import lazy_module
from dmhub.science.validate import as_number, check_fs, is_integer
from dmhub.science.windows import WindowName, get_window, validate_window_name

sp_fft = lazy_module("scipy.fft")

AverageName = Literal["mean", "median", "max-hold"]
AVERAGE_NAMES: Final[tuple[str, ...]] = get_args(AverageName)

BandEdges = Literal["fractional", "whole"]
OctaveBase = Literal[10, 2]

#: Working-memory budget of one block of segments in the FFT engine [bytes].
#: Bytes of windowed segments one block of the Welch loop holds (:func:`_segment_ffts`); its FFT is as large.
BLOCK_BUDGET_BYTES: Final[int] = 4 * 1024 * 1024
_BLOCK_BUDGET_BYTES = BLOCK_BUDGET_BYTES
#: Tolerance for "r·n is an integer", "segment_s·fs is an integer" and frequency comparisons.
_INTEGER_TOLERANCE: Final[float] = 1e-9

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


@dataclass(frozen=True)
class SegmentGrid:
    """The segment grid and window shared by every estimate computed from the same parameters.

    Attributes
    ----------
    fs_hz : float
        Sampling frequency [Hz].
    n_samples : int
        Record length ``n_sig`` [samples].
    segment_samples : int
        Segment length ``n`` [samples] (the manual's ``fix(t_ave/dt)``).
    nfft : int
        FFT length ``Nfft >= n`` (zero padding when larger).
    overlap : float
        Requested overlap ratio ``r`` (0 <= r < 1).
    overlap_samples : int
        ``⌊r·n⌋``: samples shared by consecutive segments.
    step_samples : int
        ``n - overlap_samples``: distance between segment starts.
    n_segments : int
        Number of segments averaged (the manual's ``n_average``).
    window : str
        Window of table VI.1-1.
    periodic : bool
        Whether the periodic (DFT-even) window variant was used.
    """

    fs_hz: float
    n_samples: int
    segment_samples: int
    nfft: int
    overlap: float
    overlap_samples: int
    step_samples: int
    n_segments: int
    window: str
    periodic: bool

    @property
    def df_hz(self) -> float:
        """Bin spacing ``fs / Nfft`` [Hz]."""
        return self.fs_hz / self.nfft

    @property
    def segment_s(self) -> float:
        """Segment duration ``n / fs`` [s] (the manual's ``t_ave``)."""
        return self.segment_samples / self.fs_hz

    @property
    def freq_hz(self) -> FloatArray:
        """One-sided frequencies ``rfftfreq(Nfft, 1/fs)`` [Hz]."""
        return np.asarray(sp_fft.rfftfreq(self.nfft, 1.0 / self.fs_hz), dtype=np.float64)

    def window_samples(self) -> FloatArray:
        """The window ``w`` of ``segment_samples`` samples."""
        return get_window(self.window, self.segment_samples, periodic=self.periodic)


def _floor_tolerant(value: float) -> int:
    """``⌊value⌋``, treating a value within 1e-9 below an integer as that integer."""
    return math.floor(value + _INTEGER_TOLERANCE)


def make_segment_grid(
    n_samples: int,
    fs: float,
    *,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName | str = "hanning",
    periodic: bool = False,
) -> SegmentGrid:
    """Validate the segmentation parameters and build the segment grid (App. VI.2 ``psd_average``).

    Parameters
    ----------
    n_samples : int
        Record length ``n_sig`` [samples].
    fs : float
        Sampling frequency [Hz].
    segment_samples, segment_s : int or float, optional
        Segment length in samples or seconds (at most one; ``segment_s`` becomes ``fix(segment_s·fs)``
        samples, the manual's ``n = fix(t_ave/dt)``). Default: the whole record (a periodogram).
    overlap : float
        Overlap ratio ``0 <= r < 1``.
    nfft : int, optional
        FFT length ``>= segment``; default the segment length.
    window : str
        Window of table VI.1-1.
    periodic : bool
        Periodic instead of symmetric window.

    Returns
    -------
    SegmentGrid
    """
    fs_value = check_fs(fs)
    validate_window_name(window)
    r_value = as_number(overlap)
    if r_value is None or not (math.isfinite(r_value) and 0.0 <= r_value < 1.0):
        raise ValueError(f"overlap={overlap!r} must be a ratio 0 <= overlap < 1")
    if segment_samples is not None and segment_s is not None:
        raise ValueError(f"give segment_samples={segment_samples!r} or segment_s={segment_s!r}, not both")
    if segment_samples is not None:
        if not is_integer(segment_samples) or segment_samples < 1:
            raise ValueError(f"segment_samples={segment_samples!r} must be a positive integer")
        n = int(segment_samples)
        label = f"segment_samples={n}"
    elif segment_s is not None:
        if not (math.isfinite(float(segment_s)) and float(segment_s) > 0):
            raise ValueError(f"segment_s={segment_s!r} must be a positive finite duration [s]")
        n = _floor_tolerant(float(segment_s) * fs_value)
        if n < 1:
            raise ValueError(f"segment_s={segment_s!r} is shorter than one sample at fs={fs_value:g} Hz")
        label = f"segment_s={segment_s!r} ({n} samples)"
    else:
        n = int(n_samples)
        label = f"segment_samples={n}"
    if n > n_samples:
        raise ValueError(f"{label} is longer than the record ({n_samples} samples)")
    if nfft is None:
        nfft_value = n
    else:
        if not is_integer(nfft) or nfft < 1:
            raise ValueError(f"nfft={nfft!r} must be a positive integer")
        nfft_value = int(nfft)
        if nfft_value < n:
            raise ValueError(f"nfft={nfft_value} is shorter than the segment ({n} samples)")
    r = float(r_value)
    n_overlap = min(_floor_tolerant(r * n), n - 1)
    step = n - n_overlap
    n_segments = (n_samples - n_overlap) // step
    return SegmentGrid(
        fs_hz=fs_value,
        n_samples=int(n_samples),
        segment_samples=n,
        nfft=nfft_value,
        overlap=r,
        overlap_samples=n_overlap,
        step_samples=step,
        n_segments=n_segments,
        window=str(window),
        periodic=bool(periodic),
    )


def _block_size(n_channels: int, grid: SegmentGrid) -> int:
    n_freq = grid.nfft // 2 + 1
    # windowed segment (float), FFT (complex, 2 floats per bin), |X|² and a temporary (2 floats per bin)
    bytes_per_segment = 8 * n_channels * (grid.segment_samples + 4 * n_freq)
    return max(1, min(grid.n_segments, _BLOCK_BUDGET_BYTES // max(bytes_per_segment, 1)))


def _segment_ffts(x2d: FloatArray, grid: SegmentGrid) -> Iterator[ComplexArray]:
    """Yield the windowed segment FFTs, block by block, shape ``(channels, block, n_freq)``."""
    win = grid.window_samples()
    frames = sliding_window_view(x2d, grid.segment_samples, axis=-1)[:, :: grid.step_samples]
    frames = frames[:, : grid.n_segments]
    block = _block_size(x2d.shape[0], grid)
    buffer = np.empty((x2d.shape[0], block, grid.segment_samples), dtype=np.float64)
    for start in range(0, grid.n_segments, block):
        chunk = frames[:, start : start + block]
        windowed = buffer[:, : chunk.shape[1]]
        np.multiply(chunk, win, out=windowed)
        yield np.asarray(sp_fft.rfft(windowed, n=grid.nfft, axis=-1), dtype=np.complex128)


def _one_sided_factor(grid: SegmentGrid) -> FloatArray:
    """``c_k / (fs Σw²)``: 1 at DC (and Nyquist for even Nfft), 2 elsewhere (App. VI.2)."""
    win = grid.window_samples()
    n_freq = grid.nfft // 2 + 1
    factor = np.full(n_freq, 2.0, dtype=np.float64)
    factor[0] = 1.0
    if grid.nfft % 2 == 0:
        factor[-1] = 1.0
    return factor / (grid.fs_hz * float(np.dot(win, win)))


def median_bias(n_segments: int) -> float:
    """Ratio of the median to the mean of ``n`` χ²₂ periodogram values (Allen et al. 2012, App. B).

    ``1 + Σ_{i=1}^{(n-1)//2} (1/(2i+1) - 1/(2i))``; tends to ln 2. ``scipy.signal.welch(average='median')``
    divides the median by this; so does :func:`psd_welch`.
    """
    if not is_integer(n_segments) or n_segments < 1:
        raise ValueError(f"n_segments={n_segments!r} must be a positive integer")
    ii_2 = 2.0 * np.arange(1.0, (int(n_segments) - 1) // 2 + 1)
    return float(1.0 + np.sum(1.0 / (ii_2 + 1.0) - 1.0 / ii_2))


def _validate_average(average: str, allowed: tuple[str, ...] = AVERAGE_NAMES) -> None:
    if average not in allowed:
        raise ValueError(f"average={average!r} is not one of {', '.join(allowed)}")
