"""The one min/max reduction (dmhub.science.extremes), against a plain loop over the buckets, and the proof
that its two callers — the figures' series decimation and the stored recordings' preview — keep the same
samples."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from dmhub.figures.decimate import decimate_series
from dmhub.ingest.canonical import decimate_minmax
from dmhub.science.extremes import bucket_extreme, fixed_starts, minmax_indices, minmax_pairs


def _loop_extremes(x: np.ndarray, starts: np.ndarray) -> tuple[list[int], list[int]]:
    """First minimum and first maximum of each bucket by a Python loop (NaN ignored; all-NaN: first)."""
    ends = [*starts[1:].tolist(), x.size]
    imin, imax = [], []
    for a, b in zip(starts.tolist(), ends, strict=True):
        finite = [i for i in range(a, b) if not np.isnan(x[i])]
        if not finite:
            imin.append(a)
            imax.append(a)
            continue
        imin.append(min(finite, key=lambda i: (x[i], i)))
        imax.append(min(finite, key=lambda i: (-x[i], i)))
    return imin, imax


@settings(max_examples=60, deadline=None)
@given(
    x=arrays(
        np.float64,
        st.integers(1, 500),
        elements=st.one_of(st.floats(-1e6, 1e6), st.just(float("nan")), st.sampled_from([0.0, 1.0])),
    ),
    bucket=st.integers(1, 60),
)
def test_extremes_are_the_first_min_and_max_of_each_bucket(x, bucket):
    starts = fixed_starts(x.size, bucket)
    imin, imax = _loop_extremes(x, starts)
    np.testing.assert_array_equal(bucket_extreme(x, starts, largest=False), imin)
    np.testing.assert_array_equal(bucket_extreme(x, starts, largest=True), imax)
    pairs = minmax_pairs(x, starts)
    np.testing.assert_array_equal(pairs[0::2], np.minimum(imin, imax))
    np.testing.assert_array_equal(pairs[1::2], np.maximum(imin, imax))
    np.testing.assert_array_equal(minmax_indices(x, starts), sorted(set(imin) | set(imax)))


@settings(max_examples=60, deadline=None)
@given(
    x=arrays(
        np.float64,
        st.integers(2, 400),
        elements=st.one_of(st.floats(-1e6, 1e6), st.just(float("nan")), st.sampled_from([0.0, 1.0])),
    ),
    cuts=st.sets(st.integers(1, 399), max_size=30),
)
def test_buckets_of_unequal_size_are_reduced_as_a_loop_does(x, cuts):
    starts = np.array(sorted({0, *(c for c in cuts if c < x.size)}), dtype=np.int64)
    imin, imax = _loop_extremes(x, starts)
    np.testing.assert_array_equal(bucket_extreme(x, starts, largest=False), imin)
    np.testing.assert_array_equal(bucket_extreme(x, starts, largest=True), imax)


def test_integer_samples_are_reduced_as_their_float_values():
    x = np.array([[3, -7, 2, 9, 9, 0, -7]], dtype=np.int16)
    starts = fixed_starts(7, 3)
    np.testing.assert_array_equal(minmax_pairs(x, starts), minmax_pairs(x.astype(np.float64), starts))
    np.testing.assert_array_equal(minmax_pairs(x, starts), [[0, 1, 3, 5, 6, 6]])


def test_two_dimensional_input_is_each_row_alone():
    rng = np.random.default_rng(3)
    x = rng.standard_normal((4, 1003)).astype(np.float32)
    starts = np.array([0, 5, 6, 400, 1000], dtype=np.int64)  # buckets of unequal size
    pairs = minmax_pairs(x, starts)
    assert pairs.shape == (4, 10)
    for row in range(4):
        np.testing.assert_array_equal(pairs[row], minmax_pairs(x[row], starts))


def test_bad_buckets_are_refused():
    with pytest.raises(ValueError, match="bucket=0"):
        fixed_starts(10, 0)
    with pytest.raises(ValueError, match="starts"):
        bucket_extreme(np.zeros(5), np.array([1, 3], dtype=np.int64), largest=True)
    with pytest.raises(ValueError, match="starts"):
        bucket_extreme(np.zeros(5), np.array([0, 3, 3], dtype=np.int64), largest=True)


@settings(max_examples=60, deadline=None)
@given(
    x=arrays(np.float64, st.integers(1, 3000), elements=st.floats(-1e6, 1e6)),
    max_points=st.integers(2, 400),
)
def test_the_figures_and_the_recording_preview_keep_the_same_samples(x, max_points):
    """``decimate_series`` (figures) and ``decimate_minmax`` (ingest) are one reduction: the same
    buckets, the same kept samples (the preview writes a coinciding min and max twice, the figure once)."""
    fs = 250.0
    series = decimate_series(x, fs, max_points=max_points)
    envelope = decimate_minmax(x, max_points)
    assert series.bucket_samples == envelope.bucket_samples
    np.testing.assert_array_equal(series.source_index, np.unique(envelope.index))
    np.testing.assert_array_equal(series.value, x[np.unique(envelope.index)])
    np.testing.assert_array_equal(envelope.values, x[envelope.index])
