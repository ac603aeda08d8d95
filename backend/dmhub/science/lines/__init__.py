"""Line spectra from a PSD: extraction, amplitude, refinement and labelling (§6.3.1.2(1), §10.1.2.2).

A *line* is a peak of a one-sided PSD that stands above the local noise floor by ``prominence_db``:

* local floor — running median of the PSD over ``floor_window_hz`` (``scipy.ndimage.median_filter``);
  the median ignores the few bins of a line, so it follows the continuous part of the spectrum;
* peaks — ``scipy.signal.find_peaks`` on ``10·log10 PSD`` with the height threshold
  ``10·log10 floor + prominence_db`` per bin and a minimum distance of one main lobe (``2h + 1`` bins),
  so that one line gives one peak;
* amplitude — band power over the line's main lobe, ``rms = sqrt(Σ_{k0-h}^{k0+h} PSD_k · Δf)``
  (§5 of the manual's spectral definitions: band power ``P_s = ∫ E df``), ``0-p = √2 · rms``. This does not
  depend on the window: the PSD is normalised by the window power ``Σw²`` (App. VI.2), so a sine of
  amplitude ``A`` has ``Σ_all PSD·Δf = A²/2`` and nearly all of it lies in the main lobe. The narrowband
  value ``sqrt(PSD·Δf)`` of the peak bin would under-read by ``sqrt(ENBW)`` (0.816 for Hanning);
* noise floor under the line — by default (``subtract_floor=True``) the floor power ``N̂·B`` over the
  line's band ``B = (2h + 1)·Δf`` is taken off the band power, ``A_0p² = 2·(P_band − N̂·B)`` (DOMAIN §6);
  without it the amplitude reads high by ``≈ ½·(N·B/P)`` relative. ``N̂`` is the *mean* of the bins of
  the floor window that are not in a detected line's lobes (``floor_estimator="mean"``): the bins of a
  Welch PSD are ``N·χ²_ν/ν`` distributed, so their mean is ``N`` whatever ``ν``, while their running
  median (used only to *detect* peaks) lies below it by the median of ``χ²_ν/ν`` (0.69 for ``ν = 2``,
  0.97 for ``ν = 64``);
* uncertainty — ``σ_P`` of the floor-subtracted band power from the noise floor, the window and the
  segment grid (:func:`line_power_variance`), ``σ_A/A = σ_P/(2P)``;
* frequency — power-weighted centroid ``Σ f_k P_k / Σ P_k`` over the same bins (unbiased for a sine on a
  white floor: the sampled ``|W(ν)|²`` of a length-``N`` window has an exact first moment), or a
  parabola through the log PSD of the peak bin and its two neighbours.

The main-lobe half width ``h`` defaults per window (rectangular 1, Hanning and Hamming 2, 3-term
Blackman-Harris 3, flattop 5 bins without zero padding) and is scaled by ``nfft / segment_samples`` when
the segments were zero padded.

For the estimator bound, :func:`refine_lines_lsq` fits ``Σ A_i sin(2π f_i t + φ_i)`` to the time data by
least squares (``scipy.optimize.least_squares``, seeded from the PSD lines) and gives frequency,
amplitude and phase per line with their Cramér-Rao standard deviations; :func:`harmonic_phases` fits
the harmonics ``h·f_1`` of a shaft speed and states their phases relative to a once-per-revolution
reference (a tach pulse, or the 1N line: ``φ_h − h·φ_1``).

Labelling matches each line to the nearest reference frequency within a tolerance: shaft harmonics
``hN`` (1N = imbalance), the bearing frequencies of :func:`bearing_frequencies` (eqs. 10.1.2-1 … 10.1.2-4),
drive-frequency and pulse-rate harmonics, and sum / difference tones ``f_a ± f_b`` of components that
were themselves found (the nonlinearities of §10.1.2.2 produce them).

One idea a module: ``references`` (bearing frequencies, harmonic / sum-difference reference sets),
``extraction`` (lines from a PSD and their uncertainty), ``labelling``, ``lsq`` (least-squares refinement),
``phases`` (harmonic phases against a once-per-revolution reference); shared names in ``_common``.
"""

from __future__ import annotations

from dmhub.science.lines._common import (
    MAIN_LOBE_HALF_WIDTH_BINS,
    FloorEstimator,
    PsdLike,
    RefineMethod,
    RotatingRing,
    uniform_filter1d,
)
from dmhub.science.lines.extraction import (
    LineExtraction,
    LineTable,
    LineVarianceFactors,
    SpectralLine,
    extract_lines,
    extract_lines_from_arrays,
    line_power_variance,
    line_variance_factors,
)
from dmhub.science.lines.labelling import label_lines
from dmhub.science.lines.lsq import MAX_LSQ_VALUES, refine_lines_lsq
from dmhub.science.lines.phases import (
    CircularMean,
    HarmonicPhases,
    circular_mean,
    harmonic_noise_floor,
    harmonic_phases,
    one_n_phase_std,
    phases_against_1n,
    wrap_phase,
)
from dmhub.science.lines.references import (
    BearingFrequencies,
    ReferenceFrequency,
    bearing_frequencies,
    bearing_references,
    harmonic_series,
    sum_difference_references,
)

__all__ = [
    "MAIN_LOBE_HALF_WIDTH_BINS",
    "MAX_LSQ_VALUES",
    "BearingFrequencies",
    "CircularMean",
    "FloorEstimator",
    "HarmonicPhases",
    "LineExtraction",
    "LineTable",
    "LineVarianceFactors",
    "PsdLike",
    "ReferenceFrequency",
    "RefineMethod",
    "RotatingRing",
    "SpectralLine",
    "bearing_frequencies",
    "bearing_references",
    "circular_mean",
    "extract_lines",
    "extract_lines_from_arrays",
    "harmonic_noise_floor",
    "harmonic_phases",
    "harmonic_series",
    "label_lines",
    "line_power_variance",
    "line_variance_factors",
    "one_n_phase_std",
    "phases_against_1n",
    "refine_lines_lsq",
    "sum_difference_references",
    "uniform_filter1d",
    "wrap_phase",
]
