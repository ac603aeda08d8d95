"""Spectra of the manual's §6.3.1.1 and App. VI: PSD (Welch / periodogram), amplitude, phase, energy,
narrowband power, band power, 1/n-octave bands, cumulative RMS, smoothing, cross spectra.

Every estimate is returned as a frozen dataclass holding the parameters it was computed with and the
signal's unit (for provenance; phase in rad and coherence, being dimensionless, carry no unit).

Every spectral estimate here is built on one *segment grid*, the manual's program ``psd_average``
(App. VI.2): a record of ``n_sig`` samples is cut into segments of ``n`` samples overlapping by the ratio
``r``; the step between segment starts is ``n - n_overlap`` with ``n_overlap = ⌊r·n⌋`` (``r·n`` within
1e-9 of an integer counts as that integer), and the number of segments is
``n_average = ⌊(n_sig - n_overlap) / step⌋`` — the manual's ``fix((n_sig - r·n)/((1 - r)·n))`` whenever
``r·n`` is an integer (the only case in which the manual's 1-based indexing ``(k-1)(1-r)n + 1`` is valid
MATLAB) and scipy's ``(n - noverlap) // hop``. Each segment is multiplied by the window, transformed
with an ``Nfft``-point FFT (zero padding when ``Nfft > n``), and the one-sided density

    PSD_k = c_k |X_k|² / (fs Σw²),   c_k = 1 at DC and Nyquist, 2 elsewhere,

is averaged over the segments. With ``Nfft = n`` this is *exactly* the manual's
``2 (|X| dt)² / t_ave / (Σw²/Nfft)``; with ``Nfft > n`` it is the form that keeps Parseval
(``Σ PSD Δf = Σ (x w)² / Σ w²``) — the manual's program cannot zero-pad (it indexes ``win(i)`` up to
``Nfft``, and with ``t_ave = n·dt`` it would be ``Nfft/n`` too large). It equals
``scipy.signal.welch(x, fs, window=w, nperseg=n, noverlap=n_overlap, nfft=Nfft, detrend=False,
scaling='density')``; the tests check both to ≤ 1e-12.

The engine processes all channels at once (leading axes of ``x``) and blocks of segments at a time, so
its working memory stays a few MiB above the result whatever the record length.

Averaging (``average``):

* ``"mean"`` — the manual's arithmetic mean over segments.
* ``"median"`` — the median over segments divided by the bias of the median of χ²₂ variables
  (Allen et al. 2012, App. B), exactly as ``scipy.signal.welch(average='median')``, so that for Gaussian
  noise it estimates the same PSD as the mean while ignoring transient outliers. (The correction assumes
  2 degrees of freedom per bin; the DC and Nyquist bins have 1, where it is slightly off — as in scipy.)
* ``"max-hold"`` — the largest segment PSD per bin (no correction; an envelope, not an estimate of the
  mean PSD).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, replace
from typing import Final, Literal, get_args

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_module
from dmhub.science.windows import WindowName, get_window, validate_window_name

sp_fft = lazy_module("scipy.fft")

AverageName = Literal["mean", "median", "max-hold"]
AVERAGE_NAMES: Final[tuple[str, ...]] = get_args(AverageName)

BandEdges = Literal["fractional", "whole"]
OctaveBase = Literal[10, 2]

#: Working-memory budget of one block of segments in the FFT engine [bytes].
_BLOCK_BUDGET_BYTES: Final[int] = 4 * 1024 * 1024
#: Tolerance for "r·n is an integer", "segment_s·fs is an integer" and frequency comparisons.
_INTEGER_TOLERANCE: Final[float] = 1e-9

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


# --------------------------------------------------------------------------------------------------
# Segment grid
# --------------------------------------------------------------------------------------------------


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


def _as_float(value: object) -> float | None:
    """``float(value)`` for a real number (not bool), else ``None``."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        return None
    return float(value)


def _validate_fs(fs: float) -> float:
    value = _as_float(fs)
    if value is None or not (math.isfinite(value) and value > 0):
        raise ValueError(f"fs={fs!r} must be a positive finite sampling frequency [Hz]")
    return value


