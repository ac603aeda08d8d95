"""``dmhub.science.budget.metrics``: the window weights' limits and closed forms, and each windowed
metric of a pure sine against the same metric computed by brute force on the simulated signal
(DOMAIN.md §9; Lucke, Sirlin and San Martin 1992)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.budget import (
    cumulative_rms,
    jitter_weight,
    metric_rms,
    stability_weight,
    windowed_mean_weight,
    windowed_stability_weight,
)

FS = 2000.0  # Hz, the brute-force sampling
DURATION = 40.0  # s
TOL = 2e-4  # relative; measured ≤ 6e-5: windows of n = T·fs samples (discretisation), whole periods


def _sliding_mean(x: np.ndarray, n: int) -> np.ndarray:
    """The mean of every window of n consecutive samples (len(x) − n + 1 windows)."""
    c = np.concatenate([[0.0], np.cumsum(x)])
    return (c[n:] - c[:-n]) / n


def _mean_over_whole_periods(y: np.ndarray, f0: float) -> float:
    """The mean of ``y`` (a periodic function of a sine of f0) over the largest whole number of periods
    it holds (the average over a non-integer number of periods would be off by ~1/(2π f0 · duration))."""
    n = round(np.floor(y.size * f0 / FS) * FS / f0)
    return float(np.mean(y[:n]))


def _sine(f0: float, amp: float, phase: float = 0.4) -> np.ndarray:
    t = np.arange(round(DURATION * FS)) / FS
    return amp * np.sin(2 * np.pi * f0 * t + phase)


# ---------------------------------------------------------------------------------------------------
# limits and closed forms


def test_weights_at_zero_frequency() -> None:
    f = np.array([0.0, 1e-9])
    np.testing.assert_allclose(windowed_mean_weight(f, 0.5), [1.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(jitter_weight(f, 0.5), [0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(stability_weight(f, 0.5), [0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(windowed_stability_weight(f, 0.5, 0.1), [0.0, 0.0], atol=1e-15)


@settings(max_examples=40, deadline=None)
@given(T=st.floats(1e-3, 1e3), u=st.floats(1e-4, 1e-2))
def test_low_frequency_expansions(T: float, u: float) -> None:
    """x = πfT → 0: sinc² ≈ 1 − x²/3, 1 − sinc² ≈ x²/3, 4 sin² x ≈ 4x²."""
    f = np.array([u / T])
    x = np.pi * u
    assert jitter_weight(f, T)[0] == pytest.approx(x**2 / 3, rel=1e-3)
    assert windowed_mean_weight(f, T)[0] == pytest.approx(1 - x**2 / 3, rel=1e-6)
    assert stability_weight(f, T)[0] == pytest.approx(4 * x**2, rel=1e-3)


def test_high_frequency_limits() -> None:
    """f → ∞: sinc² ≤ 1/x² → 0, jitter → 1, windowed stability → 0, stability averages to 2."""
    T = 0.2
    f = np.linspace(1e4, 1e4 + 50.0, 100001)
    x = np.pi * f * T
    assert np.all(windowed_mean_weight(f, T) <= 1.0 / x**2 + 1e-15)
    assert np.max(windowed_mean_weight(f, T)) < 1e-6
    assert np.min(jitter_weight(f, T)) > 1.0 - 1e-6
    assert np.max(windowed_stability_weight(f, T, 0.05)) < 4e-6
    assert np.mean(stability_weight(f, T)) == pytest.approx(2.0, rel=1e-3)


@settings(max_examples=40, deadline=None)
@given(f=st.floats(0.0, 1e3), T=st.floats(1e-3, 10.0), Td=st.floats(1e-3, 10.0))
def test_weights_relations(f: float, T: float, Td: float) -> None:
    """Mean + jitter = 1 (the variance splits into the window mean and the spread within it); all
    weights lie in their ranges; the windowed stability is the product."""
    fa = np.array([f])
    assert windowed_mean_weight(fa, T)[0] + jitter_weight(fa, T)[0] == pytest.approx(1.0, abs=1e-12)
    assert 0.0 <= windowed_mean_weight(fa, T)[0] <= 1.0
    assert 0.0 <= stability_weight(fa, T)[0] <= 4.0
    assert windowed_stability_weight(fa, T, Td)[0] == pytest.approx(
        stability_weight(fa, T)[0] * windowed_mean_weight(fa, Td)[0], rel=1e-12, abs=1e-300
    )


def test_white_noise_window_mean_closed_form() -> None:
    """∫₀^∞ sinc²(πfT) df = 1/(2T): the windowed mean of white noise S0 has mean square S0/(2T) (the
    tail above F, ≤ S0/(2π²T²F), bounds the error)."""
    S0, T, Fmax = 3e-4, 0.5, 2000.0
    f = np.linspace(0.0, Fmax, 400001)
    got = metric_rms(f, np.full(f.size, S0), lambda q: windowed_mean_weight(q, T)) ** 2
    assert got == pytest.approx(S0 / (2 * T), rel=2 * S0 / (2 * np.pi**2 * T**2 * Fmax) / (S0 / (2 * T)))
    assert got <= S0 / (2 * T)


# ---------------------------------------------------------------------------------------------------
# a pure sine: metric_rms against the brute-force windowed metric of the simulated signal
# (tolerance TOL; the windows are n = T·fs samples at fs = 2 kHz, the record 40 s, averaged over whole periods)


@pytest.mark.parametrize("f0", [0.7, 3.0, 11.3, 47.0])
def test_jitter_of_a_sine_equals_the_mean_within_window_spread(f0: float) -> None:
    """Jitter over T_j: the standard deviation within every window of length T_j (mean removed, 1/n),
    its mean square averaged over all window positions."""
    A, Tj = 2e-6, 0.25
    x = _sine(f0, A)
    n = round(Tj * FS)
    within = _sliding_mean(x * x, n) - _sliding_mean(x, n) ** 2
    brute = np.sqrt(_mean_over_whole_periods(within, f0))
    assert metric_rms(None, None, lambda f: jitter_weight(f, Tj), [f0], [A]) == pytest.approx(brute, rel=TOL)


@pytest.mark.parametrize("f0", [0.7, 3.0, 11.3])
def test_windowed_mean_of_a_sine(f0: float) -> None:
    A, Td = 1.5, 0.3
    x = _sine(f0, A)
    brute = np.sqrt(_mean_over_whole_periods(_sliding_mean(x, round(Td * FS)) ** 2, f0))
    got = metric_rms(None, None, lambda f: windowed_mean_weight(f, Td), [f0], [A])
    assert got == pytest.approx(brute, rel=TOL)


@pytest.mark.parametrize("f0", [0.7, 3.0, 11.3])
def test_stability_of_a_sine(f0: float) -> None:
    """Stability over T_s: the RMS of x(t + T_s) − x(t)."""
    A, Ts = 1.0, 0.12
    x = _sine(f0, A)
    n = round(Ts * FS)
    brute = np.sqrt(_mean_over_whole_periods((x[n:] - x[:-n]) ** 2, f0))
    got = metric_rms(None, None, lambda f: stability_weight(f, Ts), [f0], [A])
    assert got == pytest.approx(brute, rel=TOL)


@pytest.mark.parametrize("f0", [0.7, 3.0, 11.3])
def test_windowed_stability_of_a_sine(f0: float) -> None:
    """Windowed stability: the RMS of the change over T_s of the mean over T_d."""
    A, Ts, Td = 1.0, 0.4, 0.1
    m = _sliding_mean(_sine(f0, A), round(Td * FS))
    n = round(Ts * FS)
    brute = np.sqrt(_mean_over_whole_periods((m[n:] - m[:-n]) ** 2, f0))
    got = metric_rms(None, None, lambda f: windowed_stability_weight(f, Ts, Td), [f0], [A])
    assert got == pytest.approx(brute, rel=TOL)


def test_a_narrow_psd_band_acts_like_the_line() -> None:
    """A PSD of power A²/2 spread over ±0.05 Hz around f0 gives the jitter of the line at f0 (1e-3)."""
    A, f0, Tj = 1e-6, 5.0, 0.25
    f = np.linspace(f0 - 0.05, f0 + 0.05, 2001)
    S = np.full(f.size, A**2 / 2 / 0.1)
    line = metric_rms(None, None, lambda q: jitter_weight(q, Tj), [f0], [A])
    band = metric_rms(f, S, lambda q: jitter_weight(q, Tj))
    assert band == pytest.approx(line, rel=1e-3)
    both = metric_rms(f, S, lambda q: jitter_weight(q, Tj), [f0], [A])
    assert both == pytest.approx(np.hypot(band, line), rel=1e-12)


# ---------------------------------------------------------------------------------------------------
# cumulative RMS


def test_cumulative_rms_of_a_flat_psd() -> None:
    """S0 flat from f[0]: √(S0·(f − f[0])) exactly (the trapezoid rule is exact on a constant)."""
    f = np.geomspace(1.0, 500.0, 300)
    out = cumulative_rms(f, np.full(f.size, 4e-3))
    np.testing.assert_allclose(out, np.sqrt(4e-3 * (f - f[0])), rtol=1e-12, atol=1e-15)


def test_cumulative_rms_of_a_linear_psd_and_several_channels() -> None:
    """S = a·f: √(a (f² − f0²)/2) (exact for the trapezoid rule on a linear integrand), per channel."""
    f = np.linspace(2.0, 100.0, 50)
    S = np.stack([0.5 * f, 2.0 * f], axis=1)
    out = cumulative_rms(f, S)
    np.testing.assert_allclose(out[:, 0], np.sqrt(0.5 * (f**2 - 4.0) / 2), rtol=1e-12)
    np.testing.assert_allclose(out[:, 1], 2.0 * out[:, 0], rtol=1e-12)
    assert np.all(np.diff(out, axis=0) >= 0.0)


def test_bad_inputs_are_refused() -> None:
    f = np.linspace(0.0, 10.0, 11)
    with pytest.raises(ValueError, match=">= 0"):
        cumulative_rms(f, -np.ones(11))
    with pytest.raises(ValueError, match="first axis"):
        cumulative_rms(f, np.ones(10))
    with pytest.raises(ValueError, match="strictly increasing"):
        cumulative_rms(f[::-1], np.ones(11))
    with pytest.raises(ValueError, match="T_j"):
        jitter_weight(f, 0.0)
    with pytest.raises(ValueError, match="both f and S"):
        metric_rms(f, None, lambda q: jitter_weight(q, 1.0))
    with pytest.raises(ValueError, match="line_amp0p has 2"):
        metric_rms(None, None, lambda q: jitter_weight(q, 1.0), [1.0], [1.0, 2.0])


def test_a_weight_of_the_wrong_shape_is_refused() -> None:
    f = np.linspace(0.0, 10.0, 11)
    with pytest.raises(ValueError, match="one weight per frequency"):
        metric_rms(f, np.ones(11), lambda q: np.ones(3))
    with pytest.raises(ValueError, match="one weight per line"):
        metric_rms(None, None, lambda q: np.ones(3), [1.0], [1.0])
