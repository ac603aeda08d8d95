"""Server-side decimation, so a browser never receives millions of points (ARCHITECTURE convention 10).

Three reductions, each keeping what an engineer must not miss:

* :func:`decimate_spectrum` — spectra: buckets of equal width in log frequency (or linear), each keeping
  its **maximum** and the frequency of that maximum (or its minimum and maximum). No line is lost: a
  line is the largest value of its bucket, and its value and frequency are kept exactly, not averaged.
  In log mode the number of buckets is raised until the points used reach ``max_points``, because the
  low-frequency buckets are narrower than a bin and stay empty.
* :func:`decimate_series` — long time series: min/max envelope per bucket of equal sample count, the
  two extremes emitted in time order, so a line through them traces the envelope and every spike
  survives.
* :func:`decimate_heatmap` — waterfalls and spectrograms: per-column maxima along one axis (frequency)
  down to at most ``max_bins`` columns of equal bin count.

NaN values are ignored inside a bucket; a bucket holding only NaN keeps one NaN point, so a gap in the
data stays a gap in the figure. The reduction of a bucket to its extremes is :mod:`dmhub.science.extremes`,
the one shared with the stored recordings' previews (:func:`dmhub.ingest.canonical.decimate_minmax`). All functions take plain arrays and return frozen dataclasses with the
indices of what was kept (for tests and for a finer decimation on zoom).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.extremes import bucket_extreme, fixed_starts, minmax_indices

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

FrequencyScale = Literal["log", "linear"]
KeepMode = Literal["max", "minmax"]

_MAX_SEARCH_STEPS = 28


# ------------------------------------------------------------------------------------------- helpers


def _as_1d(name: str, values: ArrayLike) -> FloatArray:
    arr = np.asarray(values, dtype=np.float64)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be 1-D, got shape {arr.shape}")
    return arr


def _check_max_points(name: str, value: int, minimum: int) -> int:
    if isinstance(value, bool) or int(value) != value or value < minimum:
        raise ValueError(f"{name}={value!r} must be an integer >= {minimum}")
    return int(value)


def _check_increasing(name: str, values: FloatArray) -> None:
    if not np.all(np.isfinite(values)):
        raise ValueError(f"{name} must be finite")
    if values.size > 1 and np.any(np.diff(values) <= 0.0):
        raise ValueError(f"{name} must be strictly increasing")


def _range_slice(
    name: str, axis_values: FloatArray, value_range: tuple[float, float] | None
) -> tuple[int, int]:
    """Index span ``[lo, hi)`` of the sorted ``axis_values`` inside ``value_range`` (inclusive)."""
    if value_range is None:
        return 0, axis_values.size
    lo_v, hi_v = (float(v) for v in value_range)
    if not (math.isfinite(lo_v) and math.isfinite(hi_v)) or hi_v <= lo_v:
        raise ValueError(f"{name}={value_range!r} must be two finite values, low < high")
    lo = int(np.searchsorted(axis_values, lo_v, side="left"))
    hi = int(np.searchsorted(axis_values, hi_v, side="right"))
    return lo, hi


def _bucket_counts(starts: IntArray, n: int) -> IntArray:
    return np.diff(np.append(starts, n)).astype(np.int64)


def _kept_indices(values: FloatArray, starts: IntArray, keep: KeepMode) -> IntArray:
    if keep == "max":
        return bucket_extreme(values, starts, largest=True)
    return minmax_indices(values, starts)


def _points_for(bucket_ids: IntArray, keep: KeepMode) -> int:
    """Points the buckets produce: 1 per non-empty bucket (``max``), min(2, size) (``minmax``)."""
    if keep == "max":
        return int(np.count_nonzero(np.diff(bucket_ids))) + 1
    starts = _starts_from_ids(bucket_ids)
    counts = _bucket_counts(starts, bucket_ids.size)
    return int(np.minimum(counts, 2).sum())


def _log_position(freq_hz: FloatArray) -> FloatArray:
    """``log(f/f_0) / log(f_max/f_0)`` in [0, 1]: bucket ``b`` of ``m`` equal log buckets is ``⌊u·m⌋``."""
    return np.asarray(np.log(freq_hz / freq_hz[0]) / math.log(freq_hz[-1] / freq_hz[0]), dtype=np.float64)


def _log_bucket_ids(position: FloatArray, n_buckets: int) -> IntArray:
    ids = np.floor(position * n_buckets).astype(np.int64)
    return np.minimum(ids, n_buckets - 1)


def _starts_from_ids(ids: IntArray) -> IntArray:
    return np.concatenate([[0], np.flatnonzero(np.diff(ids)) + 1]).astype(np.int64)


def points_meta(shown: int, original: int) -> dict[str, int]:
    """What a decimated trace's ``meta["points"]`` says: the points drawn and the points they stand for.

    The UI shows it ("shown 2 000 of 48 001 points") whenever ``shown < original``.
    """
    return {"shown": int(shown), "original": int(original)}


# ------------------------------------------------------------------------------------------- spectra


@dataclass(frozen=True)
class DecimatedSpectrum:
    """A spectrum reduced to at most ``max_points`` points.

    Attributes
    ----------
    freq_hz, value : NDArray[np.float64]
        The kept points, by increasing frequency — input values, exactly (no averaging). A run of
        consecutive NaN points (a masked range) is reduced to its first point: one gap.
    source_index : NDArray[np.int64]
        Index into the input arrays of each kept point.
    bucket_start : NDArray[np.int64]
        Index into the input of the first bin of each bucket, followed by the end of the last bucket
        (``len = n_buckets + 1``); bucket ``b`` covers input bins ``bucket_start[b] … bucket_start[b+1]-1``.
    n_input : int
        Bins considered (after dropping ``f <= 0`` on a log scale and applying ``freq_range_hz``).
    max_points : int
        The bound asked for.
    scale, keep : str
        Bucket spacing (``"log"`` / ``"linear"``) and what each bucket keeps (``"max"`` / ``"minmax"``).
    decimated : bool
        False when every considered bin was kept.
    """

    freq_hz: FloatArray
    value: FloatArray
    source_index: IntArray
    bucket_start: IntArray
    n_input: int
    max_points: int
    scale: str
    keep: str
    decimated: bool


def decimate_spectrum(
    freq_hz: ArrayLike,
    value: ArrayLike,
    *,
    max_points: int = 2000,
    scale: FrequencyScale = "log",
    keep: KeepMode = "max",
    freq_range_hz: tuple[float, float] | None = None,
) -> DecimatedSpectrum:
    """Reduce a spectrum to at most ``max_points`` points without losing a peak.

    Parameters
    ----------
    freq_hz : array_like
        ``(n,)`` strictly increasing frequencies [Hz].
    value : array_like
        ``(n,)`` spectrum (PSD, narrowband RMS, amplitude …) — any unit.
    max_points : int
        Upper bound on the points returned (≥ 2).
    scale : {"log", "linear"}
        Bucket spacing. ``"log"`` drops ``f <= 0`` (not drawable on a log axis) and gives every decade
        the same number of buckets; ``"linear"`` uses buckets of equal bin count.
    keep : {"max", "minmax"}
        ``"max"``: each bucket's maximum at its own frequency (the conservative upper envelope for
        compliance); ``"minmax"``: its minimum and maximum in frequency order (also shows the floor).
    freq_range_hz : (float, float), optional
        Only bins with ``low <= f <= high`` (a zoomed view asks for a finer decimation of its range).

    Returns
    -------
    DecimatedSpectrum
    """
    freq = _as_1d("freq_hz", freq_hz)
    val = _as_1d("value", value)
    if val.size != freq.size:
        raise ValueError(f"value has {val.size} bins but freq_hz has {freq.size}")
    _check_increasing("freq_hz", freq)
    if scale not in ("log", "linear"):
        raise ValueError(f"scale={scale!r} must be 'log' or 'linear'")
    if keep not in ("max", "minmax"):
        raise ValueError(f"keep={keep!r} must be 'max' or 'minmax'")
    max_points = _check_max_points("max_points", max_points, 2)

    lo, hi = _range_slice("freq_range_hz", freq, freq_range_hz)
    if scale == "log":
        lo = max(lo, int(np.searchsorted(freq, 0.0, side="right")))
    hi = max(hi, lo)
    f_sel = freq[lo:hi]
    v_sel = val[lo:hi]
    n = f_sel.size

    def result(kept: IntArray, starts: IntArray, decimated: bool) -> DecimatedSpectrum:
        # a run of NaN points draws as one gap: keep only its first point
        gap = np.isnan(v_sel[kept])
        redundant = gap & np.concatenate([[False], gap[:-1]])
        kept = kept[~redundant]
        return DecimatedSpectrum(
            freq_hz=f_sel[kept],
            value=v_sel[kept],
            source_index=(kept + lo).astype(np.int64),
            bucket_start=(np.append(starts, n) + lo).astype(np.int64),
            n_input=n,
            max_points=max_points,
            scale=scale,
            keep=keep,
            decimated=decimated,
        )

    if n <= max_points:
        every = np.arange(n, dtype=np.int64)
        return result(every, every, False)

    if scale == "linear" or f_sel[0] == f_sel[-1]:
        n_buckets = max_points if keep == "max" else max(max_points // 2, 1)
        size = math.ceil(n / n_buckets)
        starts = np.arange(0, n, size, dtype=np.int64)
    else:
        # the largest bucket count whose non-empty buckets still fit in max_points
        base = max_points if keep == "max" else max(max_points // 2, 1)
        position = _log_position(f_sel)
        best = _log_bucket_ids(position, base)
        # at n·ln(f_max/f_min) buckets even the top two bins are apart: every bin is its own bucket
        low, high = base, max(n, math.ceil(n * math.log(f_sel[-1] / f_sel[0]))) + 2
        for _ in range(_MAX_SEARCH_STEPS):
            if high - low <= 1:
                break
            mid = (low + high) // 2
            ids = _log_bucket_ids(position, mid)
            if _points_for(ids, keep) <= max_points:
                low, best = mid, ids
            else:
                high = mid
        starts = _starts_from_ids(best)
    kept = _kept_indices(v_sel, starts, keep)
    return result(kept, starts, True)


# ------------------------------------------------------------------------------------------ series


@dataclass(frozen=True)
class DecimatedSeries:
    """A uniformly sampled series reduced to its min/max envelope.

    Attributes
    ----------
    time_s, value : NDArray[np.float64]
        Kept samples in time order: each bucket's minimum and maximum (one point if they coincide).
        Values are input samples, exactly.
    source_index : NDArray[np.int64]
        Sample index into the input of each kept point.
    bucket_samples : int
        Samples per bucket (1 when nothing was decimated; the last bucket may be shorter).
    start_index, stop_index : int
        Input sample span ``[start_index, stop_index)`` of the window.
    max_points : int
        The bound asked for.
    decimated : bool
        False when every sample of the window was kept.
    """

    time_s: FloatArray
    value: FloatArray
    source_index: IntArray
    bucket_samples: int
    start_index: int
    stop_index: int
    max_points: int
    decimated: bool

    @property
    def n_input(self) -> int:
        return self.stop_index - self.start_index


def sample_window(
    n_samples: int, fs: float, *, t0_s: float = 0.0, time_range_s: tuple[float, float] | None = None
) -> tuple[int, int]:
    """Sample span ``[i0, i1)`` whose times ``t0 + i/fs`` lie in ``time_range_s`` (inclusive)."""
    if not (math.isfinite(fs) and fs > 0):
        raise ValueError(f"fs={fs!r} must be a positive sampling frequency [Hz]")
    if time_range_s is None:
        return 0, n_samples
    start, stop = (float(v) for v in time_range_s)
    if not (math.isfinite(start) and math.isfinite(stop)) or stop <= start:
        raise ValueError(f"time_range_s={time_range_s!r} must be two finite times, start < stop")
    tol = 1e-9
    i0 = max(0, math.ceil((start - t0_s) * fs - tol))
    i1 = min(n_samples, math.floor((stop - t0_s) * fs + tol) + 1)
    return i0, max(i1, i0)


def decimate_series(
    x: ArrayLike,
    fs: float,
    *,
    t0_s: float = 0.0,
    max_points: int = 4000,
    time_range_s: tuple[float, float] | None = None,
) -> DecimatedSeries:
    """Min/max envelope of a uniformly sampled series in at most ``max_points`` points.

    Parameters
    ----------
    x : array_like
        ``(n,)`` samples (sample ``i`` at ``t0_s + i/fs``).
    fs : float
        Sampling frequency [Hz].
    t0_s : float
        Time of the first sample [s].
    max_points : int
        Upper bound on the points returned (≥ 2); ``max_points // 2`` buckets of equal sample count.
    time_range_s : (float, float), optional
        Only samples in ``[start, stop]`` [s] (the zoomed window of a time-series viewer).

    Returns
    -------
    DecimatedSeries
    """
    arr = _as_1d("x", x)
    max_points = _check_max_points("max_points", max_points, 2)
    if not math.isfinite(t0_s):
        raise ValueError(f"t0_s={t0_s!r} must be finite")
    i0, i1 = sample_window(arr.size, fs, t0_s=t0_s, time_range_s=time_range_s)
    window = arr[i0:i1]
    n = window.size
    if n <= max_points:
        kept = np.arange(n, dtype=np.int64)
        bucket = 1
        decimated = False
    else:
        bucket = math.ceil(n / (max_points // 2))
        kept = minmax_indices(window, fixed_starts(n, bucket))
        decimated = True
    index = (kept + i0).astype(np.int64)
    return DecimatedSeries(
        time_s=t0_s + index / fs,
        value=window[kept],
        source_index=index,
        bucket_samples=bucket,
        start_index=i0,
        stop_index=i1,
        max_points=max_points,
        decimated=decimated,
    )


# ------------------------------------------------------------------------------------------ heatmaps


@dataclass(frozen=True)
class DecimatedHeatmap:
    """A heatmap reduced along one axis to at most ``max_bins`` columns of per-column maxima.

    Attributes
    ----------
    axis_values : NDArray[np.float64]
        ``(m,)`` centre of each column, ``(lower + upper) / 2`` (the input value when ``bins_per_column``
        is 1).
    z : NDArray[np.float64]
        The matrix with the decimated axis of length ``m``: the maximum (NaN ignored) of the input over
        the column's bins.
    lower, upper : NDArray[np.float64]
        ``(m,)`` first and last input axis value in each column.
    bins_per_column : int
        Input bins per column (the last column may hold fewer).
    start_index, stop_index : int
        Input span ``[start_index, stop_index)`` along the axis.
    axis : int
        The decimated axis of ``z``.
    max_bins : int
        The bound asked for.
    decimated : bool
        False when every input bin is its own column.
    """

    axis_values: FloatArray
    z: FloatArray
    lower: FloatArray
    upper: FloatArray
    bins_per_column: int
    start_index: int
    stop_index: int
    axis: int
    max_bins: int
    decimated: bool


def decimate_heatmap(
    axis_values: ArrayLike,
    z: ArrayLike,
    *,
    max_bins: int = 1024,
    axis: int = -1,
    value_range: tuple[float, float] | None = None,
) -> DecimatedHeatmap:
    """Per-column maxima of ``z`` along ``axis`` down to at most ``max_bins`` columns.

    Parameters
    ----------
    axis_values : array_like
        ``(n,)`` strictly increasing coordinates along ``axis`` (frequency [Hz] or time [s]).
    z : array_like
        Matrix with ``z.shape[axis] == n`` (e.g. a waterfall ``(n_speeds, n_freq)``).
    max_bins : int
        Upper bound on the columns (≥ 1); columns hold ``ceil(n / max_bins)`` bins each.
    axis : int
        Axis of ``z`` to decimate.
    value_range : (float, float), optional
        Only coordinates in ``[low, high]`` (zoom).

    Returns
    -------
    DecimatedHeatmap
    """
    coords = _as_1d("axis_values", axis_values)
    mat = np.asarray(z, dtype=np.float64)
    if mat.ndim < 1:
        raise ValueError("z must have at least one axis")
    ax = int(axis) % mat.ndim
    if mat.shape[ax] != coords.size:
        raise ValueError(f"z has {mat.shape[ax]} values along axis {axis} but axis_values has {coords.size}")
    _check_increasing("axis_values", coords)
    max_bins = _check_max_points("max_bins", max_bins, 1)
    lo, hi = _range_slice("value_range", coords, value_range)
    sel = np.take(mat, np.arange(lo, hi), axis=ax)
    c_sel = coords[lo:hi]
    n = c_sel.size
    if n <= max_bins:
        return DecimatedHeatmap(
            axis_values=c_sel.copy(),
            z=sel,
            lower=c_sel.copy(),
            upper=c_sel.copy(),
            bins_per_column=1,
            start_index=lo,
            stop_index=hi,
            axis=ax,
            max_bins=max_bins,
            decimated=False,
        )
    size = math.ceil(n / max_bins)
    starts = np.arange(0, n, size, dtype=np.int64)
    ends = np.minimum(starts + size, n) - 1
    reduced = np.fmax.reduceat(sel, starts, axis=ax)
    lower = c_sel[starts]
    upper = c_sel[ends]
    return DecimatedHeatmap(
        axis_values=0.5 * (lower + upper),
        z=np.asarray(reduced, dtype=np.float64),
        lower=lower,
        upper=upper,
        bins_per_column=size,
        start_index=lo,
        stop_index=hi,
        axis=ax,
        max_bins=max_bins,
        decimated=True,
    )


# ------------------------------------------------------------------------------------- mask ranges


def _cell_edges(freq: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Half-way points between neighbouring bins (the cell each bin stands for)."""
    if freq.size == 1:
        return freq.copy(), freq.copy()
    mid = 0.5 * (freq[1:] + freq[:-1])
    lower = np.concatenate([[freq[0] - (mid[0] - freq[0])], mid])
    upper = np.concatenate([mid, [freq[-1] + (freq[-1] - mid[-1])]])
    return lower, upper


