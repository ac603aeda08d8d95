"""The block-by-block Welch PSD and phase spectrum (dmhub.science.welch_stream) against scipy.signal.welch
and the one-shot dmhub.science.spectra functions, for blocks of every awkward size."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal

from dmhub.science import spectra
from dmhub.science.welch_stream import WelchAccumulator, phase_from_psd, psd_blocks


def blocks_of(x: np.ndarray, sizes: list[int]) -> list[np.ndarray]:
    cuts = np.cumsum(sizes)[:-1]
    return np.split(x, cuts, axis=-1)


def grid_for(n: int, fs: float, **kw: object) -> spectra.SegmentGrid:
    return spectra.make_segment_grid(n, fs, **kw)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("segment", "overlap", "sizes"),
    [
        (256, 0.5, [1000] * 10),
        (256, 0.5, [7] * 1428 + [4]),  # blocks far shorter than a segment
        (1000, 0.75, [3333, 1, 6666]),
        (512, 0.0, [10_000]),  # one block: the one-shot case
        (300, 0.9, [2999, 3001, 4000]),
    ],
)
def test_the_streamed_psd_equals_scipy_welch_to_1e_12(segment: int, overlap: float, sizes: list[int]) -> None:
    rng = np.random.default_rng(7)
    fs = 2000.0
    n = sum(sizes)
    x = rng.standard_normal((3, n)) + np.sin(2 * np.pi * 125.0 * np.arange(n) / fs)
    grid = grid_for(n, fs, segment_samples=segment, overlap=overlap)
    got = psd_blocks(blocks_of(x, sizes), grid, 3)
    f, ref = scipy.signal.welch(
        x,
        fs,
        window=scipy.signal.get_window("hann", segment, fftbins=False),
        nperseg=segment,
        noverlap=grid.overlap_samples,
        detrend=False,
        scaling="density",
    )
    np.testing.assert_allclose(got.freq_hz, f, rtol=0, atol=1e-12)
    np.testing.assert_allclose(got.psd, ref, rtol=1e-12, atol=0)
    one_shot = spectra.psd_welch(x, fs, segment_samples=segment, overlap=overlap)
    np.testing.assert_allclose(got.psd, one_shot.psd, rtol=1e-12, atol=0)
    assert got.n_segments == one_shot.n_segments and got.df_hz == one_shot.df_hz


def test_max_hold_streams_and_median_is_refused() -> None:
    rng = np.random.default_rng(3)
    x = rng.standard_normal((2, 8000))
    grid = grid_for(8000, 1000.0, segment_samples=500, overlap=0.5)
    got = psd_blocks(blocks_of(x, [1234, 4321, 2445]), grid, 2, average="max-hold")
    ref = spectra.psd_welch(x, 1000.0, segment_samples=500, overlap=0.5, average="max-hold")
    np.testing.assert_allclose(got.psd, ref.psd, rtol=1e-12)
    with pytest.raises(ValueError, match="average='median' cannot be streamed"):
        WelchAccumulator(grid, 2, average="median")


def test_a_record_not_fed_to_its_end_is_refused() -> None:
    grid = grid_for(4000, 1000.0, segment_samples=500)
    acc = WelchAccumulator(grid, 1)
    acc.feed(np.zeros((1, 3000)))
    with pytest.raises(ValueError, match="only 3000 of the record's 4000 samples"):
        acc.psd()
    with pytest.raises(ValueError, match="fed 5000 samples"):
        acc.feed(np.zeros((1, 2000)))


def test_blocks_are_read_not_copied_or_written() -> None:
    x = np.random.default_rng(1).standard_normal((2, 6000))
    x.setflags(write=False)  # as a read-only mapping of the blob
    grid = grid_for(6000, 1000.0, segment_samples=400, overlap=0.5)
    got = psd_blocks(blocks_of(x, [2500, 3500]), grid, 2)
    np.testing.assert_allclose(got.psd, spectra.psd_welch(x, 1000.0, segment_samples=400).psd, rtol=1e-12)


@pytest.mark.parametrize("reference_hz", [None, 250.0])
def test_the_phase_spectrum_from_the_psds_bins_equals_the_one_shot_phase(reference_hz: float | None) -> None:
    rng = np.random.default_rng(11)
    fs, n = 1000.0, 12_000
    t = np.arange(n) / fs
    x = np.stack(
        [np.sin(2 * np.pi * 100 * t) + 0.5 * np.sin(2 * np.pi * 250 * t + 0.7), np.cos(2 * np.pi * 50 * t)]
    ) + 0.01 * rng.standard_normal((2, n))
    kw = {"segment_samples": 1000, "overlap": 0.5}
    psd = spectra.psd_welch(x, fs, **kw)  # type: ignore[arg-type]
    grid = grid_for(n, fs, **kw)
    got = phase_from_psd(blocks_of(x, [5000, 7000]), psd, grid, reference_hz=reference_hz)
    ref = spectra.phase_spectrum(x, fs, reference_hz=reference_hz, **kw)  # type: ignore[arg-type]
    np.testing.assert_array_equal(got.reference_bin, ref.reference_bin)
    np.testing.assert_allclose(got.cross, ref.cross, rtol=1e-12, atol=1e-12 * np.abs(ref.cross).max())
    strong = np.abs(ref.cross) > 1e-6 * np.abs(ref.cross).max()
    np.testing.assert_allclose(got.phase_rad[strong], ref.phase_rad[strong], atol=1e-9)
    assert got.reference == ref.reference