def _as_signal(x: ArrayLike, name: str = "x") -> FloatArray:
    array = np.asarray(x)
    if np.iscomplexobj(array):
        raise ValueError(f"{name} must be real-valued (got dtype {array.dtype})")
    if array.dtype.kind not in "biuf":
        raise ValueError(f"{name} must be a numeric array (got dtype {array.dtype})")
    array = np.asarray(array, dtype=np.float64)
    if array.ndim == 0:
        raise ValueError(f"{name} must have at least one axis of samples (got a scalar)")
    if array.shape[-1] == 0 or array.size == 0:
        raise ValueError(f"{name} is empty (shape {array.shape}); the last axis holds the samples")
    if not np.all(np.isfinite(array)):
        n_bad = int(np.count_nonzero(~np.isfinite(array)))
        raise ValueError(f"{name} contains {n_bad} non-finite value(s) (NaN or inf)")
    return array


def _is_integer(value: object) -> bool:
    return isinstance(value, (int, np.integer)) and not isinstance(value, bool)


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
    fs_value = _validate_fs(fs)
    validate_window_name(window)
    r_value = _as_float(overlap)
    if r_value is None or not (math.isfinite(r_value) and 0.0 <= r_value < 1.0):
        raise ValueError(f"overlap={overlap!r} must be a ratio 0 <= overlap < 1")
    if segment_samples is not None and segment_s is not None:
        raise ValueError(f"give segment_samples={segment_samples!r} or segment_s={segment_s!r}, not both")
    if segment_samples is not None:
        if not _is_integer(segment_samples) or segment_samples < 1:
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
        if not _is_integer(nfft) or nfft < 1:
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
    if not _is_integer(n_segments) or n_segments < 1:
        raise ValueError(f"n_segments={n_segments!r} must be a positive integer")
    ii_2 = 2.0 * np.arange(1.0, (int(n_segments) - 1) // 2 + 1)
    return float(1.0 + np.sum(1.0 / (ii_2 + 1.0) - 1.0 / ii_2))


def _validate_average(average: str, allowed: tuple[str, ...] = AVERAGE_NAMES) -> None:
    if average not in allowed:
        raise ValueError(f"average={average!r} is not one of {', '.join(allowed)}")


# --------------------------------------------------------------------------------------------------
# PSD
# --------------------------------------------------------------------------------------------------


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
    fs_value = _validate_fs(fs)
    signal = _as_signal(x)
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


# --------------------------------------------------------------------------------------------------
# Amplitude, energy, narrowband power
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class AmplitudeSpectrumResult:
    """One-sided amplitude spectrum ``A_o = 2|X|`` corrected for the window's coherent gain
    (eq. 6.3.1.1-4, App. VI.1.5.2 (2)).

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        Frequencies [Hz].
    amplitude : NDArray[np.float64]
        ``(..., n_freq)`` zero-to-peak amplitude [unit]: a sine ``A sin(2πf0 t)`` centred on a bin reads
        ``A`` there (DC reads the mean). Segments are power-averaged (``sqrt⟨|X|²⟩``, the mode given by
        ``average``), so for noise this is ``sqrt(2 · PSD · ENBW_Hz)``.
    grid : SegmentGrid
        Segment grid and window (``"flattop"`` by default: scalloping +0.0023 / -0.0098 dB, see
        :func:`amplitude_spectrum`).
    average : str
        Segment averaging.
    unit : str
        Unit of ``x`` and of ``amplitude``.
    correction : str
        Always ``"coherent-gain"`` (``Σw``), recorded for provenance.
    """

    freq_hz: FloatArray
    amplitude: FloatArray
    grid: SegmentGrid
    average: str
    unit: str
    correction: str = "coherent-gain"


def amplitude_from_psd(psd: PsdResult) -> AmplitudeSpectrumResult:
    """Coherent-gain-corrected one-sided amplitude from a PSD of the same grid.

    ``A_k = sqrt(c_k · PSD_k · ENBW_Hz)``, ``ENBW_Hz = fs Σw² / (Σw)²``, ``c_k = 2`` except at DC and
    Nyquist (1) — algebraically ``A = c_k'·sqrt⟨|X|²⟩ / Σw`` with ``c' = 2`` (1 at DC/Nyquist).
    The result's ``grid.n_samples`` is the span the segments cover (a PSD does not keep the record
    length, which may exceed it by less than one step).
    """
    return _amplitude(psd, _grid_of(psd))


def _amplitude(psd: PsdResult, grid: SegmentGrid) -> AmplitudeSpectrumResult:
    factor = np.full(psd.freq_hz.shape, 2.0)
    factor[0] = 1.0
    if psd.nfft % 2 == 0:
        factor[-1] = 1.0
    amplitude = np.sqrt(psd.psd * factor * _enbw_hz(grid))
    return AmplitudeSpectrumResult(
        freq_hz=psd.freq_hz, amplitude=amplitude, grid=grid, average=psd.average, unit=psd.unit
    )


def amplitude_spectrum(
    x: ArrayLike,
    fs: float,
    *,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "flattop",
    periodic: bool = False,
    average: AverageName = "mean",
    unit: str = "",
) -> AmplitudeSpectrumResult:
    """One-sided zero-to-peak amplitude spectrum with coherent-gain correction (eq. 6.3.1.1-4).

    Parameters are those of :func:`psd_welch` (default window ``"flattop"``, for line amplitudes as the
    manual recommends). The coherent gain ``Σw`` (App. VI.1.5.2 (2)) makes a bin-centred sine of
    amplitude ``A`` read exactly ``A``; off-centre, its peak bin reads ``A`` times the window's own
    amplitude response ``|W(δ)|/W(0)`` at the distance ``δ`` (bins of ``fs/n``) to the nearest bin — the
    scalloping. For the MATLAB flattop coefficients of table VI.1-1 (measured over offsets 0 … 0.5 bin,
    ``tests/science/test_spectra.py``):

    * ``Nfft = n``: from +0.0269 % (δ = 0.274) down to **-0.1125 %** at δ = 0.5 (-0.00978 dB; the
      periodic window and the large-``n`` limit; the symmetric form's ``N - 1`` denominator widens the
      main lobe slightly and gives -0.1120 % at n = 2048, -0.1087 % at n = 256). The loss exceeds 0.1 %
      only for δ > 0.4918 bin; it is a property of the coefficients, not of the normalisation;
    * ``Nfft >= 2n`` (**recommended for line amplitudes**): no frequency is more than 0.25 bin of
      ``fs/n`` from a bin and the error lies in [0, +0.027 %] — within 0.1 % at every frequency (more
      than a few bins from DC and Nyquist, where the negative-frequency image leaks in).

    The default ``nfft`` is the segment length, as for :func:`psd_welch`; pass ``nfft=2 * n``.

    Returns
    -------
    AmplitudeSpectrumResult
    """
    psd, grid = _psd_with_grid(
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
    )
    return _amplitude(psd, grid)


@dataclass(frozen=True)
class EnergySpectrumResult:
    """One-sided energy spectrum ``2|X(f)|²`` per segment, ``X(f) ≈ Δt·FFT`` (§6.3.1.1 (3)).

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        Frequencies [Hz].
    energy : NDArray[np.float64]
        ``(..., n_freq)`` energy spectral density of one segment [unit²·s/Hz], window power loss
        compensated and averaged over the segments: ``energy = PSD · t_ave`` (eq. 6.3.1.1-7 with
        ``T = t_ave``), i.e. ``c_k (Δt |FFT_k|)² · n / Σw²``.
    grid : SegmentGrid
    average : str
    unit : str
        Unit of ``x`` (energy is in unit²·s/Hz).
    """

    freq_hz: FloatArray
    energy: FloatArray
    grid: SegmentGrid
    average: str
    unit: str


def energy_spectrum(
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
) -> EnergySpectrumResult:
    """Energy spectrum (§6.3.1.1 (3)): the PSD times the segment duration ``t_ave``.

    Parameters are those of :func:`psd_welch`.
    """
    psd, grid = _psd_with_grid(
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
    )
    return EnergySpectrumResult(
        freq_hz=psd.freq_hz, energy=psd.psd * grid.segment_s, grid=grid, average=average, unit=unit
    )


@dataclass(frozen=True)
class NarrowbandResult:
    """Narrowband power ``sqrt(PSD·Δf)`` per bin (the manual's ``rms_average``, App. VI.2).

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        Frequencies [Hz].
    rms : NDArray[np.float64]
        ``(..., n_freq)`` RMS in each bin [unit rms]. A line under-reads by ``sqrt(ENBW_bins)`` (0.816
        for Hanning); take line amplitudes from :func:`band_power` over the line's bins.
    df_hz : float
        Bin width ``fs / Nfft`` [Hz].
    unit : str
        Unit of ``rms``.
    source : PsdResult
        The PSD it was computed from (parameters for provenance).
    """

    freq_hz: FloatArray
    rms: FloatArray
    df_hz: float
    unit: str
    source: PsdResult


def narrowband_rms(psd: PsdResult) -> NarrowbandResult:
    """Narrowband power ``sqrt(PSD·Δf)``, ``Δf = fs/Nfft`` — the manual's ``rms_average`` (App. VI.2)."""
    return NarrowbandResult(
        freq_hz=psd.freq_hz,
        rms=np.sqrt(psd.psd * psd.df_hz),
        df_hz=psd.df_hz,
        unit=psd.unit,
        source=psd,
    )


# --------------------------------------------------------------------------------------------------
# Band power, octave bands, cumulative RMS
# --------------------------------------------------------------------------------------------------


def _bin_cells(psd: PsdResult) -> tuple[FloatArray, FloatArray]:
    """Cell ``[f_k - Δf/2, f_k + Δf/2]`` of each bin, clipped to ``[0, fs/2]``."""
    half = 0.5 * psd.df_hz
    lower = np.maximum(psd.freq_hz - half, 0.0)
    upper = np.minimum(psd.freq_hz + half, 0.5 * psd.fs_hz)
    return lower, upper


def band_weights(
    psd: PsdResult, f1_hz: float, f2_hz: float, *, edges: BandEdges = "fractional"
) -> FloatArray:
    """Weight of each bin in the band ``[f1, f2]`` (see :func:`band_power`)."""
    nyquist = 0.5 * psd.fs_hz
    for name, value in (("f1_hz", f1_hz), ("f2_hz", f2_hz)):
        if not math.isfinite(float(value)):
            raise ValueError(f"{name}={value!r} must be finite")
        if float(value) < 0:
            raise ValueError(f"{name}={value!r} must be >= 0 Hz")
        if float(value) > nyquist * (1 + _INTEGER_TOLERANCE):
            raise ValueError(f"{name}={value!r} is above the Nyquist frequency ({nyquist:g} Hz)")
    f1, f2 = float(f1_hz), float(f2_hz)
    if not f1 < f2:
        raise ValueError(f"f1_hz={f1_hz!r} must be below f2_hz={f2_hz!r}")
    if edges == "fractional":
        lower, upper = _bin_cells(psd)
        covered = np.clip(np.minimum(upper, f2) - np.maximum(lower, f1), 0.0, None)
        return np.asarray(covered / (upper - lower), dtype=np.float64)
    if edges == "whole":
        tol = _INTEGER_TOLERANCE * psd.df_hz
        inside = (psd.freq_hz >= f1 - tol) & (psd.freq_hz <= f2 + tol)
        return inside.astype(np.float64)
    raise ValueError(f"edges={edges!r} is not one of fractional, whole")


@dataclass(frozen=True)
class BandPowerResult:
    """Band power ``P_s(f1 < f < f2)`` (eq. 6.3.1.1-11) or band RMS ``sqrt(P_s)`` (§6.3.1.1 (5)).

    Attributes
    ----------
    value : float | NDArray[np.float64]
        Band power [unit²] (``quantity="power"``) or band RMS [unit rms] (``quantity="rms"``); a float
        for a single-channel PSD, else an array of the PSD's leading (channel) shape.
    quantity : str
        ``"power"`` or ``"rms"``.
    unit : str
        Unit of the signal (the PSD is in unit²/Hz); :attr:`value_unit` is the unit of ``value``.
    f1_hz, f2_hz : float
        Band limits used [Hz].
    edges : str
        ``"fractional"`` or ``"whole"`` (see :func:`band_power`).
    bins : NDArray[np.int64]
        ``(n_bins,)`` indices of the bins that contributed (non-zero weight).
    weights : NDArray[np.float64]
        ``(n_bins,)`` their weights: the fraction of each bin's cell inside the band (``"fractional"``)
        or 1 (``"whole"``).
    df_hz : float
        Bin width ``fs / Nfft`` [Hz]; ``P_s = Δf · Σ_k weight_k · PSD_k``.
    """

    value: float | FloatArray
    quantity: str
    unit: str
    f1_hz: float
    f2_hz: float
    edges: str
    bins: NDArray[np.int64]
    weights: FloatArray
    df_hz: float

    @property
    def value_unit(self) -> str:
        """Unit of :attr:`value`: ``"unit^2"`` for power, ``"unit rms"`` for rms (``""`` if unitless)."""
        if not self.unit:
            return ""
        u = self.unit if " " not in self.unit else f"({self.unit})"
        return f"{u}^2" if self.quantity == "power" else f"{self.unit} rms"


def _band_power(psd: PsdResult, f1_hz: float, f2_hz: float, edges: BandEdges) -> BandPowerResult:
    weights = band_weights(psd, f1_hz, f2_hz, edges=edges)
    power = np.asarray(psd.psd @ weights, dtype=np.float64) * psd.df_hz
    bins = np.flatnonzero(weights > 0).astype(np.int64)
    return BandPowerResult(
        value=float(power) if power.ndim == 0 else power,
        quantity="power",
        unit=psd.unit,
        f1_hz=float(f1_hz),
        f2_hz=float(f2_hz),
        edges=str(edges),
        bins=bins,
        weights=np.asarray(weights[bins], dtype=np.float64),
        df_hz=psd.df_hz,
    )


def band_power(
    psd: PsdResult, f1_hz: float, f2_hz: float, *, edges: BandEdges = "fractional"
) -> BandPowerResult:
    """Band power ``P_s(f1 < f < f2) = ∫ E(f) df`` over ``[f1, f2]`` (eq. 6.3.1.1-11) [unit²].

    Each bin ``k`` stands for the cell ``[f_k - Δf/2, f_k + Δf/2]`` clipped to ``[0, fs/2]`` and
    carries the power ``PSD_k·Δf`` (the DC and Nyquist bins keep their full ``PSD·Δf``: their one-sided
    density was not doubled, so this is what sums to the variance).

    * ``edges="fractional"`` (default): a bin contributes ``PSD_k·Δf`` times the fraction of its cell
      inside ``[f1, f2]``. Adjacent bands add up exactly, ``[0, fs/2]`` gives the whole power
      (Parseval), and the result is continuous in ``f1`` and ``f2``.
    * ``edges="whole"``: bins with ``f1 <= f_k <= f2`` contribute fully, the others not at all.

    Parameters
    ----------
    psd : PsdResult
    f1_hz, f2_hz : float
        Band limits, ``0 <= f1 < f2 <= fs/2`` [Hz].
    edges : {"fractional", "whole"}

    Returns
    -------
    BandPowerResult
        ``value`` [unit²]: a float for a single-channel PSD, else an array of the leading (channel)
        shape; with the band, the bins and weights used and ``Δf``.
    """
    return _band_power(psd, f1_hz, f2_hz, edges)


def band_rms(
    psd: PsdResult, f1_hz: float, f2_hz: float, *, edges: BandEdges = "fractional"
) -> BandPowerResult:
    """Band RMS ``sqrt(P_s(f1, f2))`` [unit rms] (§6.3.1.1 (5), eq. 6.3.1.1-11); bins as in
    :func:`band_power`. Returns a :class:`BandPowerResult` with ``quantity="rms"``."""
    power = _band_power(psd, f1_hz, f2_hz, edges)
    value = power.value
    rms: float | FloatArray = math.sqrt(value) if isinstance(value, float) else np.sqrt(value)
    return replace(power, value=rms, quantity="rms")


@dataclass(frozen=True)
class OctaveBandResult:
    """Power per 1/b-octave band.

    Attributes
    ----------
    centre_hz, lower_hz, upper_hz : NDArray[np.float64]
        ``(n_bands,)`` exact mid-band and edge frequencies [Hz] (IEC 61260-1 formulas, not the rounded
        nominal labels such as 31.5 Hz).
    power : NDArray[np.float64]
        ``(..., n_bands)`` band power [unit²] (fractional edges, :func:`band_power`).
    rms : NDArray[np.float64]
        ``sqrt(power)`` [unit rms].
    fraction : int
        ``b`` of 1/b octave.
    base : int
        10: octave ratio ``G = 10^(3/10)`` (IEC 61260-1 recommended); 2: ``G = 2``.
    unit : str
        Unit of ``rms`` (``power`` is in unit²).
    f_min_hz, f_max_hz : float | None
        The range the bands were chosen in [Hz] (only bands entirely inside it are returned).
    df_hz : float | None
        Bin width of the PSD [Hz].
    edges : str
        Always ``"fractional"`` (:func:`band_power`).
    """

    centre_hz: FloatArray
    lower_hz: FloatArray
    upper_hz: FloatArray
    power: FloatArray
    rms: FloatArray
    fraction: int
    base: int
    unit: str
    f_min_hz: float | None = None
    f_max_hz: float | None = None
    df_hz: float | None = None
    edges: str = "fractional"


def octave_band_edges(
    f_min_hz: float, f_max_hz: float, *, fraction: int = 3, base: OctaveBase = 10
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Centre, lower and upper frequencies of the 1/b-octave bands lying entirely in ``[f_min, f_max]``.

    IEC 61260-1 (reference 1000 Hz): ``f_m = 1000·G^(x/b)`` for odd ``b``, ``1000·G^((2x+1)/(2b))`` for
    even ``b``; edges ``f_m·G^(∓1/(2b))``; ``G = 10^(3/10)`` (base 10) or 2 (base 2).
    """
    if not _is_integer(fraction) or fraction < 1:
        raise ValueError(f"fraction={fraction!r} must be a positive integer (1 = octave, 3 = third-octave)")
    if base not in (10, 2):
        raise ValueError(f"base={base!r} must be 10 or 2")
    if not (math.isfinite(f_min_hz) and f_min_hz > 0):
        raise ValueError(f"f_min_hz={f_min_hz!r} must be a positive frequency")
    if not (math.isfinite(f_max_hz) and f_max_hz > f_min_hz):
        raise ValueError(f"f_max_hz={f_max_hz!r} must be above f_min_hz={f_min_hz!r}")
    ratio = 10.0**0.3 if base == 10 else 2.0
    b = int(fraction)
    # exponent of G for the band centre: e(x) = x/b (odd b) or (2x+1)/(2b) (even b)
    offset = 0.0 if b % 2 == 1 else 0.5
    lo_exp = math.log(f_min_hz / 1000.0, ratio)
    hi_exp = math.log(f_max_hz / 1000.0, ratio)
    # need (x + offset)/b - 1/(2b) >= lo_exp and (x + offset)/b + 1/(2b) <= hi_exp
    x_first = math.ceil(b * lo_exp + 0.5 - offset - _INTEGER_TOLERANCE)
    x_last = math.floor(b * hi_exp - 0.5 - offset + _INTEGER_TOLERANCE)
    if x_last < x_first:
        raise ValueError(
            f"no complete 1/{b}-octave band fits between f_min_hz={f_min_hz:g} and f_max_hz={f_max_hz:g}"
        )
    x = np.arange(x_first, x_last + 1, dtype=np.float64)
    centre = 1000.0 * ratio ** ((x + offset) / b)
    half = ratio ** (1.0 / (2 * b))
    return centre, centre / half, centre * half


def octave_band_power(
    psd: PsdResult,
    *,
    fraction: int = 3,
    base: OctaveBase = 10,
    f_min_hz: float | None = None,
    f_max_hz: float | None = None,
) -> OctaveBandResult:
    """Band power per 1/b-octave band (eq. 6.3.1.1-11 per band), IEC 61260-1 base-10 bands by default.

    Parameters
    ----------
    psd : PsdResult
    fraction : int
        ``b``: 1 octave, 3 third-octave, …
    base : {10, 2}
        Octave ratio ``10^(3/10)`` (default, IEC 61260-1) or exactly 2.
    f_min_hz, f_max_hz : float, optional
        Only bands entirely inside ``[f_min, f_max]`` are returned; defaults ``Δf`` (keeps the DC bin
        out) and ``fs/2``. Bands narrower than a few ``Δf`` are poorly resolved (fractional bins).

    Returns
    -------
    OctaveBandResult
    """
    f_min = psd.df_hz if f_min_hz is None else float(f_min_hz)
    f_max = 0.5 * psd.fs_hz if f_max_hz is None else float(f_max_hz)
    if f_max > 0.5 * psd.fs_hz * (1 + _INTEGER_TOLERANCE):
        raise ValueError(f"f_max_hz={f_max_hz!r} is above the Nyquist frequency ({0.5 * psd.fs_hz:g} Hz)")
    centre, lower, upper = octave_band_edges(f_min, f_max, fraction=fraction, base=base)
    weights = np.stack(
        [
            band_weights(psd, float(lo), min(float(hi), 0.5 * psd.fs_hz))
            for lo, hi in zip(lower, upper, strict=True)
        ]
    )
    power = np.asarray(psd.psd @ weights.T, dtype=np.float64) * psd.df_hz
    return OctaveBandResult(
        centre_hz=centre,
        lower_hz=lower,
        upper_hz=upper,
        power=power,
        rms=np.sqrt(power),
        fraction=int(fraction),
        base=int(base),
        unit=psd.unit,
        f_min_hz=f_min,
        f_max_hz=f_max,
        df_hz=psd.df_hz,
    )


@dataclass(frozen=True)
class CumulativeRmsResult:
    """Cumulative RMS ``sqrt(Σ_{j<=k} PSD_j Δf)`` against frequency.

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        Frequencies [Hz].
    rms : NDArray[np.float64]
        ``(..., n_freq)``: RMS of everything from DC up to and including bin ``k`` (whole bins), [unit
        rms]; the last value is the total RMS (Parseval).
    unit : str
    source : PsdResult
    """

    freq_hz: FloatArray
    rms: FloatArray
    unit: str
    source: PsdResult


def cumulative_rms(psd: PsdResult) -> CumulativeRmsResult:
    """Cumulative RMS vs frequency: ``sqrt(Δf Σ_{j=0}^{k} PSD_j)`` (eq. 6.3.1.1-10 up to ``f_k``)."""
    return CumulativeRmsResult(
        freq_hz=psd.freq_hz,
        rms=np.sqrt(np.cumsum(psd.psd, axis=-1) * psd.df_hz),
        unit=psd.unit,
        source=psd,
    )


def smooth_psd(psd: PsdResult, n: int) -> PsdResult:
    """Average each estimate with its ``n`` neighbours on each side (eq. 8.2-7).

    ``Ŝ(ω_k) = 1/(2n+1) Σ_{m=-n}^{n} S̃(ω_{k+m})``. At the ends of the spectrum the sum runs only over
    the bins that exist (``max(0, k-n) … min(K-1, k+n)``) and is divided by their number — a truncated,
    one-sided-shrunk average, no padding. Summation is direct (no running sums), so bins many decades
    below a peak keep full relative precision.

    Parameters
    ----------
    psd : PsdResult
    n : int
        Half-width (``2n + 1`` estimates averaged); 0 returns the PSD unchanged.

    Returns
    -------
    PsdResult
        Same grid, ``processing`` extended with ``"smooth(n=…)"``.
    """
    if not _is_integer(n) or n < 0:
        raise ValueError(f"n={n!r} must be a non-negative integer (2n+1 bins averaged)")
    n_freq = psd.psd.shape[-1]
    half = min(int(n), n_freq - 1)
    total = psd.psd.copy()
    count = np.ones(n_freq, dtype=np.float64)
    for m in range(1, half + 1):
        total[..., m:] += psd.psd[..., :-m]
        total[..., :-m] += psd.psd[..., m:]
        count[m:] += 1.0
        count[:-m] += 1.0
    return replace(psd, psd=total / count, processing=(*psd.processing, f"smooth(n={int(n)})"))


# --------------------------------------------------------------------------------------------------
# Phase spectrum
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PhaseSpectrumResult:
    """Relative phase spectrum ``Δθ(f) = arg⟨X(f)·X*(f_b)⟩`` (eqs. 6.3.1.1-5, -6).

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        Frequencies [Hz].
    phase_rad : NDArray[np.float64]
        ``(..., n_freq)`` relative phase in ``(-π, π]`` [rad]; 0 at the reference bin.
    reference_hz : NDArray[np.float64]
        ``(...)`` reference frequency ``f_b`` per channel [Hz] (a bin frequency).
    reference_bin : NDArray[np.int64]
        ``(...)`` index of the reference bin per channel.
    cross : NDArray[np.complex128]
        ``(..., n_freq)`` segment average ``⟨X(f) X*(f_b)⟩`` of the windowed FFTs (un-normalised).
    grid : SegmentGrid
    reference : str
        ``"psd-maximum"`` or ``"given"``.
    """

    freq_hz: FloatArray
    phase_rad: FloatArray
    reference_hz: FloatArray
    reference_bin: NDArray[np.int64]
    cross: ComplexArray
    grid: SegmentGrid
    reference: str


def phase_spectrum(
    x: ArrayLike,
    fs: float,
    *,
    reference_hz: float | None = None,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
) -> PhaseSpectrumResult:
    """Phase relative to a reference frequency, from segment-averaged cross products (eq. 6.3.1.1-6).

    ``Δθ(f) = tan⁻¹ ⟨Im{X(f)X*(f_b)}⟩ / ⟨Re{X(f)X*(f_b)}⟩`` (four-quadrant). Note that for
    ``f ≠ f_b`` the product rotates by ``2π(f - f_b)·t_start`` from segment to segment; it only
    averages coherently when ``(f - f_b)·step/fs`` is an integer (e.g. harmonics on exact bins).

    Parameters
    ----------
    x, fs, segment_samples, segment_s, overlap, nfft, window, periodic
        As for :func:`psd_welch`.
    reference_hz : float, optional
        ``f_b`` [Hz], rounded to the nearest bin. Default: per channel, the bin of the PSD maximum
        among ``f > 0`` (DC only if it is the only bin), as the manual suggests.

    Returns
    -------
    PhaseSpectrumResult
    """
    fs_value = _validate_fs(fs)
    signal = _as_signal(x)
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
    lead = signal.shape[:-1]
    x2d = np.ascontiguousarray(signal.reshape(-1, signal.shape[-1]))
    n_channels = x2d.shape[0]
    n_freq = grid.nfft // 2 + 1
    if reference_hz is None:
        psd = _psd_from_grid(x2d, grid, "mean")
        first = 1 if n_freq > 1 else 0
        reference_bin = np.argmax(psd[:, first:], axis=-1).astype(np.int64) + first
        reference = "psd-maximum"
    else:
        nyquist = 0.5 * fs_value
        if not (math.isfinite(reference_hz) and 0 <= reference_hz <= nyquist * (1 + _INTEGER_TOLERANCE)):
            raise ValueError(f"reference_hz={reference_hz!r} must lie in [0, {nyquist:g}] Hz (Nyquist)")
        k = min(round(reference_hz / grid.df_hz), n_freq - 1)
        reference_bin = np.full(n_channels, k, dtype=np.int64)
        reference = "given"
    cross = np.zeros((n_channels, n_freq), dtype=np.complex128)
    rows = np.arange(n_channels)
    for spectra in _segment_ffts(x2d, grid):
        ref = np.conj(spectra[rows, :, reference_bin])  # (channels, block)
        cross += np.einsum("cbf,cb->cf", spectra, ref)
    cross /= grid.n_segments
    return PhaseSpectrumResult(
        freq_hz=grid.freq_hz,
        phase_rad=np.angle(cross).reshape((*lead, n_freq)),
        reference_hz=(reference_bin * grid.df_hz).astype(np.float64).reshape(lead),
        reference_bin=reference_bin.reshape(lead),
        cross=cross.reshape((*lead, n_freq)),
        grid=grid,
        reference=reference,
    )


# --------------------------------------------------------------------------------------------------
# Cross spectra, coherence, H1
# --------------------------------------------------------------------------------------------------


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
    fs_value = _validate_fs(fs)
    xs = _as_signal(x, "x")
    ys = _as_signal(y, "y")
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
