"""Design of the data processing (§8.2 [1], eqs. 8.2-1 … 8.2-6) and the accuracy a design achieves.

Forward (:func:`design_processing`): from the highest frequency of interest ``f_h``, the required
normalised random error ``σ/m`` of a spectral estimate and the effective bandwidth ``B_e``:

1. sampling: ``fs > 2 f_h`` (eq. 8.2-1), ``Δt = 1/fs < 1/(2 f_h)`` (eq. 8.2-2). The manual only states
   the inequality; the anti-alias filter needs room between ``f_h`` and ``fs/2``, so a margin factor
   ``fs = k·f_h`` is applied, ``k = 2.5`` by default (the manual's cases use 3 kHz for a 1 kHz low-pass
   on the wheel, 8 kHz for 3 kHz on the IRU, 3 kHz for ≤ 250 Hz on the paddle drive, i.e. ``k`` of
   2.7 … 12); an explicit ``fs_hz`` overrides it.
2. record length ``T ≅ 1 / (B_e (σ/m)²)`` (eq. 8.2-4, from ``σ/m ≅ 1/sqrt(B_e T)``, eq. 8.2-3).
3. number of samples ``N = T/Δt`` (eq. 8.2-5), rounded *up* so that the record is at least ``T``.
4. zeros ``L`` so that ``N + L`` is the next power of two (``L = 0`` if ``N`` already is one).
5. smoothing number ``n``: ``(2n + 1)·N/(N + L) = B_e T`` (eq. 8.2-6) with ``T = N Δt``, i.e.
   ``2n + 1 = B_e (N + L) Δt`` — the number of zero-padded bins of width ``1/((N+L)Δt)`` spanning
   ``B_e`` — and ``n`` is rounded up to the next integer as the manual prescribes (``n >= 0``).

Reverse: :func:`accuracy_from_record` (eq. 8.2-3), :func:`accuracy_from_smoothing` (eq. 8.2-6 solved for
the accuracy), :func:`accuracy_from_segments` (segment averaging, Welch's variance formula with overlap)
and :func:`accuracy_of_psd` (for a computed :class:`~dmhub.science.spectra.PsdResult`).

The manual gives no numerical example for §8.2 [1]; the tests work one through by hand.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final

import numpy as np

from dmhub.science.spectra import PsdResult
from dmhub.science.validate import check_positive
from dmhub.science.windows import WindowName, get_window

#: Default ``fs / f_h`` (see the module notes).
DEFAULT_SAMPLING_MARGIN: Final[float] = 2.5
_TOLERANCE: Final[float] = 1e-9


#: Most samples a design may ask for (2⁵³: beyond it a float no longer counts samples exactly).
MAX_SAMPLES = 2**53


def _ceil_tolerant(value: float) -> int:
    """``⌈value⌉``, treating a value within 1e-9 (relative) above an integer as that integer."""
    return math.ceil(value - _TOLERANCE * max(1.0, abs(value)))


def next_power_of_two(n: int) -> int:
    """Smallest power of two ``>= n`` (``n >= 1``)."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n={n!r} must be a positive integer")
    return 1 << (int(n) - 1).bit_length()


@dataclass(frozen=True)
class ProcessingDesign:
    """Result of the processing design of §8.2 [1].

    Attributes
    ----------
    f_high_hz : float
        Highest frequency of interest ``f_h`` [Hz].
    accuracy : float
        Required normalised random error ``σ/m``.
    effective_bandwidth_hz : float
        Effective bandwidth ``B_e`` [Hz].
    fs_hz : float
        Sampling frequency [Hz] (``> 2 f_h``, eq. 8.2-1).
    dt_s : float
        ``Δt = 1/fs`` [s] (eq. 8.2-2).
    sampling_margin : float
        ``fs / f_h`` actually used.
    record_s : float
        ``T = 1/(B_e (σ/m)²)`` [s] (eq. 8.2-4).
    n_samples : int
        ``N = ⌈T/Δt⌉`` (eq. 8.2-5).
    n_zeros : int
        ``L``: zeros appended so that ``N + L`` is a power of two.
    nfft : int
        ``N + L``.
    smoothing_n : int
        ``n`` of eq. 8.2-6, rounded up.
    smoothing_count : int
        ``2n + 1`` estimates averaged (eq. 8.2-7).
    bin_width_hz : float
        Raw (zero-padded) bin spacing ``1/((N + L) Δt)`` [Hz].
    achieved_bandwidth_hz : float
        ``(2n + 1)/((N + L) Δt)`` [Hz], ``>= B_e``.
    achieved_accuracy : float
        ``1/sqrt((2n + 1) N/(N + L))``, ``<= σ/m``.
    """

    f_high_hz: float
    accuracy: float
    effective_bandwidth_hz: float
    fs_hz: float
    dt_s: float
    sampling_margin: float
    record_s: float
    n_samples: int
    n_zeros: int
    nfft: int
    smoothing_n: int
    smoothing_count: int
    bin_width_hz: float
    achieved_bandwidth_hz: float
    achieved_accuracy: float

    @property
    def recorded_s(self) -> float:
        """Duration actually recorded, ``N Δt`` [s] (``>= record_s``)."""
        return self.n_samples * self.dt_s


