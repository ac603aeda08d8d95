"""Amplitude and energy spectra and narrowband power ``sqrt(PSD·Δf)`` (§6.3.1.1, eq. 6.3.1.1-11)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.spectra.psd import PsdResult, _enbw_hz, _grid_of, _psd_with_grid
from dmhub.science.spectra.segments import AverageName, FloatArray, SegmentGrid
from dmhub.science.windows import WindowName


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
