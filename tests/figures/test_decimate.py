"""Server-side decimation (dmhub.figures.decimate): bounds respected, peaks and extremes kept exactly."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.figures.decimate import (
    decimate_heatmap,
    decimate_series,
    decimate_spectrum,
    mask_ranges,
    sample_window,
)

FS = 3000.0


def _floor_with_lines(n: int, line_bins: list[int], seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    freq = np.arange(n) * (FS / (2 * (n - 1)))
    psd = 1e-6 * (1.0 + 0.5 * rng.random(n))  # floor between 1e-6 and 1.5e-6
    for k, b in enumerate(line_bins):
        psd[b] = 1e-3 * (1.0 + k)  # lines 30 dB and more above the floor
    return freq, psd


# ------------------------------------------------------------------------------------------- spectra


@pytest.mark.parametrize("keep", ["max", "minmax"])
@pytest.mark.parametrize("scale", ["log", "linear"])
def test_every_line_above_the_floor_survives_exactly(keep: str, scale: str) -> None:
    n = 2**16 + 1
    lines = [7, 400, 1001, 5003, 12345, 40000, 65000]  # one per bucket at either spacing
    freq, psd = _floor_with_lines(n, lines)
    d = decimate_spectrum(freq, psd, max_points=1000, keep=keep, scale=scale)  # type: ignore[arg-type]
    assert d.decimated
    assert d.freq_hz.size <= 1000
    kept = dict(zip(d.source_index.tolist(), d.value.tolist(), strict=True))
    for b in lines:
        assert kept[b] == psd[b]  # value exact, at its own frequency
        assert d.freq_hz[d.source_index.tolist().index(b)] == freq[b]
    positive = freq > 0 if scale == "log" else np.ones(n, dtype=bool)
    assert d.value.max() == psd[positive].max()


def test_log_buckets_use_the_whole_budget_and_keep_low_frequencies_unreduced() -> None:
    freq, psd = _floor_with_lines(8193, [])
    d = decimate_spectrum(freq, psd, max_points=2000)
    assert 1900 < d.freq_hz.size <= 2000
    # low frequencies: bins are wider than the log buckets there, so every bin is kept
    np.testing.assert_array_equal(d.source_index[:50], np.arange(1, 51))
    # DC is not drawable on a log axis
    assert d.freq_hz.min() > 0


@settings(max_examples=40, deadline=None)
@given(
    n=st.integers(min_value=2, max_value=5000),
    max_points=st.integers(min_value=2, max_value=700),
    keep=st.sampled_from(["max", "minmax"]),
    scale=st.sampled_from(["log", "linear"]),
    seed=st.integers(min_value=0, max_value=2**31),
)
def test_spectrum_bucket_properties(n: int, max_points: int, keep: str, scale: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    freq = np.cumsum(rng.uniform(0.1, 2.0, n)) - 0.5  # first bin may be <= 0
    value = rng.lognormal(0.0, 2.0, n)
    d = decimate_spectrum(freq, value, max_points=max_points, keep=keep, scale=scale)  # type: ignore[arg-type]
    assert d.freq_hz.size <= max_points
    np.testing.assert_array_equal(d.value, value[d.source_index])
    np.testing.assert_array_equal(d.freq_hz, freq[d.source_index])
    assert np.all(np.diff(d.source_index) > 0)
    starts = d.bucket_start
    for b in range(starts.size - 1):
        bucket = value[starts[b] : starts[b + 1]]
        inside = d.value[(d.source_index >= starts[b]) & (d.source_index < starts[b + 1])]
        assert inside.max() == bucket.max()
        if keep == "minmax":
            assert inside.min() == bucket.min()
    considered = freq > 0 if scale == "log" else np.ones(n, dtype=bool)
    if considered.any():
        assert d.value.max() == value[considered].max()


def test_nan_runs_collapse_to_one_gap_and_mask_survives() -> None:
    freq = np.arange(1, 100_001, dtype=np.float64)
    values = np.full(freq.size, np.nan)
    values[[10, 11, 12, 50_000, 99_999]] = [1.0, 2.0, 3.0, 4.0, 5.0]
    d = decimate_spectrum(freq, values, max_points=500)
    finite = np.isfinite(d.value)
    assert set(d.source_index[finite].tolist()) == {10, 11, 12, 50_000, 99_999}
    gaps = np.isnan(d.value)
    assert not np.any(gaps[1:] & gaps[:-1])  # never two NaN points in a row


def test_freq_range_restricts_the_bins() -> None:
    freq, psd = _floor_with_lines(4097, [2000])
    d = decimate_spectrum(freq, psd, max_points=100, freq_range_hz=(600.0, 900.0))
    assert d.freq_hz.min() >= 600.0 and d.freq_hz.max() <= 900.0
    assert d.n_input == np.count_nonzero((freq >= 600.0) & (freq <= 900.0))
    assert psd[2000] in d.value  # 2000 · 0.366 Hz = 732 Hz is inside


def test_small_spectrum_is_returned_whole() -> None:
    freq = np.linspace(0.0, 10.0, 11)
    d = decimate_spectrum(freq, freq**2, max_points=2000, scale="linear")
    assert not d.decimated
    np.testing.assert_array_equal(d.freq_hz, freq)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"max_points": 1}, "max_points=1"),
        ({"scale": "octave"}, "scale='octave'"),
        ({"keep": "mean"}, "keep='mean'"),
        ({"freq_range_hz": (5.0, 1.0)}, "freq_range_hz"),
    ],
)
def test_spectrum_validation(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(ValueError, match=message.replace("(", r"\(")):
        decimate_spectrum(np.arange(10.0), np.ones(10), **kwargs)  # type: ignore[arg-type]


def test_spectrum_rejects_unsorted_frequencies() -> None:
    with pytest.raises(ValueError, match="strictly increasing"):
        decimate_spectrum([1.0, 3.0, 2.0], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="value has 2 bins"):
        decimate_spectrum([1.0, 2.0, 3.0], [1.0, 1.0])


# ------------------------------------------------------------------------------------------- series


def test_series_envelope_keeps_every_spike_and_the_extremes() -> None:
    rng = np.random.default_rng(3)
    n = 240_000
    x = 0.01 * rng.standard_normal(n)
    spikes = [17, 99_999, 150_001, n - 1]
    x[spikes] = [5.0, -4.0, 3.0, 2.0]
    d = decimate_series(x, FS, t0_s=10.0, max_points=4000)
    assert d.decimated and d.value.size <= 4000
    assert d.bucket_samples == math.ceil(n / 2000)
    for s in spikes:
        assert s in d.source_index.tolist()
    assert d.value.max() == x.max() and d.value.min() == x.min()
    np.testing.assert_allclose(d.time_s, 10.0 + d.source_index / FS, rtol=0, atol=1e-12)
    assert np.all(np.diff(d.time_s) > 0)


@settings(max_examples=40, deadline=None)
@given(
    n=st.integers(min_value=1, max_value=20_000),
    max_points=st.integers(min_value=2, max_value=1000),
    seed=st.integers(min_value=0, max_value=2**31),
)
def test_series_bucket_min_and_max_are_kept(n: int, max_points: int, seed: int) -> None:
    x = np.random.default_rng(seed).standard_normal(n)
    d = decimate_series(x, 100.0, max_points=max_points)
    assert d.value.size <= max_points
    np.testing.assert_array_equal(d.value, x[d.source_index])
    k = d.bucket_samples
    for start in range(0, n, k):
        kept = d.value[(d.source_index >= start) & (d.source_index < start + k)]
        assert kept.max() == x[start : start + k].max()
        assert kept.min() == x[start : start + k].min()


def test_series_window_returns_raw_samples_when_few_enough() -> None:
    x = np.arange(30_000, dtype=np.float64)
    d = decimate_series(x, 1000.0, t0_s=2.0, time_range_s=(5.0, 6.0), max_points=4000)
    assert not d.decimated
    assert (d.start_index, d.stop_index) == (3000, 4001)
    np.testing.assert_array_equal(d.value, x[3000:4001])
    assert d.time_s[0] == pytest.approx(5.0) and d.time_s[-1] == pytest.approx(6.0)


def test_sample_window_validation() -> None:
    assert sample_window(100, 10.0) == (0, 100)
    with pytest.raises(ValueError, match="fs=0"):
        sample_window(100, 0.0)
    with pytest.raises(ValueError, match="start < stop"):
        sample_window(100, 10.0, time_range_s=(3.0, 1.0))


# ------------------------------------------------------------------------------------------ heatmaps


def test_heatmap_columns_are_block_maxima_and_lines_stay_in_their_column() -> None:
    rng = np.random.default_rng(5)
    n_speeds, n_freq = 80, 4097
    freq = np.arange(n_freq) * (1500.0 / 4096)
    z = rng.random((n_speeds, n_freq))
    line_bins = rng.integers(0, n_freq, n_speeds)
    z[np.arange(n_speeds), line_bins] = 100.0
    h = decimate_heatmap(freq, z, max_bins=1024)
    assert h.z.shape[0] == n_speeds and h.z.shape[1] <= 1024
    size = h.bins_per_column
    assert size == math.ceil(n_freq / 1024)
    for c in range(h.z.shape[1]):
        block = z[:, c * size : (c + 1) * size]
        np.testing.assert_array_equal(h.z[:, c], block.max(axis=1))
    for row, b in enumerate(line_bins):
        col = int(np.argmax(h.z[row]))
        assert h.z[row, col] == 100.0
        assert h.lower[col] <= freq[b] <= h.upper[col]
        assert abs(h.axis_values[col] - freq[b]) <= 0.5 * (h.upper[col] - h.lower[col]) + 1e-12


def test_heatmap_along_axis_0_with_nan_and_range() -> None:
    t = np.arange(50, dtype=np.float64)
    z = np.arange(50.0 * 3).reshape(50, 3)
    z[10:20, 1] = np.nan
    z[0:8, 2] = np.nan
    h = decimate_heatmap(t, z, max_bins=5, axis=0, value_range=(0.0, 39.0))
    assert h.z.shape == (5, 3) and h.bins_per_column == 8
    np.testing.assert_array_equal(h.z[:, 0], z[7:40:8, 0])
    assert h.z[1, 1] == z[9, 1]  # rows 8..15, NaN from 10 on: the finite maximum
    assert h.z[2, 1] == z[23, 1]
    assert np.isnan(h.z[0, 2])  # a column of NaN stays a gap
    np.testing.assert_array_equal(h.lower, [0.0, 8.0, 16.0, 24.0, 32.0])
    np.testing.assert_array_equal(h.upper, [7.0, 15.0, 23.0, 31.0, 39.0])


def test_heatmap_small_input_and_validation() -> None:
    h = decimate_heatmap([1.0, 2.0], np.ones((3, 2)), max_bins=10)
    assert not h.decimated and h.z.shape == (3, 2)
    with pytest.raises(ValueError, match="z has 2 values along axis -1 but axis_values has 3"):
        decimate_heatmap([1.0, 2.0, 3.0], np.ones((3, 2)))
    with pytest.raises(ValueError, match="max_bins=0"):
        decimate_heatmap([1.0, 2.0], np.ones((3, 2)), max_bins=0)


# ------------------------------------------------------------------------------------------ ranges


def test_mask_ranges_cover_every_flagged_bin_within_the_bound() -> None:
    rng = np.random.default_rng(8)
    freq = np.arange(1, 20_001, dtype=np.float64) * 0.25
    mask = rng.random(freq.size) < 0.2  # thousands of separate runs
    for scale in ("log", "linear"):
        ranges = mask_ranges(freq, mask, max_ranges=50, scale=scale)  # type: ignore[arg-type]
        assert 1 <= ranges.shape[0] <= 50
        assert np.all(ranges[:, 0] < ranges[:, 1]) and np.all(ranges[1:, 0] > ranges[:-1, 1])
        flagged = freq[mask]
        covered = np.zeros(flagged.size, dtype=bool)
        for lo, hi in ranges:
            covered |= (flagged >= lo) & (flagged <= hi)
        assert covered.all()


def test_mask_ranges_exact_cells_when_few() -> None:
    freq = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    mask = np.array([False, True, True, False, False, True])
    ranges = mask_ranges(freq, mask, scale="linear")
    np.testing.assert_allclose(ranges, [[1.5, 3.5], [5.5, 6.5]])
    assert mask_ranges(freq, np.zeros(6, dtype=bool)).shape == (0, 2)
