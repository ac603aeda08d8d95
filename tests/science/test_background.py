"""S/N against background runs (dmhub.science.background, §7.3.1)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from dmhub.science.background import compare_with_background
from dmhub.science.spectra import psd_welch


@dataclasses.dataclass(frozen=True)
class Spectrum:
    freq_hz: np.ndarray
    psd: np.ndarray
    unit: str = "N"


FREQ = np.arange(6, dtype=np.float64) * 0.5


def test_constructed_spectra() -> None:
    operating = Spectrum(FREQ, np.array([[1.0, 10.0, 4.0, 0.0, 2.0, 1e-3], [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]]))
    before = Spectrum(FREQ, np.array([[1.0, 1.0, 1.0, 0.0, 1.0, 1.0], [0.5, 0.5, 0.5, 0.5, 0.5, 0.5]]))
    after = Spectrum(FREQ, np.array([[0.5, 2.5, 0.5, 0.0, 0.0, 1.0], [0.25, 0.25, 0.25, 0.25, 0.25, 2.0]]))
    r = compare_with_background(operating, [before, after], threshold_db=6.0, subtract=True)
    np.testing.assert_array_equal(
        r.background_psd, [[1.0, 2.5, 1.0, 0.0, 1.0, 1.0], [0.5, 0.5, 0.5, 0.5, 0.5, 2.0]]
    )
    np.testing.assert_array_equal(r.background_source, [[0, 1, 0, 0, 0, 0], [0, 0, 0, 0, 0, 1]])
    expected = 10 * np.log10(np.array([[1.0, 4.0, 4.0, np.nan, 2.0, 1e-3], [2.0, 2.0, 2.0, 2.0, 2.0, 0.5]]))
    np.testing.assert_allclose(r.snr_db, expected, rtol=1e-14)
    assert math.isnan(r.snr_db[0, 3])  # 0 against 0: no information
    # 10·log10(4) = 6.02 dB ≥ 6 dB; 2× = 3.01 dB is not
    np.testing.assert_array_equal(
        r.assessable, [[False, True, True, False, False, False], [False, False, False, False, False, False]]
    )
    np.testing.assert_allclose(r.assessable_fraction, [2 / 6, 0.0])
    assert r.subtracted_psd is not None and r.clipped is not None
    np.testing.assert_allclose(
        r.subtracted_psd, [[0.0, 7.5, 3.0, 0.0, 1.0, 0.0], [0.5, 0.5, 0.5, 0.5, 0.5, 0.0]]
    )
    np.testing.assert_array_equal(
        r.clipped, [[False, False, False, False, False, True], [False, False, False, False, False, True]]
    )
    assert (r.n_background, r.threshold_db, r.unit, r.subtract) == (2, 6.0, "N", True)


def test_threshold_is_inclusive_and_zero_background_is_assessable() -> None:
    operating = Spectrum(FREQ[:3], np.array([10.0, 1.0, 5.0]))
    background = Spectrum(FREQ[:3], np.array([1.0, 0.0, 5.0]))
    r = compare_with_background(operating, background, threshold_db=10.0)
    assert r.snr_db[0] == pytest.approx(10.0, abs=1e-14)
    assert list(r.assessable) == [True, True, False]
    assert r.snr_db[1] == math.inf
    assert r.subtracted_psd is None and r.clipped is None and not r.subtract
    assert compare_with_background(operating, background, threshold_db=0.0).assessable[2]


def test_welch_spectra_line_above_background() -> None:
    rng = np.random.default_rng(12)
    fs, n = 1000.0, 60_000
    t = np.arange(n) / fs
    noise = [0.01 * rng.standard_normal(n) for _ in range(3)]
    before = psd_welch(noise[0], fs, segment_samples=1024, unit="N")
    after = psd_welch(1.5 * noise[1], fs, segment_samples=1024, unit="N")  # the noise rose during the test
    operating = psd_welch(noise[2] + 0.05 * np.sin(2 * np.pi * 120.0 * t), fs, segment_samples=1024, unit="N")
    r = compare_with_background(operating, [before, after], threshold_db=10.0, subtract=True)
    k0 = int(np.argmax(operating.psd))
    assert abs(r.freq_hz[k0] - 120.0) < operating.df_hz
    assert np.all(r.assessable[k0 - 1 : k0 + 2])
    far = np.abs(np.arange(r.freq_hz.size) - k0) > 6
    assert not np.any(r.assessable[far])
    # off the line the operating noise (σ = 0.01) is below the "after" background (σ = 0.015)
    assert np.median(r.snr_db[far]) == pytest.approx(10 * math.log10(1 / 1.5**2), abs=0.5)
    assert np.mean(r.background_source[far] == 1) > 0.95
    assert r.subtracted_psd is not None and r.clipped is not None
    assert np.mean(r.clipped[far]) > 0.95
    power = float(np.sum(r.subtracted_psd[k0 - 2 : k0 + 3])) * operating.df_hz
    assert math.sqrt(power) == pytest.approx(0.05 / math.sqrt(2), rel=0.01)


def test_rejects_mismatched_or_bad_inputs() -> None:
    op = Spectrum(FREQ, np.ones(6))
    with pytest.raises(ValueError, match="freq_hz"):
        compare_with_background(op, Spectrum(FREQ * 2, np.ones(6)), threshold_db=6.0)
    with pytest.raises(ValueError, match="freq_hz"):
        compare_with_background(op, Spectrum(FREQ[:5], np.ones(5)), threshold_db=6.0)
    with pytest.raises(ValueError, match="channels"):
        compare_with_background(op, Spectrum(FREQ, np.ones((2, 6))), threshold_db=6.0)
    with pytest.raises(ValueError, match="unit"):
        compare_with_background(op, Spectrum(FREQ, np.ones(6), unit="N m"), threshold_db=6.0)
    with pytest.raises(ValueError, match="backgrounds"):
        compare_with_background(op, [], threshold_db=6.0)
    with pytest.raises(ValueError, match="threshold_db"):
        compare_with_background(op, op, threshold_db=math.nan)
    with pytest.raises(ValueError, match=r"operating\.psd"):
        compare_with_background(Spectrum(FREQ, -np.ones(6)), op, threshold_db=6.0)
    with pytest.raises(ValueError, match=r"backgrounds\[0\].psd"):
        compare_with_background(op, Spectrum(FREQ, np.ones(5)), threshold_db=6.0)
    a = psd_welch(np.ones(4096), 1000.0, segment_samples=1024)
    b = psd_welch(np.ones(4096), 1000.0, segment_samples=2048)
    with pytest.raises(ValueError, match="freq_hz"):
        compare_with_background(a, b, threshold_db=6.0)
