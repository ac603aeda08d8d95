"""Spectra of one signal on the segment grid (§6.3.1.1, App. VI.2): the one-sided PSD by Welch averaging or the
periodogram (eq. 6.3.1.1-7, -9) with mean, median or max-hold averaging; the amplitude spectrum with
coherent-gain correction (eq. 6.3.1.1-4) and the energy spectrum; the narrowband power ``sqrt(PSD·Δf)``
(eq. 6.3.1.1-11); the phase spectrum ``θ = arg X(f)`` (eq. 6.3.1.1-3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.spectra.segments import (
    _INTEGER_TOLERANCE,
    AverageName,
    ComplexArray,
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
    fs_value = check_fs(fs)
    signal = as_signal(x)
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
