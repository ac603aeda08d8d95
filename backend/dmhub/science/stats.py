"""Statistics representation of a disturbance (§6.3.4, table 6.3.4-1), whole-record and moving-window.

Table 6.3.4-1 defines, for a set of values ``x_1 … x_N`` ("データ群") or a time series ``x(t)``
over ``T`` ("時系列"):

=============================== ========================================================================
① mean                          ``x̄ = 1/N Σ x_i``  (``1/T ∫ x dt``)
② standard deviation σ          ``sqrt(1/(N-1) Σ (x_i - x̄)²)`` for a set of values,
                                ``sqrt(1/T ∫ (x - x̄)² dt)`` — i.e. ``1/N`` — for a time series
③ 3σ                            ``3 × ②``  (99.73 % of a normal distribution lies within ``μ ± 3σ``)
④ RMS                           ``sqrt(1/N Σ x_i²)``  (equals ② when ``x`` is the deviation from the mean)
⑤ 99.7 % time-rate value        the value that ``|x - x̄|`` stays within for ≥ 99.7 % of the time (equals
                                3σ for a Gaussian); defined exactly below
⑥ 0-p                           ``(max - min) / 2``
⑦ p-p                           ``max - min = 2 × ⑥``; "obvious exceptional values such as spike noise
                                are often excluded" from ⑥ and ⑦
=============================== ========================================================================

Both σ forms are returned, named ``sigma_set`` (``1/(N-1)``) and ``sigma_time`` (``1/N``); ``three_sigma``
is 3 × the form chosen by ``sigma_form`` and the choice is recorded.

The 99.7 % time-rate value, exactly: with ``d_(1) ≤ … ≤ d_(N)`` the sorted absolute deviations
``|x_i - x̄|`` of the ``N`` samples used, it is the order statistic ``d_(k)`` with ``k = ceil(p·N)``,
``p = 0.997`` — the *smallest* ``v`` such that at least ``p·N`` samples satisfy ``|x_i - x̄| ≤ v``. No
interpolation between order statistics is done (that is numpy's ``quantile(..., method="inverted_cdf")``),
so the "≥ 99.7 % of the time" condition holds exactly for the returned value. ``p`` is taken as the
nearest fraction with denominator ≤ 10⁶ (0.997 is exactly 997/1000), so ``k`` is computed in integers.

Spike exclusion (the remark on ⑥/⑦) is an explicit, recorded option: a Hampel filter (running median
and MAD over a window of ``2k + 1`` samples centred on each sample, truncated at the record ends) or a
global median/MAD test flags sample ``i`` as a spike when ``|x_i - med_i| > t · 1.4826 · MAD_i``
(1.4826 = 1/Φ⁻¹(3/4) makes the MAD a consistent estimate of σ for Gaussian data). The result keeps the
method, ``k``, ``t``, the boolean mask of excluded samples and their count per channel. By default the
excluded samples are left out of ⑥ and ⑦ only (``spike_scope="peaks"``); ``spike_scope="all"`` leaves
them out of every statistic.

All functions work along the last axis of ``(..., n)`` arrays, every leading index being one channel.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Literal

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view
from numpy.typing import NDArray

from dmhub.science.validate import check_fs

SpikeMethod = Literal["none", "hampel", "mad"]
SpikeScope = Literal["peaks", "all"]
SigmaForm = Literal["time-series", "set"]

#: 1 / Φ⁻¹(3/4): scales a median absolute deviation to a standard deviation for Gaussian data.
MAD_TO_SIGMA = 1.482602218505602

# Largest number of float64 elements a temporary window array may hold (~64 MB).
_CHUNK_ELEMENTS = 8_000_000


@dataclass(frozen=True)
class SpikeExclusion:
    """Record of the samples excluded as spikes.

    Attributes
    ----------
    method : {"hampel", "mad"}
        ``"hampel"``: running median / MAD over ``2·half_window_samples + 1`` samples centred on each
        sample (truncated at the ends); ``"mad"``: one median / MAD per channel over the whole record.
    half_window_samples : int | None
        ``k`` of the Hampel window (``None`` for ``"mad"``).
    window_s : float | None
        The Hampel window actually used, ``(2k + 1) / fs`` [s].
    threshold_sigma : float
        ``t``: a sample is a spike when ``|x - median| > t · 1.4826 · MAD``.
    scope : {"peaks", "all"}
        Statistics the excluded samples were left out of (0-p and p-p only, or all).
    excluded : NDArray[np.bool_]
        ``(..., n)``: ``True`` where a sample was excluded.
    n_excluded : NDArray[np.int64]
        ``(...)``: number of excluded samples per channel.
    """

    method: str
    half_window_samples: int | None
    window_s: float | None
    threshold_sigma: float
    scope: str
    excluded: NDArray[np.bool_]
    n_excluded: NDArray[np.int64]

    def excluded_indices(self, channel: tuple[int, ...] = ()) -> NDArray[np.intp]:
        """Sample indices excluded in one channel (``channel`` indexes the leading axes)."""
        return np.flatnonzero(self.excluded[channel])

    def excluded_times_s(self, fs: float, channel: tuple[int, ...] = ()) -> NDArray[np.float64]:
        """Times [s] of the excluded samples of one channel, sample 0 at t = 0."""
        return self.excluded_indices(channel).astype(np.float64) / fs


@dataclass(frozen=True)
class TableStatistics:
    """The numbers of table 6.3.4-1 and how they were obtained: the fields :class:`StatisticsResult` (whole
    record) and :class:`MovingStatisticsResult` (per window) share."""

    mean: NDArray[np.float64]
    sigma_set: NDArray[np.float64]
    sigma_time: NDArray[np.float64]
    three_sigma: NDArray[np.float64]
    rms: NDArray[np.float64]
    time_rate_value: NDArray[np.float64]
    zero_to_peak: NDArray[np.float64]
    peak_to_peak: NDArray[np.float64]
    n_samples: NDArray[np.int64]
    n_samples_peaks: NDArray[np.int64]
    sigma_form: str
    time_rate_fraction: float
    fs_hz: float
    unit: str
    spikes: SpikeExclusion | None


@dataclass(frozen=True)
class StatisticsResult(TableStatistics):
    """Statistics of table 6.3.4-1 per channel; every array has the shape of the leading axes of ``x``.

    Attributes
    ----------
    mean, sigma_set, sigma_time, three_sigma, rms, time_rate_value, zero_to_peak, peak_to_peak
        ① … ⑦ in the unit of ``x`` (``unit``). ``sigma_set`` uses ``1/(N-1)`` (NaN for ``N < 2``),
        ``sigma_time`` ``1/N``; ``three_sigma = 3 · sigma_<sigma_form>``.
    n_samples : NDArray[np.int64]
        Samples used for ① … ⑤ (``n`` minus the excluded ones when ``spike_scope="all"``).
    n_samples_peaks : NDArray[np.int64]
        Samples used for ⑥ and ⑦.
    sigma_form : str
        ``"time-series"`` or ``"set"``: which σ ``three_sigma`` is built on.
    time_rate_fraction : float
        ``p`` of the time-rate value (0.997).
    fs_hz : float
        Sampling frequency.
    unit : str
        Unit of ``x``.
    spikes : SpikeExclusion | None
        The spike exclusion applied, ``None`` if none.
    """


@dataclass(frozen=True)
class MovingStatisticsResult(TableStatistics):
    """Statistics of table 6.3.4-1 over moving windows; arrays are ``(..., n_windows)``.

    Attributes
    ----------
    time_s : NDArray[np.float64]
        ``(n_windows,)`` centre of each window [s], sample 0 at t = 0 (window ``j`` covers samples
        ``j·step … j·step + window - 1``, centre ``(j·step + (window - 1)/2) / fs``).
    window_samples, step_samples : int
        Window length and step in samples (``window_s·fs`` and ``step_s·fs`` rounded).
    window_s, step_s : float
        The window length and step actually used [s].
    mean, sigma_set, sigma_time, three_sigma, rms, time_rate_value, zero_to_peak, peak_to_peak,
    n_samples, n_samples_peaks, sigma_form, time_rate_fraction, fs_hz, unit, spikes
        As in :class:`StatisticsResult`, per window. Spikes are detected once on the whole record; a
        window whose samples were all excluded gives NaN.
    """

    time_s: NDArray[np.float64]
    window_samples: int
    step_samples: int
    window_s: float
    step_s: float


# ---------------------------------------------------------------------------------------------- validation


def _validate_x(
    x: NDArray[np.floating] | NDArray[np.integer], *, min_samples: int = 1
) -> NDArray[np.float64]:
    arr = np.asarray(x)
    if arr.ndim == 0:
        raise ValueError("x must have at least one axis (samples along the last axis), got a scalar")
    if not (np.issubdtype(arr.dtype, np.floating) or np.issubdtype(arr.dtype, np.integer)):
        raise ValueError(f"x must be a real numeric array, got dtype {arr.dtype}")
    if arr.shape[-1] < min_samples:
        raise ValueError(f"x has {arr.shape[-1]} samples along its last axis, at least {min_samples} needed")
    out = np.asarray(arr, dtype=np.float64)
    if not np.all(np.isfinite(out)):
        raise ValueError("x contains NaN or infinite samples")
    return out


def _fraction_parts(time_rate_fraction: float) -> tuple[int, int]:
    if not (isinstance(time_rate_fraction, (int, float)) and 0 < time_rate_fraction <= 1):
        raise ValueError(f"time_rate_fraction={time_rate_fraction!r} must be in (0, 1]")
    frac = Fraction(time_rate_fraction).limit_denominator(1_000_000)
    return frac.numerator, frac.denominator


def _ceil_fraction(n: NDArray[np.int64], numerator: int, denominator: int) -> NDArray[np.int64]:
    """``ceil(numerator · n / denominator)`` in exact integer arithmetic."""
    return np.asarray(-((-numerator * n) // denominator), dtype=np.int64)


# ------------------------------------------------------------------------------------------ spike detection


def _running_median_mad(
    x2: NDArray[np.float64], half_window: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Median and MAD over ``x[i-k : i+k+1]`` (truncated at the ends) for each row of ``x2``."""
    n_rows, n = x2.shape
    k = half_window
    med = np.empty_like(x2)
    mad = np.empty_like(x2)
    width = 2 * k + 1
    if n >= width:
        windows = sliding_window_view(x2, width, axis=-1)  # (rows, n - 2k, width), a view
        n_interior = windows.shape[1]
        chunk = max(1, _CHUNK_ELEMENTS // (n_rows * width))
        for start in range(0, n_interior, chunk):
            block = windows[:, start : start + chunk, :]
            block_med = np.median(block, axis=-1)
            med[:, k + start : k + start + block.shape[1]] = block_med
            mad[:, k + start : k + start + block.shape[1]] = np.median(
                np.abs(block - block_med[..., None]), axis=-1
            )
        edge_positions = [*range(min(k, n)), *range(max(n - k, k), n)]
    else:
        edge_positions = list(range(n))
    for i in edge_positions:
        segment = x2[:, max(0, i - k) : min(n, i + k + 1)]
        seg_med = np.median(segment, axis=-1)
        med[:, i] = seg_med
        mad[:, i] = np.median(np.abs(segment - seg_med[:, None]), axis=-1)
    return med, mad


def detect_spikes(
    x: NDArray[np.floating] | NDArray[np.integer],
    fs: float,
    *,
    method: Literal["hampel", "mad"],
    window_s: float | None = None,
    threshold_sigma: float = 5.0,
    scope: SpikeScope = "peaks",
) -> SpikeExclusion:
    """Flag spike samples with a Hampel filter or a global median/MAD test (remark to ⑥/⑦, table 6.3.4-1).

    Parameters
    ----------
    x : array_like, shape (..., n)
        Samples along the last axis.
    fs : float
        Sampling frequency [Hz].
    method : {"hampel", "mad"}
        ``"hampel"``: median and MAD over a centred window of ``2k + 1`` samples (truncated at the record
        ends); ``"mad"``: the whole channel's median and MAD.
    window_s : float, optional
        Hampel window length [s] (required for ``"hampel"``); ``k = (round(window_s·fs) - 1) // 2 ≥ 1``.
    threshold_sigma : float
        ``t``: spike when ``|x_i - med_i| > t · 1.4826 · MAD_i``. A zero MAD (e.g. a constant stretch)
        flags every sample that differs from the median.
    scope : {"peaks", "all"}
        Recorded with the result: which statistics the spikes are excluded from.

    Returns
    -------
    SpikeExclusion
    """
    fs_hz = check_fs(fs)
    arr = _validate_x(x)
    return _detect_spikes(arr, fs_hz, method, window_s, threshold_sigma, scope, prefix="")


def _detect_spikes(
    arr: NDArray[np.float64],
    fs_hz: float,
    method: str,
    window_s: float | None,
    threshold_sigma: float,
    scope: str,
    *,
    prefix: str,
) -> SpikeExclusion:
    """:func:`detect_spikes` on a validated array; ``prefix`` names the parameters as the caller did."""
    method_name = "method" if not prefix else f"{prefix}method"
    if method not in ("hampel", "mad"):
        raise ValueError(f"{method_name}={method!r} must be 'hampel' or 'mad'")
    if scope not in ("peaks", "all"):
        raise ValueError(f"{prefix}scope={scope!r} must be 'peaks' or 'all'")
    if not (
        isinstance(threshold_sigma, (int, float)) and math.isfinite(threshold_sigma) and threshold_sigma > 0
    ):
        raise ValueError(f"{prefix}threshold_sigma={threshold_sigma!r} must be a positive finite number")
    x2 = arr.reshape(-1, arr.shape[-1])
    if method == "hampel":
        if window_s is None or not (
            isinstance(window_s, (int, float)) and math.isfinite(window_s) and window_s > 0
        ):
            raise ValueError(
                f"{prefix}window_s={window_s!r} must be a positive length [s] for {method_name}='hampel'"
            )
        half_window = (round(window_s * fs_hz) - 1) // 2
        if half_window < 1:
            raise ValueError(
                f"{prefix}window_s={window_s!r} is {window_s * fs_hz:.3g} samples at fs={fs_hz:g} Hz; "
                "the Hampel window needs at least 3 samples"
            )
        med, mad = _running_median_mad(x2, half_window)
        used_window_s: float | None = (2 * half_window + 1) / fs_hz
        used_half: int | None = half_window
    else:
        med = np.median(x2, axis=-1, keepdims=True)
        mad = np.median(np.abs(x2 - med), axis=-1, keepdims=True)
        used_window_s = None
        used_half = None
    excluded = np.abs(x2 - med) > threshold_sigma * MAD_TO_SIGMA * mad
    excluded = excluded.reshape(arr.shape)
    return SpikeExclusion(
        method=method,
        half_window_samples=used_half,
        window_s=used_window_s,
        threshold_sigma=float(threshold_sigma),
        scope=scope,
        excluded=excluded,
        n_excluded=np.asarray(np.count_nonzero(excluded, axis=-1), dtype=np.int64),
    )


# --------------------------------------------------------------------------------------- the statistics


@dataclass(frozen=True)
class _Core:
    mean: NDArray[np.float64]
    sigma_set: NDArray[np.float64]
    sigma_time: NDArray[np.float64]
    rms: NDArray[np.float64]
    time_rate_value: NDArray[np.float64]
    zero_to_peak: NDArray[np.float64]
    peak_to_peak: NDArray[np.float64]
    n_samples: NDArray[np.int64]
    n_samples_peaks: NDArray[np.int64]


def _core_statistics(
    v: NDArray[np.float64],
    valid_all: NDArray[np.bool_] | None,
    valid_peaks: NDArray[np.bool_] | None,
    numerator: int,
    denominator: int,
) -> _Core:
    """Table 6.3.4-1 along the last axis of ``v`` (two-pass mean/variance: no cancellation)."""
    width = v.shape[-1]
    lead = v.shape[:-1]
    if valid_all is None:
        n = np.full(lead, width, dtype=np.int64)
        mean = np.mean(v, axis=-1)
        dev = v - mean[..., None]
        sum_sq_dev = np.einsum("...i,...i->...", dev, dev)
        rms = np.sqrt(np.einsum("...i,...i->...", v, v) / width)
        abs_dev = np.abs(dev)
        # every row has the same N = width, hence one k for np.partition (O(N) instead of a sort)
        k0 = int(_ceil_fraction(np.asarray([width], dtype=np.int64), numerator, denominator)[0]) - 1
        time_rate = np.partition(abs_dev, k0, axis=-1)[..., k0]
    else:
        n = np.asarray(np.count_nonzero(valid_all, axis=-1), dtype=np.int64)
        with np.errstate(invalid="ignore", divide="ignore"):
            v0 = np.where(valid_all, v, 0.0)
            mean = np.sum(v0, axis=-1) / n
            dev = np.where(valid_all, v - mean[..., None], 0.0)
            sum_sq_dev = np.einsum("...i,...i->...", dev, dev)
            rms = np.sqrt(np.einsum("...i,...i->...", v0, v0) / n)
        abs_dev = np.where(valid_all, np.abs(dev), np.inf)
        k = _ceil_fraction(n, numerator, denominator)
        ordered = np.sort(abs_dev, axis=-1)
        index = np.clip(k - 1, 0, width - 1)[..., None]
        time_rate = np.take_along_axis(ordered, index, axis=-1)[..., 0]
        time_rate = np.where(n > 0, time_rate, np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        sigma_time = np.sqrt(sum_sq_dev / n)
        sigma_set = np.where(n > 1, np.sqrt(sum_sq_dev / np.maximum(n - 1, 1)), np.nan)
    if valid_peaks is None:
        n_peaks = np.full(lead, width, dtype=np.int64)
        vmax = np.max(v, axis=-1)
        vmin = np.min(v, axis=-1)
    else:
        n_peaks = np.asarray(np.count_nonzero(valid_peaks, axis=-1), dtype=np.int64)
        vmax = np.max(np.where(valid_peaks, v, -np.inf), axis=-1)
        vmin = np.min(np.where(valid_peaks, v, np.inf), axis=-1)
        vmax = np.where(n_peaks > 0, vmax, np.nan)
        vmin = np.where(n_peaks > 0, vmin, np.nan)
    p2p = vmax - vmin
    return _Core(
        mean=np.asarray(mean, dtype=np.float64),
        sigma_set=np.asarray(sigma_set, dtype=np.float64),
        sigma_time=np.asarray(sigma_time, dtype=np.float64),
        rms=np.asarray(rms, dtype=np.float64),
        time_rate_value=np.asarray(time_rate, dtype=np.float64),
        zero_to_peak=np.asarray(p2p / 2.0, dtype=np.float64),
        peak_to_peak=np.asarray(p2p, dtype=np.float64),
        n_samples=n,
        n_samples_peaks=n_peaks,
    )


def _spikes_or_none(
    arr: NDArray[np.float64],
    fs_hz: float,
    spike_method: SpikeMethod,
    spike_window_s: float | None,
    spike_threshold_sigma: float,
    spike_scope: SpikeScope,
) -> SpikeExclusion | None:
    if spike_method == "none":
        if spike_scope not in ("peaks", "all"):
            raise ValueError(f"spike_scope={spike_scope!r} must be 'peaks' or 'all'")
        return None
    if spike_method not in ("hampel", "mad"):
        raise ValueError(f"spike_method={spike_method!r} must be 'none', 'hampel' or 'mad'")
    return _detect_spikes(
        arr, fs_hz, spike_method, spike_window_s, spike_threshold_sigma, spike_scope, prefix="spike_"
    )


def _validate_sigma_form(sigma_form: str) -> None:
    if sigma_form not in ("time-series", "set"):
        raise ValueError(f"sigma_form={sigma_form!r} must be 'time-series' or 'set'")


def time_statistics(
    x: NDArray[np.floating] | NDArray[np.integer],
    fs: float,
    *,
    sigma_form: SigmaForm = "time-series",
    time_rate_fraction: float = 0.997,
    spike_method: SpikeMethod = "none",
    spike_window_s: float | None = None,
    spike_threshold_sigma: float = 5.0,
    spike_scope: SpikeScope = "peaks",
    unit: str = "",
) -> StatisticsResult:
    """Statistics ① … ⑦ of table 6.3.4-1 for each channel of a record.

    Parameters
    ----------
    x : array_like, shape (..., n)
        Samples along the last axis; leading axes are channels.
    fs : float
        Sampling frequency [Hz] (for the Hampel window in seconds and the record).
    sigma_form : {"time-series", "set"}
        σ on which ``three_sigma`` is built: ``1/N`` (time series) or ``1/(N-1)`` (set of values).
        Both σ are always returned.
    time_rate_fraction : float
        ``p`` of the time-rate value ⑤ (default 0.997): ``d_(ceil(p·N))`` of the sorted ``|x - x̄|``.
    spike_method : {"none", "hampel", "mad"}
        Spike exclusion (see :func:`detect_spikes`).
    spike_window_s, spike_threshold_sigma
        Hampel window [s] and threshold ``t`` (MAD-σ units).
    spike_scope : {"peaks", "all"}
        Exclude the spikes from ⑥/⑦ only (default, the table's remark) or from every statistic.
    unit : str
        Unit of ``x`` (recorded).

    Returns
    -------
    StatisticsResult
    """
    fs_hz = check_fs(fs)
    arr = _validate_x(x)
    _validate_sigma_form(sigma_form)
    numerator, denominator = _fraction_parts(time_rate_fraction)
    spikes = _spikes_or_none(arr, fs_hz, spike_method, spike_window_s, spike_threshold_sigma, spike_scope)
    valid = None if spikes is None else ~spikes.excluded
    core = _core_statistics(
        arr,
        valid if spike_scope == "all" else None,
        valid,
        numerator,
        denominator,
    )
    sigma = core.sigma_time if sigma_form == "time-series" else core.sigma_set
    return StatisticsResult(
        mean=core.mean,
        sigma_set=core.sigma_set,
        sigma_time=core.sigma_time,
        three_sigma=np.asarray(3.0 * sigma, dtype=np.float64),
        rms=core.rms,
        time_rate_value=core.time_rate_value,
        zero_to_peak=core.zero_to_peak,
        peak_to_peak=core.peak_to_peak,
        n_samples=core.n_samples,
        n_samples_peaks=core.n_samples_peaks,
        sigma_form=sigma_form,
        time_rate_fraction=float(time_rate_fraction),
        fs_hz=fs_hz,
        unit=unit,
        spikes=spikes,
    )


def moving_statistics(
    x: NDArray[np.floating] | NDArray[np.integer],
    fs: float,
    *,
    window_s: float,
    step_s: float | None = None,
    sigma_form: SigmaForm = "time-series",
    time_rate_fraction: float = 0.997,
    spike_method: SpikeMethod = "none",
    spike_window_s: float | None = None,
    spike_threshold_sigma: float = 5.0,
    spike_scope: SpikeScope = "peaks",
    unit: str = "",
) -> MovingStatisticsResult:
    """Statistics of table 6.3.4-1 over moving windows of ``window_s`` seconds every ``step_s`` seconds.

    The windows are strided views of ``x`` (``numpy.lib.stride_tricks.sliding_window_view``) processed
    in blocks; mean and σ are computed in two passes per window (no running sums, so no cancellation
    when σ is small against the mean), the time-rate value by partial sorting per window.

    Parameters
    ----------
    x : array_like, shape (..., n)
        Samples along the last axis; leading axes are channels.
    fs : float
        Sampling frequency [Hz].
    window_s : float
        Window length [s]; ``round(window_s·fs)`` samples, at least 2 and at most ``n``.
    step_s : float, optional
        Step between window starts [s]; ``round(step_s·fs) ≥ 1`` samples. Default: half the window.
    sigma_form, time_rate_fraction, spike_method, spike_window_s, spike_threshold_sigma, spike_scope, unit
        As for :func:`time_statistics`; spikes are detected once on the whole record.

    Returns
    -------
    MovingStatisticsResult
    """
    fs_hz = check_fs(fs)
    arr = _validate_x(x)
    _validate_sigma_form(sigma_form)
    n = arr.shape[-1]
    if not (isinstance(window_s, (int, float)) and math.isfinite(window_s) and window_s > 0):
        raise ValueError(f"window_s={window_s!r} must be a positive window length [s]")
    window = round(window_s * fs_hz)
    if window < 2:
        raise ValueError(f"window_s={window_s!r} is {window_s * fs_hz:.3g} samples; at least 2 are needed")
    if window > n:
        raise ValueError(f"window_s={window_s!r} ({window} samples) is longer than the record ({n} samples)")
    if step_s is None:
        step = max(1, window // 2)
    else:
        if not (isinstance(step_s, (int, float)) and math.isfinite(step_s) and step_s > 0):
            raise ValueError(f"step_s={step_s!r} must be a positive step [s]")
        step = round(step_s * fs_hz)
        if step < 1:
            raise ValueError(f"step_s={step_s!r} is shorter than one sample at fs={fs_hz:g} Hz")
    numerator, denominator = _fraction_parts(time_rate_fraction)
    spikes = _spikes_or_none(arr, fs_hz, spike_method, spike_window_s, spike_threshold_sigma, spike_scope)

    lead = arr.shape[:-1]
    x2 = arr.reshape(-1, n)
    windows = sliding_window_view(x2, window, axis=-1)[:, ::step, :]
    valid_windows = None
    if spikes is not None:
        valid_windows = sliding_window_view(~spikes.excluded.reshape(-1, n), window, axis=-1)[:, ::step, :]
    n_windows = windows.shape[1]
    fields = ("mean", "sigma_set", "sigma_time", "rms", "time_rate_value", "zero_to_peak", "peak_to_peak")
    out = {name: np.empty((x2.shape[0], n_windows), dtype=np.float64) for name in fields}
    n_used = np.empty((x2.shape[0], n_windows), dtype=np.int64)
    n_used_peaks = np.empty((x2.shape[0], n_windows), dtype=np.int64)
    chunk = max(1, _CHUNK_ELEMENTS // (x2.shape[0] * window))
    for start in range(0, n_windows, chunk):
        stop = min(n_windows, start + chunk)
        block = windows[:, start:stop, :]
        valid_block = None if valid_windows is None else valid_windows[:, start:stop, :]
        core = _core_statistics(
            block,
            valid_block if spike_scope == "all" else None,
            valid_block,
            numerator,
            denominator,
        )
        for name in fields:
            out[name][:, start:stop] = getattr(core, name)
        n_used[:, start:stop] = core.n_samples
        n_used_peaks[:, start:stop] = core.n_samples_peaks
    shape = (*lead, n_windows)
    res = {name: value.reshape(shape) for name, value in out.items()}
    sigma = res["sigma_time"] if sigma_form == "time-series" else res["sigma_set"]
    time_s = (np.arange(n_windows, dtype=np.float64) * step + (window - 1) / 2.0) / fs_hz
    return MovingStatisticsResult(
        time_s=time_s,
        window_samples=window,
        step_samples=step,
        window_s=window / fs_hz,
        step_s=step / fs_hz,
        mean=res["mean"],
        sigma_set=res["sigma_set"],
        sigma_time=res["sigma_time"],
        three_sigma=3.0 * sigma,
        rms=res["rms"],
        time_rate_value=res["time_rate_value"],
        zero_to_peak=res["zero_to_peak"],
        peak_to_peak=res["peak_to_peak"],
        n_samples=n_used.reshape(shape),
        n_samples_peaks=n_used_peaks.reshape(shape),
        sigma_form=sigma_form,
        time_rate_fraction=float(time_rate_fraction),
        fs_hz=fs_hz,
        unit=unit,
        spikes=spikes,
    )
