"""The extremes of buckets of consecutive samples: the one min/max reduction behind every server-side
decimation (ARCHITECTURE.md convention 10).

A bucket is a run of consecutive samples along the last axis, given by the index of its first sample
(``starts``, increasing, ``starts[0] == 0``; the last bucket runs to the end). For each bucket the index of
its first maximum or minimum is kept — a sample of the input, exactly, never an average — so a peak, a
spike or a line survives any reduction. NaN is ignored inside a bucket; a bucket of only NaN yields its
first index (a gap in the data stays a gap).

Callers: :func:`dmhub.figures.decimate.decimate_series` / ``decimate_spectrum`` (the figures' envelopes)
and :func:`dmhub.ingest.canonical.decimate_minmax` / ``preview_canonical`` (a stored recording's preview,
block by block).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def fixed_starts(n: int, bucket: int) -> IntArray:
    """First index of each bucket of ``bucket`` samples (the last one may be shorter) over ``n`` samples."""
    if isinstance(bucket, bool) or int(bucket) != bucket or bucket < 1:
        raise ValueError(f"bucket={bucket!r} must be an integer >= 1")
    if n < 1:
        raise ValueError(f"n={n!r} must be at least 1 sample")
    return np.arange(0, n, int(bucket), dtype=np.int64)


def _uniform_step(starts: IntArray, n: int) -> int | None:
    """The bucket size when every bucket has it but the last (which is no longer), else None."""
    step = int(starts[1] - starts[0]) if starts.size > 1 else n
    if n - int(starts[-1]) > step or (starts.size > 2 and np.any(np.diff(starts) != step)):
        return None
    return step


def bucket_extreme(values: NDArray[np.floating], starts: IntArray, *, largest: bool) -> IntArray:
    """Index of the first maximum (``largest``) or minimum of each bucket along the last axis.

    Parameters
    ----------
    values : NDArray
        ``(n,)`` or ``(k, n)`` samples (any float dtype), NaN ignored.
    starts : NDArray[np.int64]
        ``(b,)`` first index of each bucket, increasing, ``starts[0] == 0``.
    largest : bool
        The maximum (True) or the minimum (False).

    Returns
    -------
    NDArray[np.int64]
        ``(b,)`` or ``(k, b)`` index into the last axis of ``values``.
    """
    arr = np.asarray(values)
    if not np.issubdtype(arr.dtype, np.floating):
        arr = arr.astype(np.float64)  # integer samples: the fill values ±inf need a float
    n = arr.shape[-1]
    if starts.size == 0 or starts[0] != 0 or np.any(np.diff(starts) <= 0) or starts[-1] >= n:
        raise ValueError(f"starts must increase from 0 and stay below {n} samples")
    fill = -np.inf if largest else np.inf
    nan = np.isnan(arr)
    cmp = np.where(nan, fill, arr) if nan.any() else arr
    step = _uniform_step(starts, n)
    if step is not None:
        # buckets of one size (the last one padded with the fill value, never an extreme before a sample):
        # argmax/argmin over a reshaped view, the first extreme of each bucket
        pad = starts.size * step - n
        if pad:
            cmp = np.concatenate([cmp, np.full((*cmp.shape[:-1], pad), fill, dtype=cmp.dtype)], axis=-1)
        shaped = cmp.reshape(*cmp.shape[:-1], starts.size, step)
        first = shaped.argmax(axis=-1) if largest else shaped.argmin(axis=-1)
        return np.asarray(first + starts, dtype=np.int64)
    ufunc = np.maximum if largest else np.minimum
    extreme = ufunc.reduceat(cmp, starts, axis=-1)
    counts = np.diff(np.append(starts, n))
    segment = np.repeat(np.arange(starts.size), counts)
    position = np.where(cmp == extreme[..., segment], np.arange(n, dtype=np.int64), n)
    return np.asarray(np.minimum.reduceat(position, starts, axis=-1), dtype=np.int64)


def minmax_pairs(values: NDArray[np.floating], starts: IntArray) -> IntArray:
    """Each bucket's minimum and maximum in time order, two indices per bucket along the last axis.

    ``(n,)`` → ``(2b,)``, ``(k, n)`` → ``(k, 2b)``: index ``2i`` is the earlier of bucket ``i``'s minimum
    and maximum, ``2i + 1`` the later (the same index twice when they coincide, so every channel of a 2-D
    input keeps the same number of points). The indices increase along the last axis.
    """
    imin = bucket_extreme(values, starts, largest=False)
    imax = bucket_extreme(values, starts, largest=True)
    out = np.empty((*imin.shape[:-1], 2 * imin.shape[-1]), dtype=np.int64)
    out[..., 0::2] = np.minimum(imin, imax)
    out[..., 1::2] = np.maximum(imin, imax)
    return out


def minmax_indices(values: NDArray[np.floating], starts: IntArray) -> IntArray:
    """The distinct sample indices of the buckets' minima and maxima of a 1-D series, increasing
    (:func:`minmax_pairs` with a coinciding pair kept once)."""
    if np.asarray(values).ndim != 1:
        raise ValueError("values must be 1-D")
    return np.unique(minmax_pairs(values, starts)).astype(np.int64)
