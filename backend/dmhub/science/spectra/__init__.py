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

One idea a module: ``segments`` (the segment grid of ``psd_average``), ``auto_spectra`` (spectra of one
signal: PSD, amplitude, energy, narrowband power, phase), ``bands`` (band power, octave bands, cumulative
RMS, smoothing), ``cross`` (cross spectra, coherence, H1).
"""

from __future__ import annotations

from dmhub.science.spectra.auto_spectra import (
    AmplitudeSpectrumResult,
    EnergySpectrumResult,
    NarrowbandResult,
    PhaseSpectrumResult,
    PsdResult,
    amplitude_from_psd,
    amplitude_spectrum,
    energy_spectrum,
    narrowband_rms,
    phase_spectrum,
    psd_welch,
)
from dmhub.science.spectra.bands import (
    BandPowerResult,
    CumulativeRmsResult,
    OctaveBandResult,
    band_power,
    band_rms,
    band_weights,
    cumulative_rms,
    octave_band_edges,
    octave_band_power,
    smooth_psd,
)
from dmhub.science.spectra.cross import (
    CoherenceResult,
    CrossSpectrumResult,
    TransferFunctionResult,
    coherence,
    csd_welch,
    transfer_function_h1,
)
from dmhub.science.spectra.segments import (
    AVERAGE_NAMES,
    AverageName,
    BandEdges,
    ComplexArray,
    FloatArray,
    OctaveBase,
    SegmentGrid,
    make_segment_grid,
    median_bias,
)

__all__ = [
    "AVERAGE_NAMES",
    "AmplitudeSpectrumResult",
    "AverageName",
    "BandEdges",
    "BandPowerResult",
    "CoherenceResult",
    "ComplexArray",
    "CrossSpectrumResult",
    "CumulativeRmsResult",
    "EnergySpectrumResult",
    "FloatArray",
    "NarrowbandResult",
    "OctaveBandResult",
    "OctaveBase",
    "PhaseSpectrumResult",
    "PsdResult",
    "SegmentGrid",
    "TransferFunctionResult",
    "amplitude_from_psd",
    "amplitude_spectrum",
    "band_power",
    "band_rms",
    "band_weights",
    "coherence",
    "csd_welch",
    "cumulative_rms",
    "energy_spectrum",
    "make_segment_grid",
    "median_bias",
    "narrowband_rms",
    "octave_band_edges",
    "octave_band_power",
    "phase_spectrum",
    "psd_welch",
    "smooth_psd",
    "transfer_function_h1",
]
