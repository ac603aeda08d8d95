"""Statistics of table 6.3.4-1 (dmhub.science.stats)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.stats import norm

from dmhub.science.stats import detect_spikes, moving_statistics, time_statistics

# --------------------------------------------------------------------------------------- known answers


def test_hand_computed_small_array() -> None:
    # x = 1 2 3 4 10: mean 4, deviations -3 -2 -1 0 6, Σdev² = 50, Σx² = 130
    r = time_statistics(np.array([1.0, 2.0, 3.0, 4.0, 10.0]), 1.0)
    assert r.mean == 4.0
    assert r.sigma_set == pytest.approx(math.sqrt(50 / 4), rel=1e-15)
    assert r.sigma_time == pytest.approx(math.sqrt(50 / 5), rel=1e-15)
    assert r.three_sigma == pytest.approx(3 * math.sqrt(10), rel=1e-15)
    assert r.rms == pytest.approx(math.sqrt(130 / 5), rel=1e-15)
    assert r.zero_to_peak == 4.5
    assert r.peak_to_peak == 9.0
    # sorted |dev| = 0 1 2 3 6; k = ceil(0.997·5) = 5 → 6
    assert r.time_rate_value == 6.0
    assert r.n_samples == 5 and r.spikes is None
    assert time_statistics(np.array([1.0, 2.0, 3.0, 4.0, 10.0]), 1.0, sigma_form="set").three_sigma == (
        pytest.approx(3 * math.sqrt(12.5), rel=1e-15)
    )
    # k = ceil(0.6·5) = 3 → 2 ; k = ceil(0.61·5) = 4 → 3
    assert time_statistics(np.array([1.0, 2, 3, 4, 10]), 1.0, time_rate_fraction=0.6).time_rate_value == 2.0
    assert time_statistics(np.array([1.0, 2, 3, 4, 10]), 1.0, time_rate_fraction=0.61).time_rate_value == 3.0


def test_time_rate_value_is_the_exact_order_statistic() -> None:
    # ±1 … ±500: mean 0, every |dev| twice; k = 997 → d_(997) = 499
    a = np.arange(1.0, 501.0)
    x = np.concatenate([a, -a])
    r = time_statistics(x, 1000.0)
    assert r.mean == 0.0
    assert r.time_rate_value == 499.0
    d = np.abs(x)
    assert np.count_nonzero(d <= r.time_rate_value) >= 0.997 * x.size  # the definition holds …
    assert np.count_nonzero(d <= 498.0) < 0.997 * x.size  # … and no smaller value satisfies it
    assert r.time_rate_value == np.quantile(d, 0.997, method="inverted_cdf")


def test_sine() -> None:
    fs, f, amplitude = 1000.0, 12.5, 2.5  # 80 samples per period: the samples hit ±A
    t = np.arange(8000) / fs
    x = amplitude * np.sin(2 * np.pi * f * t) + 0.75
    r = time_statistics(x, fs)
    assert r.mean == pytest.approx(0.75, abs=1e-12)
    assert r.sigma_time == pytest.approx(amplitude / math.sqrt(2), rel=1e-12)
    assert r.zero_to_peak == pytest.approx(amplitude, rel=1e-12)
    assert r.peak_to_peak == pytest.approx(2 * amplitude, rel=1e-12)
    assert r.time_rate_value == pytest.approx(amplitude, rel=1e-3)
    ac = time_statistics(x - 0.75, fs)
    assert ac.rms == pytest.approx(amplitude / math.sqrt(2), rel=1e-12)
    assert r.rms == pytest.approx(math.sqrt(amplitude**2 / 2 + 0.75**2), rel=1e-12)


def test_gaussian_time_rate_value_is_three_sigma() -> None:
    rng = np.random.default_rng(11)
    n, sigma = 200_000, 1.7
    x = rng.normal(0.3, sigma, size=(2, n))
    r = time_statistics(x, 3000.0)
    # quantile of |Z| at 0.997 and its standard error sqrt(p(1-p)/N) / f_|Z|(q)
    q = norm.ppf(0.5 + 0.997 / 2)
    standard_error = math.sqrt(0.997 * 0.003 / n) / (2 * norm.pdf(q))
    assert np.all(np.abs(r.time_rate_value / r.sigma_time - q) < 4 * standard_error)
    assert np.all(np.abs(r.time_rate_value / r.three_sigma - 1) < 0.02)
    assert np.allclose(r.sigma_time, sigma, rtol=0.01)
    assert np.allclose(r.sigma_set / r.sigma_time, math.sqrt(n / (n - 1)), rtol=1e-12)


def test_channels_are_independent() -> None:
    rng = np.random.default_rng(3)
    x = rng.standard_normal((2, 3, 500)) * np.arange(1, 7).reshape(2, 3, 1)
    r = time_statistics(x, 100.0)
    assert r.rms.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            single = time_statistics(x[i, j], 100.0)
            assert r.rms[i, j] == single.rms
            assert r.time_rate_value[i, j] == single.time_rate_value
            assert r.peak_to_peak[i, j] == single.peak_to_peak


# ---------------------------------------------------------------------------------------- spikes


def _sine_with_spikes() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(5)
    fs = 1000.0
    t = np.arange(5000) / fs
    clean = np.sin(2 * np.pi * 5.0 * t) + 0.01 * rng.standard_normal(t.size)
    spikes_at = np.array([123, 1500, 1501, 3333, 4990])
    x = clean.copy()
    x[spikes_at] += np.array([20.0, -15.0, -14.0, 30.0, 12.0])
    return clean, x, spikes_at


def test_hampel_removes_injected_spikes_and_records_them() -> None:
    clean, x, spikes_at = _sine_with_spikes()
    r = time_statistics(x, 1000.0, spike_method="hampel", spike_window_s=0.021, spike_threshold_sigma=5.0)
    s = r.spikes
    assert s is not None
    assert (s.method, s.half_window_samples, s.threshold_sigma, s.scope) == ("hampel", 10, 5.0, "peaks")
    assert s.window_s == pytest.approx(0.021)
    assert s.n_excluded == spikes_at.size
    assert np.array_equal(s.excluded_indices(), spikes_at)
    assert np.allclose(s.excluded_times_s(1000.0), spikes_at / 1000.0)
    keep = np.ones(x.size, dtype=bool)
    keep[spikes_at] = False
    # 0-p and p-p without the spikes; the other statistics still over all samples (scope "peaks")
    assert r.peak_to_peak == np.ptp(x[keep])
    assert r.peak_to_peak == pytest.approx(np.ptp(clean), abs=0.02)
    assert r.n_samples_peaks == x.size - spikes_at.size
    assert r.rms == time_statistics(x, 1000.0).rms
    without = time_statistics(x, 1000.0)
    assert without.peak_to_peak > 40.0


def test_spike_scope_all_and_global_mad() -> None:
    _clean, x, spikes_at = _sine_with_spikes()
    r = time_statistics(x, 1000.0, spike_method="mad", spike_threshold_sigma=5.0, spike_scope="all")
    assert r.spikes is not None and r.spikes.method == "mad" and r.spikes.half_window_samples is None
    assert np.array_equal(r.spikes.excluded_indices(), spikes_at)
    keep = np.ones(x.size, dtype=bool)
    keep[spikes_at] = False
    ref = time_statistics(x[keep], 1000.0)
    assert r.n_samples == keep.sum()
    assert r.mean == pytest.approx(ref.mean, rel=1e-12, abs=1e-15)
    assert r.sigma_time == pytest.approx(ref.sigma_time, rel=1e-12)
    assert r.sigma_set == pytest.approx(ref.sigma_set, rel=1e-12)
    assert r.rms == pytest.approx(ref.rms, rel=1e-12)
    assert r.time_rate_value == ref.time_rate_value
    assert r.peak_to_peak == ref.peak_to_peak


def test_hampel_per_channel_and_ends() -> None:
    clean, x, spikes_at = _sine_with_spikes()
    both = np.stack([x, clean])
    s = detect_spikes(both, 1000.0, method="hampel", window_s=0.021)
    assert s.excluded.shape == both.shape
    assert list(s.n_excluded) == [spikes_at.size, 0]
    # a spike in the truncated window at the very first sample is found too
    y = clean.copy()
    y[0] += 25.0
    assert np.array_equal(detect_spikes(y, 1000.0, method="hampel", window_s=0.021).excluded_indices(), [0])


# ------------------------------------------------------------------------------------- moving windows


def test_moving_statistics_match_per_window_computation() -> None:
    rng = np.random.default_rng(8)
    fs = 200.0
    x = rng.standard_normal((2, 1000)) + np.linspace(0, 5, 1000)
    m = moving_statistics(x, fs, window_s=0.5, step_s=0.2)
    assert (m.window_samples, m.step_samples) == (100, 40)
    n_windows = (1000 - 100) // 40 + 1
    assert m.rms.shape == (2, n_windows)
    assert np.allclose(m.time_s, (np.arange(n_windows) * 40 + 49.5) / fs)
    for j in range(n_windows):
        ref = time_statistics(x[:, j * 40 : j * 40 + 100], fs)
        for name in ("mean", "sigma_set", "sigma_time", "rms", "time_rate_value", "zero_to_peak"):
            assert np.allclose(getattr(m, name)[:, j], getattr(ref, name), rtol=1e-12, atol=1e-14), name


def test_moving_statistics_with_spikes_and_large_offset() -> None:
    _clean, x, spikes_at = _sine_with_spikes()
    offset = 1.0e8  # a σ of ~0.7 on a 1e8 mean: running sums of x² would lose most digits
    y = x + offset
    m = moving_statistics(y, 1000.0, window_s=1.0, step_s=0.5, spike_method="hampel", spike_window_s=0.021)
    assert m.spikes is not None and m.spikes.n_excluded == spikes_at.size
    for j, start in enumerate(range(0, 4001, 500)):
        window = y[start : start + 1000]
        keep = m.spikes.excluded[start : start + 1000]
        assert m.sigma_time[j] == pytest.approx(np.std(window - offset), rel=1e-7)
        assert m.peak_to_peak[j] == pytest.approx(np.ptp(window[~keep]), rel=1e-12)
        assert m.n_samples_peaks[j] == 1000 - keep.sum()
    default_step = moving_statistics(y, 1000.0, window_s=1.0)
    assert default_step.step_samples == 500


# -------------------------------------------------------------------------------------------- properties


@settings(max_examples=50, deadline=None)
@given(
    x=arrays(
        np.float64,
        st.integers(2, 300),
        elements=st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False),
    ),
    p=st.floats(0.01, 1.0),
)
def test_statistics_invariants(x: np.ndarray, p: float) -> None:
    r = time_statistics(x, 10.0, time_rate_fraction=p)
    n = x.size
    scale = max(1.0, float(np.max(np.abs(x))))
    assert r.peak_to_peak == pytest.approx(2 * r.zero_to_peak, rel=1e-15)
    assert r.rms**2 == pytest.approx(r.mean**2 + r.sigma_time**2, rel=1e-9, abs=1e-9 * scale**2)
    assert r.sigma_set**2 == pytest.approx(r.sigma_time**2 * n / (n - 1), rel=1e-12, abs=1e-300)
    d = np.abs(x - r.mean)
    assert np.count_nonzero(d <= r.time_rate_value) >= p * n * (1 - 1e-12)
    assert r.time_rate_value <= d.max()
    assert r.time_rate_value <= r.peak_to_peak + 1e-9 * scale


# ------------------------------------------------------------------------------------------ bad inputs


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"fs": 0.0}, "fs"),
        ({"fs": math.nan}, "fs"),
        ({"sigma_form": "population"}, "sigma_form"),
        ({"time_rate_fraction": 0.0}, "time_rate_fraction"),
        ({"time_rate_fraction": 1.5}, "time_rate_fraction"),
        ({"spike_method": "zscore"}, "spike_method"),
        ({"spike_method": "hampel"}, "spike_window_s"),
        ({"spike_method": "hampel", "spike_window_s": 0.001}, "spike_window_s"),
        ({"spike_method": "mad", "spike_threshold_sigma": -1.0}, "spike_threshold_sigma"),
        ({"spike_method": "mad", "spike_scope": "some"}, "spike_scope"),
    ],
)
def test_time_statistics_rejects_bad_parameters(kwargs: dict[str, object], name: str) -> None:
    args: dict[str, object] = {"fs": 1000.0}
    args.update(kwargs)
    fs = args.pop("fs")
    with pytest.raises(ValueError, match=name):
        time_statistics(np.ones(100), fs, **args)  # type: ignore[arg-type]


def test_rejects_bad_arrays_and_windows() -> None:
    with pytest.raises(ValueError, match="x"):
        time_statistics(np.array(3.0), 1.0)
    with pytest.raises(ValueError, match="NaN"):
        time_statistics(np.array([1.0, math.nan]), 1.0)
    with pytest.raises(ValueError, match="window_s"):
        moving_statistics(np.ones(100), 100.0, window_s=2.0)
    with pytest.raises(ValueError, match="window_s"):
        moving_statistics(np.ones(100), 100.0, window_s=0.001)
    with pytest.raises(ValueError, match="step_s"):
        moving_statistics(np.ones(100), 100.0, window_s=0.5, step_s=0.0001)
    with pytest.raises(ValueError, match="method"):
        detect_spikes(np.ones(10), 1.0, method="hampel2")  # type: ignore[arg-type]
