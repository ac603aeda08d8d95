"""Canonical blob: layout, window reads, min/max decimation and streamed previews."""

from __future__ import annotations

import h5py
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from dmhub.ingest import (
    decimate_minmax,
    open_recording,
    preview_canonical,
    read_canonical,
    read_window,
    write_canonical,
)
from dmhub.ingest.canonical import chunk_samples_for

FS = 1000.0
N = 200_000


@pytest.fixture(scope="module")
def canonical(tmp_path_factory):
    """A 3-channel, 200 000-sample recording written through the NPZ reader into the canonical layout."""
    d = tmp_path_factory.mktemp("canon")
    rng = np.random.default_rng(11)
    data = rng.normal(size=(3, N))
    data[1, 123_456] = 50.0  # a spike the preview must keep
    np.savez(
        d / "src.npz",
        data=data,
        channel_names=np.array(["Fx", "Fy", "Mz"]),
        units=np.array(["N", "N", "N m"]),
        fs=FS,
        t0=10.0,
    )
    rec = open_recording(d / "src.npz")
    write_canonical(rec, d / "rec.h5")
    return d / "rec.h5", data


def test_canonical_layout(canonical):
    path, _ = canonical
    with h5py.File(path) as f:
        assert f.attrs["dmhub_format"] == "dmhub.recording" and f.attrs["format_version"] == 1
        assert f.attrs["fs_hz"] == FS and f.attrs["t0_s"] == 10.0 and f.attrs["n_samples"] == N
        ds = f["data"]
        assert ds.shape == (3, N) and ds.chunks == (3, N) and ds.dtype == np.float64  # 4.8 MB: one chunk
        assert ds.id.get_chunk_info(0).byte_offset % 4096 == 0  # page-aligned raw data
        assert list(ds.attrs["channel_names"]) == ["Fx", "Fy", "Mz"]
        assert list(ds.attrs["si_units"]) == ["N", "N", "N m"]
        assert list(ds.attrs["axes"]) == ["x", "y", "rz"]
        np.testing.assert_array_equal(ds.attrs["scale_to_si"], [1.0, 1.0, 1.0])
    rec = read_canonical(path)
    assert rec.metadata["format"] == "npz"  # provenance of the original upload survives


def test_chunks_shrink_for_many_channels():
    assert chunk_samples_for(3, 10**6, 8) == 65536
    assert chunk_samples_for(64, 10**6, 8) == 8192  # 64 × 8192 × 8 B = 4 MiB
    assert chunk_samples_for(3, 100, 8) == 100


def test_a_run_of_up_to_16_mib_is_one_chunk():
    assert chunk_samples_for(6, 240_000, 8) == 240_000  # 11.5 MB: 80 s at 3 kHz
    assert chunk_samples_for(6, 349_525, 8) == 349_525  # 16 MiB − 48 B
    assert chunk_samples_for(6, 349_526, 8) == 65536


def test_read_window_by_time_and_channel(canonical):
    path, data = canonical
    win = read_window(path, 12.0, 12.0105, channels=["Mz", "Fx"])
    # t = 10 + k/1000: samples 2000 … 2010 lie in [12.0, 12.0105]
    assert win.start_sample == 2000 and win.data.shape == (2, 11)
    assert win.channel_names == ("Mz", "Fx") and win.si_units == ("N m", "N")
    np.testing.assert_array_equal(win.data, data[[2, 0], 2000:2011])
    np.testing.assert_allclose(win.time_s, 12.0 + np.arange(11) / FS)
    whole = read_window(path)
    assert whole.data.shape == (3, N)
    empty = read_window(path, 1000.0, 1001.0)
    assert empty.data.shape == (3, 0)
    with pytest.raises(KeyError, match="no channel 'Tz'"):
        read_window(path, channels=["Tz"])