def mask_ranges(
    freq_hz: ArrayLike,
    mask: ArrayLike,
    *,
    max_ranges: int = 100,
    scale: FrequencyScale = "log",
) -> FloatArray:
    """Frequency ranges ``(k, 2)`` covering the bins where ``mask`` is true, at most ``max_ranges``.

    Each bin stands for its cell (half-way to its neighbours). Adjacent flagged bins form one range;
    when there are more than ``max_ranges`` ranges, the ones separated by the narrowest gaps (in log
    frequency on a log scale) are merged — the shading then covers a few unflagged bins too, never
    fewer flagged ones. On a log scale bins at ``f <= 0`` are left out and a range's lower edge is kept
    above 0.
    """
    freq = _as_1d("freq_hz", freq_hz)
    flags = np.asarray(mask, dtype=bool)
    if flags.shape != freq.shape:
        raise ValueError(f"mask has shape {flags.shape} but freq_hz has {freq.shape}")
    _check_increasing("freq_hz", freq)
    max_ranges = _check_max_points("max_ranges", max_ranges, 1)
    lower, upper = _cell_edges(freq)
    if scale == "log":
        positive = freq > 0
        flags = flags & positive
        lower = np.where(lower > 0, lower, 0.5 * freq)
    if not np.any(flags):
        return np.empty((0, 2), dtype=np.float64)
    padded = np.concatenate([[False], flags, [False]]).astype(np.int8)
    change = np.diff(padded)
    run_start = np.flatnonzero(change == 1)
    run_end = np.flatnonzero(change == -1) - 1
    lo = lower[run_start]
    hi = upper[run_end]
    if lo.size > max_ranges:
        gaps = np.log(lo[1:] / hi[:-1]) if scale == "log" else lo[1:] - hi[:-1]
        keep_gap = np.zeros(gaps.size, dtype=bool)
        keep_gap[np.argsort(gaps, kind="stable")[gaps.size - (max_ranges - 1) :]] = True
        first = np.concatenate([[0], np.flatnonzero(keep_gap) + 1])
        last = np.concatenate([np.flatnonzero(keep_gap), [lo.size - 1]])
        lo, hi = lo[first], hi[last]
    return np.column_stack([lo, hi]).astype(np.float64)
