"""Processing design of §8.2 [1] (eqs. 8.2-1 … 8.2-6), cases worked by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmhub.science.design import (
    DEFAULT_SAMPLING_MARGIN,
    accuracy_from_record,
    accuracy_from_segments,
    accuracy_from_smoothing,
    accuracy_of_psd,
    design_processing,
    next_power_of_two,
)
from dmhub.science.spectra import psd_welch, smooth_psd


def test_worked_case_paddle_band_default_margin() -> None:
    """f_h = 250 Hz (the paddle-drive band), σ/m = 10 %, B_e = 1 Hz, default fs = 2.5 f_h.

    By hand: fs = 625 Hz, Δt = 1.6 ms < 1/(2·250) = 2 ms (8.2-2); T = 1/(1·0.1²) = 100 s (8.2-4);
    N = 100/0.0016 = 62 500 (8.2-5); next power of two 65 536 → L = 3 036;
    2n+1 = B_e·T·(N+L)/N = 100·65536/62500 = 104.8576 → n = ⌈51.93⌉ = 52, 2n+1 = 105 (8.2-6);
    achieved σ/m = 1/sqrt(105·62500/65536) = 0.099932.
    """
    d = design_processing(250.0, 0.1, 1.0)
    assert DEFAULT_SAMPLING_MARGIN == 2.5
    assert d.fs_hz == 625.0 and d.sampling_margin == 2.5
    assert d.dt_s == pytest.approx(1.6e-3, rel=1e-15)
    assert d.dt_s < 1 / (2 * 250.0)
    assert d.record_s == pytest.approx(100.0, rel=1e-14)
    assert d.n_samples == 62_500
    assert d.n_zeros == 3_036 and d.nfft == 65_536
    assert d.smoothing_n == 52 and d.smoothing_count == 105
    assert d.achieved_accuracy == pytest.approx(1 / math.sqrt(105 * 62500 / 65536), rel=1e-14)
    assert d.achieved_accuracy == pytest.approx(0.099932, abs=1e-6)
    assert d.bin_width_hz == pytest.approx(625 / 65536, rel=1e-15)
    assert d.achieved_bandwidth_hz == pytest.approx(105 * 625 / 65536, rel=1e-14)
    assert d.achieved_bandwidth_hz >= 1.0
    assert d.recorded_s == pytest.approx(100.0, rel=1e-14)


def test_worked_case_wheel_fs_given() -> None:
    """Wheel on the Kistler table: f_h = 1 kHz, fs = 3 kHz (§10.1.3.1), σ/m = 20 %, B_e = 0.5 Hz.

    By hand: T = 1/(0.5·0.04) = 50 s; N = 50·3000 = 150 000; 2^18 = 262 144 → L = 112 144;
    2n+1 = 0.5·262144/3000 = 43.69 → n = ⌈21.35⌉ = 22, 2n+1 = 45;
    σ/m = 1/sqrt(45·150000/262144) = 0.19707.
    """
    d = design_processing(1000.0, 0.2, 0.5, fs_hz=3000.0)
    assert d.sampling_margin == 3.0
    assert d.record_s == pytest.approx(50.0, rel=1e-14)
    assert d.n_samples == 150_000
    assert d.nfft == 262_144 and d.n_zeros == 112_144
    assert d.smoothing_n == 22 and d.smoothing_count == 45
    assert d.achieved_accuracy == pytest.approx(0.19707, abs=1e-5)


def test_worked_case_power_of_two_needs_no_zeros() -> None:
    """fs = 1024 Hz, σ/m = 0.25, B_e = 2 Hz: T = 8 s, N = 8192 = 2^13, L = 0; 2n+1 = 16 → n = 8 (⌈7.5⌉)."""
    d = design_processing(400.0, 0.25, 2.0, fs_hz=1024.0)
    assert d.n_samples == 8192 and d.n_zeros == 0
    assert d.smoothing_n == 8 and d.smoothing_count == 17
    assert d.achieved_accuracy == pytest.approx(1 / math.sqrt(17), rel=1e-14)


def test_bandwidth_finer_than_a_bin_needs_no_smoothing() -> None:
    # σ/m = 1: T = 1/B_e, N+L > N so 2n+1 = B_e (N+L) Δt may stay <= 1
    d = design_processing(100.0, 1.0, 1.0, fs_hz=256.0)
    assert d.n_samples == 256 and d.n_zeros == 0 and d.smoothing_n == 0
    assert d.achieved_accuracy == 1.0


def test_reverse_accuracy_from_record() -> None:
    assert accuracy_from_record(100.0, 1.0) == pytest.approx(0.1, rel=1e-15)  # eq. 8.2-3
    assert accuracy_from_record(50.0, 0.5) == pytest.approx(0.2, rel=1e-15)
    assert accuracy_from_record(0.5, 1.0) == 1.0  # capped: fewer than one independent estimate


def test_reverse_accuracy_with_smoothing_and_zero_padding() -> None:
    assert accuracy_from_smoothing(62_500, 3_036, 52) == pytest.approx(0.0999322, abs=1e-7)
    assert accuracy_from_smoothing(1024, 0, 12) == pytest.approx(1 / 5, rel=1e-15)  # 25 bins
    assert accuracy_from_smoothing(1024, 1024, 12) == pytest.approx(1 / math.sqrt(12.5), rel=1e-15)
    assert accuracy_from_smoothing(1024, 0, 0) == 1.0


def test_reverse_accuracy_with_segment_averaging() -> None:
    # no overlap: σ/m = 1/sqrt(K), the segment equivalent of B_e·T = K
    assert accuracy_from_segments(100) == pytest.approx(0.1, rel=1e-15)
    # periodic Hanning, 50 % overlap: ρ(N/2) = Σ_{n<N/2} w_n w_{n+N/2} / Σ w_n² = (N/16)/(3N/8) = 1/6
    k = 100
    by_hand = math.sqrt((1 + 2 * (1 - 1 / k) * (1 / 6) ** 2) / k)
    ours = accuracy_from_segments(k, segment_samples=1024, overlap=0.5, window="hanning", periodic=True)
    assert ours == pytest.approx(by_hand, rel=1e-12)
    assert ours == pytest.approx(0.10271, abs=1e-5)
    # 75 % overlap adds the lags N/4 (ρ = 0.6592 …) and 3N/4
    assert accuracy_from_segments(k, segment_samples=1024, overlap=0.75, window="hanning") > ours


def test_accuracy_of_psd_matches_monte_carlo() -> None:
    rng = np.random.default_rng(99)
    x = rng.standard_normal(2**15)
    psd = psd_welch(x, 1.0, segment_samples=512, overlap=0.5)
    predicted = accuracy_of_psd(psd)
    scatter = np.std(psd.psd[1:-1] / 2.0)
    assert scatter == pytest.approx(predicted, rel=0.12)
    with pytest.raises(ValueError, match="average='median'"):
        accuracy_of_psd(psd_welch(x, 1.0, segment_samples=512, average="median"))
    with pytest.raises(ValueError, match="smoothed"):
        accuracy_of_psd(smooth_psd(psd, 2))


def test_next_power_of_two() -> None:
    assert [next_power_of_two(n) for n in (1, 2, 3, 8, 9, 62_500)] == [1, 2, 4, 8, 16, 65_536]
    with pytest.raises(ValueError, match="n=0"):
        next_power_of_two(0)


@pytest.mark.parametrize(
    ("args", "kwargs", "match"),
    [
        ((250.0, 0.1, 1.0), {"fs_hz": 500.0}, r"fs_hz=500\.0 must exceed 2·f_high_hz = 500 Hz"),
        ((250.0, 0.1, 1.0), {"sampling_margin": 2.0}, "sampling_margin=2.0"),
        ((0.0, 0.1, 1.0), {}, "f_high_hz=0.0"),
        ((250.0, 0.0, 1.0), {}, "accuracy=0.0"),
        ((250.0, 1.5, 1.0), {}, "accuracy=1.5"),
        ((250.0, 0.1, -1.0), {}, "effective_bandwidth_hz=-1.0"),
        ((250.0, 0.1, 400.0), {}, "effective_bandwidth_hz=400.0 must be below fs/2"),
        ((float("nan"), 0.1, 1.0), {}, "f_high_hz=nan"),
    ],
)
def test_design_rejects_bad_parameters(args: tuple, kwargs: dict, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        design_processing(*args, **kwargs)


def test_reverse_functions_reject_bad_parameters() -> None:
    with pytest.raises(ValueError, match="record_s=0"):
        accuracy_from_record(0, 1.0)
    with pytest.raises(ValueError, match="n_zeros=-1"):
        accuracy_from_smoothing(10, -1, 0)
    with pytest.raises(ValueError, match="n_segments=0"):
        accuracy_from_segments(0)
    with pytest.raises(ValueError, match=r"overlap=1\.0"):
        accuracy_from_segments(4, overlap=1.0)
    with pytest.raises(ValueError, match="segment_samples must be given"):
        accuracy_from_segments(4, overlap=0.5)


def test_a_design_beyond_2_to_the_53_samples_is_a_value_error_not_a_division_by_zero() -> None:
    """Issue #15 (fuzzing): accuracy 1e-200 made (σ/m)² zero and the record 1/0 (a 500)."""
    with pytest.raises(ValueError, match=r"effective_bandwidth_hz=1.0 with accuracy=1e-200 needs a record"):
        design_processing(100.0, 1e-200, 1.0)
    with pytest.raises(ValueError, match=r"more than 9.01e\+15 samples"):
        design_processing(100.0, 1e-3, 1e-10)


def test_a_sampling_margin_that_is_not_finite_is_a_value_error() -> None:
    """Issue #15 (fuzzing): f_high_hz=5e-324 with fs_hz=1 gave fs/f_h = inf (null in the answer)."""
    with pytest.raises(ValueError, match="fs/f_h is not finite"):
        design_processing(5e-324, 0.1, 0.1, fs_hz=1.0)