def test_preview_streams_and_keeps_the_extremes(canonical):
    path, data = canonical
    pv = preview_canonical(path, max_points=1000)
    assert pv.values.shape[1] <= 1000
    for i in range(3):
        assert pv.values[i].max() == data[i].max() and pv.values[i].min() == data[i].min()
    assert 50.0 in pv.values[1]
    # identical to decimating the whole array at once
    full = decimate_minmax(data, 1000)
    np.testing.assert_array_equal(pv.values, full.values)
    np.testing.assert_allclose(pv.time_s, 10.0 + full.index / FS)
    zoom = preview_canonical(path, max_points=1000, t_start=133.0, t_end=133.9, channels=["Fy"])
    assert zoom.values.shape == (1, 901) and zoom.bucket_samples == 1  # short window: raw samples


def test_decimate_minmax_small_input_is_returned_whole():
    x = np.array([3.0, 1.0, 2.0])
    env = decimate_minmax(x, 10)
    np.testing.assert_array_equal(env.values, x)
    np.testing.assert_array_equal(env.index, [0, 1, 2])
    with pytest.raises(ValueError, match="max_points=1"):
        decimate_minmax(x, 1)


@settings(max_examples=50, deadline=None)
@given(
    x=arrays(np.float64, st.integers(1, 3000), elements=st.floats(-1e6, 1e6)),
    max_points=st.integers(2, 400),
)
def test_decimate_minmax_properties(x, max_points):
    env = decimate_minmax(x, max_points)
    assert env.values.size <= max_points
    np.testing.assert_array_equal(env.values, x[env.index])  # points are real samples
    assert np.all(np.diff(env.index) >= 0)  # in time order
    assert env.values.max() == x.max() and env.values.min() == x.min()  # peaks survive


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_chunks_written_directly_read_back_exactly_with_a_partial_last_chunk(tmp_path, dtype):
    """Uncompressed chunks are handed to HDF5 as their bytes (``write_direct_chunk``), the last one padded
    to full size: every sample reads back bit for bit, nothing beyond the end is visible, and the
    statistics are those of the samples."""
    n = 5 * 2**20 // 3 + 17  # 21 MB in float32, 42 MB in float64: several chunks, the last one partial
    x = np.random.default_rng(12).standard_normal((3, n)).astype(dtype)
    np.savez(
        tmp_path / "src.npz",
        data=x,
        channel_names=np.array(["a", "b", "c"]),
        units=np.array(["N"] * 3),
        fs=FS,
    )
    summary = write_canonical(open_recording(tmp_path / "src.npz"), tmp_path / "big.h5")
    with h5py.File(tmp_path / "big.h5") as f:
        ds = f["data"]
        assert ds.shape == (3, n) and ds.dtype == dtype
        assert ds.chunks == (3, 65536) and n % 65536
        assert ds[...].tobytes() == x.tobytes()
    wide = x.astype(np.float64)
    np.testing.assert_allclose(summary.mean, wide.mean(axis=1), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(summary.rms, np.sqrt((wide**2).mean(axis=1)), rtol=1e-12)
    assert summary.min == tuple(wide.min(axis=1)) and summary.max == tuple(wide.max(axis=1))


def test_read_ahead_keeps_order_raises_where_the_producer_failed_and_stops_early():
    import threading

    from dmhub.ingest.canonical import read_ahead

    def blocks(fail_at=None):
        for i in range(10):
            if i == fail_at:
                raise ValueError(f"block {i} is broken")
            yield np.full((2, 3), i)

    assert [int(b[0, 0]) for b in read_ahead(blocks())] == list(range(10))
    seen = []
    with pytest.raises(ValueError, match="block 4 is broken"):
        for b in read_ahead(blocks(fail_at=4)):
            seen.append(int(b[0, 0]))
    assert seen == [0, 1, 2, 3]  # every block before the broken one, none after
    it = read_ahead(blocks(), depth=1)
    next(it)
    it.close()  # the consumer stops early: the producer thread ends too
    assert not any(t.name == "dmhub-read-ahead" and t.is_alive() for t in threading.enumerate())