def design_processing(
    f_high_hz: float,
    accuracy: float,
    effective_bandwidth_hz: float,
    *,
    fs_hz: float | None = None,
    sampling_margin: float = DEFAULT_SAMPLING_MARGIN,
) -> ProcessingDesign:
    """Sampling interval, record length, sample count, zero padding and smoothing (eqs. 8.2-1 … 8.2-6).

    Parameters
    ----------
    f_high_hz : float
        Highest frequency of interest ``f_h`` [Hz].
    accuracy : float
        Required ``σ/m`` (e.g. 0.1 for 10 %), ``0 < σ/m <= 1``.
    effective_bandwidth_hz : float
        Effective bandwidth ``B_e`` [Hz] (chosen finer than the frequency resolution required).
    fs_hz : float, optional
        Sampling frequency [Hz]; must exceed ``2 f_h``. Default ``sampling_margin · f_h``.
    sampling_margin : float
        ``fs / f_h`` when ``fs_hz`` is not given; must exceed 2 (default 2.5).

    Returns
    -------
    ProcessingDesign
    """
    f_h = check_positive("f_high_hz", f_high_hz)
    sigma_m = check_positive("accuracy", accuracy)
    if sigma_m > 1:
        raise ValueError(f"accuracy={accuracy!r} must be at most 1 (σ/m of a single raw estimate)")
    b_e = check_positive("effective_bandwidth_hz", effective_bandwidth_hz)
    if fs_hz is None:
        margin = check_positive("sampling_margin", sampling_margin)
        if margin <= 2:
            raise ValueError(f"sampling_margin={sampling_margin!r} must exceed 2 (fs > 2 f_h, eq. 8.2-1)")
        fs = margin * f_h
    else:
        fs = check_positive("fs_hz", fs_hz)
        if fs <= 2 * f_h:
            raise ValueError(f"fs_hz={fs_hz!r} must exceed 2·f_high_hz = {2 * f_h:g} Hz (eq. 8.2-1)")
        margin = fs / f_h
        if not math.isfinite(margin):
            raise ValueError(
                f"f_high_hz={f_high_hz!r} is too small for fs_hz={fs_hz!r}: fs/f_h is not finite"
            )
    if b_e >= fs / 2:
        raise ValueError(
            f"effective_bandwidth_hz={effective_bandwidth_hz!r} must be below fs/2 = {fs / 2:g} Hz"
        )
    dt = 1.0 / fs
    denominator = b_e * sigma_m**2  # underflows to 0 for σ/m below about 1e-162
    record = 1.0 / denominator if denominator > 0 else math.inf
    if not (math.isfinite(record * fs) and record * fs <= MAX_SAMPLES):
        raise ValueError(
            f"effective_bandwidth_hz={effective_bandwidth_hz!r} with accuracy={accuracy!r} needs a record of "
            f"{record:.3g} s ({record * fs:.3g} samples at {fs:g} Hz): more than {MAX_SAMPLES:.3g} samples"
        )
    n_samples = max(1, _ceil_tolerant(record * fs))
    nfft = next_power_of_two(n_samples)
    count_needed = b_e * nfft * dt  # 2n + 1 from eq. 8.2-6 with T = N Δt
    smoothing_n = max(0, _ceil_tolerant((count_needed - 1.0) / 2.0))
    count = 2 * smoothing_n + 1
    return ProcessingDesign(
        f_high_hz=f_h,
        accuracy=sigma_m,
        effective_bandwidth_hz=b_e,
        fs_hz=fs,
        dt_s=dt,
        sampling_margin=margin,
        record_s=record,
        n_samples=n_samples,
        n_zeros=nfft - n_samples,
        nfft=nfft,
        smoothing_n=smoothing_n,
        smoothing_count=count,
        bin_width_hz=fs / nfft,
        achieved_bandwidth_hz=count * fs / nfft,
        achieved_accuracy=accuracy_from_smoothing(n_samples, nfft - n_samples, smoothing_n),
    )


def accuracy_from_record(record_s: float, effective_bandwidth_hz: float) -> float:
    """``σ/m ≅ 1/sqrt(B_e T)`` (eq. 8.2-3), capped at 1 (a single raw estimate has ``σ/m = 1``)."""
    t = check_positive("record_s", record_s)
    b_e = check_positive("effective_bandwidth_hz", effective_bandwidth_hz)
    return min(1.0, 1.0 / math.sqrt(b_e * t))


def accuracy_from_smoothing(n_samples: int, n_zeros: int, smoothing_n: int) -> float:
    """``σ/m`` after averaging ``2n + 1`` neighbouring estimates of a zero-padded transform.

    From eq. 8.2-6 and 8.2-3: ``σ/m = 1/sqrt((2n + 1) N/(N + L))`` — zero padding makes neighbouring
    bins correlated, so only ``N/(N + L)`` of each bin counts as independent. ``n = 0`` (no
    smoothing) gives ``sqrt((N + L)/N) >= 1``, capped at 1 (one raw periodogram value, χ²₂).
    """
    for name, value, minimum in (
        ("n_samples", n_samples, 1),
        ("n_zeros", n_zeros, 0),
        ("smoothing_n", smoothing_n, 0),
    ):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
            raise ValueError(f"{name}={value!r} must be an integer >= {minimum}")
    independent = (2 * smoothing_n + 1) * n_samples / (n_samples + n_zeros)
    return min(1.0, 1.0 / math.sqrt(independent))


def accuracy_from_segments(
    n_segments: int,
    *,
    segment_samples: int | None = None,
    overlap: float = 0.0,
    window: WindowName | str = "rectangular",
    periodic: bool = False,
) -> float:
    """``σ/m`` of a Welch PSD of white Gaussian noise averaged over ``K`` segments (mean averaging).

    Welch (1967): ``(σ/m)² = (1/K) [1 + 2 Σ_{j=1}^{K-1} (1 - j/K) ρ(jS)²]`` with
    ``ρ(D) = Σ_n w_n w_{n+D} / Σ_n w_n²`` and step ``S = n - ⌊r·n⌋``; without overlap ``ρ = 0`` and
    ``σ/m = 1/sqrt(K)`` — the segment-averaging equivalent of eq. 8.2-3 (``B_e T = K``). Valid for
    bins away from DC and Nyquist (which have χ²₁ statistics, ``σ/m`` larger by ``sqrt(2)``).

    Parameters
    ----------
    n_segments : int
        ``K``.
    segment_samples : int, optional
        Segment length ``n``; required when ``overlap > 0``.
    overlap : float
        Overlap ratio ``r``.
    window, periodic
        Window of table VI.1-1.
    """
    if isinstance(n_segments, bool) or not isinstance(n_segments, (int, np.integer)) or n_segments < 1:
        raise ValueError(f"n_segments={n_segments!r} must be a positive integer")
    r = float(overlap)
    if not (math.isfinite(r) and 0 <= r < 1):
        raise ValueError(f"overlap={overlap!r} must be a ratio 0 <= overlap < 1")
    k = int(n_segments)
    if r == 0 or k == 1:
        return 1.0 / math.sqrt(k)
    if segment_samples is None:
        raise ValueError("segment_samples must be given when overlap > 0")
    if (
        isinstance(segment_samples, bool)
        or not isinstance(segment_samples, (int, np.integer))
        or segment_samples < 1
    ):
        raise ValueError(f"segment_samples={segment_samples!r} must be a positive integer")
    n = int(segment_samples)
    w = get_window(window, n, periodic=periodic)
    step = n - min(math.floor(r * n + _TOLERANCE), n - 1)
    power = float(np.dot(w, w))
    total = 1.0
    for j in range(1, k):
        shift = j * step
        if shift >= n:
            break
        rho = float(np.dot(w[: n - shift], w[shift:])) / power
        total += 2.0 * (1.0 - j / k) * rho**2
    return math.sqrt(total / k)


def accuracy_of_psd(psd: PsdResult) -> float:
    """``σ/m`` per bin (away from DC/Nyquist) of a mean-averaged :class:`PsdResult` of Gaussian noise.

    Uses :func:`accuracy_from_segments` with the PSD's grid; raises for median / max-hold averages,
    whose statistics differ, and for PSDs that were smoothed afterwards.
    """
    if psd.average != "mean":
        raise ValueError(f"average={psd.average!r}: the accuracy is defined here for mean averaging only")
    if any(step.startswith("smooth") for step in psd.processing):
        raise ValueError("the PSD was smoothed; combine accuracy_from_segments with the smoothing count")
    return accuracy_from_segments(
        psd.n_segments,
        segment_samples=psd.segment_samples,
        overlap=psd.overlap,
        window=psd.window,
        periodic=psd.periodic,
    )
