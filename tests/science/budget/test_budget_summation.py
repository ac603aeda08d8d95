"""``dmhub.science.budget.summation``: line rules against brute force over phases, RSS of independent
sources against simulated noise and the PSD sum, the seeded time-domain sum (DOMAIN.md §9)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.budget import (
    combine_lines,
    cumulative_rms,
    linear_sum,
    rss,
    time_domain_sum,
)

amplitude_lists = st.lists(st.floats(0.0, 10.0), min_size=1, max_size=5)


@settings(max_examples=40, deadline=None)
@given(amps=amplitude_lists, seed=st.integers(0, 2**32 - 1))
def test_coherent_worst_is_the_phase_aligned_maximum(amps: list[float], seed: int) -> None:
    """Σ|A| is the largest |Σ A_i e^{iφ_i}| over all relative phases (reached when aligned) and is never
    exceeded by random phases; the stated phases of the inputs do not matter."""
    a = np.array(amps)
    rng = np.random.default_rng(seed)
    complex_a = a * np.exp(1j * rng.uniform(0, 2 * np.pi, a.size))
    worst = combine_lines([complex_a], "coherent_worst")[0]
    assert worst == pytest.approx(a.sum(), rel=1e-12, abs=1e-300)
    phases = rng.uniform(0, 2 * np.pi, size=(2000, a.size))
    sums = np.abs(np.sum(a * np.exp(1j * phases), axis=1))
    assert np.all(sums <= worst * (1 + 1e-12) + 1e-300)
    assert np.abs(np.sum(a)) == pytest.approx(worst, rel=1e-12, abs=1e-300)  # all phases equal


def test_power_rule_is_the_mean_power_over_random_phases() -> None:
    """E|Σ A_i e^{iφ_i}|² = Σ A_i² for independent uniform phases: the power rule √Σ|A|² (Monte Carlo,
    200 000 draws, 4σ of the estimator)."""
    a = np.array([1.0, 0.5, 2.0, 0.25])
    rng = np.random.default_rng(7)
    draws = np.abs(np.sum(a * np.exp(1j * rng.uniform(0, 2 * np.pi, (200_000, a.size))), axis=1)) ** 2
    power = combine_lines([a], "power")[0]
    sigma = draws.std() / np.sqrt(draws.size)
    assert abs(draws.mean() - power**2) < 4 * sigma
    assert power == pytest.approx(np.sqrt(np.sum(a**2)), rel=1e-12)


def test_groups_keep_their_trailing_axes() -> None:
    groups = [np.array([[1.0, 2.0], [3.0, -4.0]]), np.array([[3.0j, 4.0]])]
    np.testing.assert_allclose(combine_lines(groups, "coherent_worst"), [[4.0, 6.0], [3.0, 4.0]])
    np.testing.assert_allclose(combine_lines(groups, "power"), [[np.sqrt(10.0), np.sqrt(20.0)], [3.0, 4.0]])
    with pytest.raises(ValueError, match="rule"):
        combine_lines(groups, "max")
    with pytest.raises(ValueError, match="empty"):
        combine_lines([], "power")
    with pytest.raises(ValueError, match="trailing shapes"):
        combine_lines([np.ones((1, 2)), np.ones((1, 3))], "power")


def test_rss_of_independent_noise_sources() -> None:
    """Three independent Gaussian sources of σ = 1, 2, 3: the sum's standard deviation is √14 within
    the estimator's tolerance (4σ for 10⁶ samples: 4/√(2·10⁶) relative)."""
    rng = np.random.default_rng(11)
    sig = np.array([1.0, 2.0, 3.0])
    x = rng.normal(size=(3, 1_000_000)) * sig[:, None]
    total = x.sum(axis=0).std()
    assert total == pytest.approx(rss(sig), rel=4 / np.sqrt(2e6))
    assert float(rss(sig)) == pytest.approx(np.sqrt(14.0), rel=1e-15)
    assert float(linear_sum(sig)) == 6.0


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 6))
def test_rss_of_cumulative_rms_equals_the_rms_of_the_summed_psd(seed: int, n: int) -> None:
    """Independent sources: S_total = Σ S_i, so RMS_total = RSS of the sources' RMS (per output)."""
    rng = np.random.default_rng(seed)
    f = np.linspace(1.0, 100.0, 64)
    S = rng.uniform(0.0, 1.0, size=(n, f.size, 2))
    each = np.stack([cumulative_rms(f, s)[-1] for s in S])
    np.testing.assert_allclose(rss(each), cumulative_rms(f, S.sum(axis=0))[-1], rtol=1e-12)


def test_rss_and_linear_sum_refuse_nothing() -> None:
    with pytest.raises(ValueError, match="at least one"):
        rss([])
    with pytest.raises(ValueError, match="at least one"):
        linear_sum(np.zeros((0, 3)))


# ---------------------------------------------------------------------------------------------------
# time-domain summation


def test_time_domain_sum_rms_of_distinct_resolved_lines_is_exact() -> None:
    """Lines of distinct frequencies with whole periods in the record are orthogonal: mean square
    Σ A²/2 to rounding, whatever the phases."""
    f = np.array([1.0, 2.5, 7.0, 30.0])
    A = np.array([1.0, 0.3, 2.0, 0.1])
    x = time_domain_sum(f, A, duration_s=10.0, fs=1000.0, seed=3)
    assert x.shape == (10_000,)
    assert np.sqrt(np.mean(x**2)) == pytest.approx(np.sqrt(np.sum(A**2) / 2), rel=1e-12)


def test_time_domain_sum_rms_of_coincident_lines_is_statistical() -> None:
    """Four wheels at one speed (one frequency): the mean square is |Σ A e^{iφ}|²/2, random; its mean
    over 400 seeds is Σ A²/2 within 4σ of the estimator (σ from the draws)."""
    f = np.full(4, 5.0)
    A = np.array([1.0, 1.0, 0.8, 1.2])
    ms = np.array([np.mean(time_domain_sum(f, A, duration_s=1.0, fs=200.0, seed=s) ** 2) for s in range(400)])
    assert abs(ms.mean() - np.sum(A**2) / 2) < 4 * ms.std() / np.sqrt(ms.size)
    assert ms.max() <= np.sum(A) ** 2 / 2 * (1 + 1e-12)  # never above the coherent worst case


def test_time_domain_sum_is_reproducible_by_seed() -> None:
    f, A = [3.0, 4.0], [1.0, 2.0]
    a = time_domain_sum(f, A, 2.0, 100.0, seed=42)
    np.testing.assert_array_equal(a, time_domain_sum(f, A, 2.0, 100.0, seed=42))
    assert not np.array_equal(a, time_domain_sum(f, A, 2.0, 100.0, seed=43))


def test_time_domain_sum_keeps_a_line_s_phase_between_outputs() -> None:
    """One line seen at two outputs with amplitudes 1 and 2∠90°: one random phase for the line, so the
    second output is twice the first delayed by a quarter period."""
    x = time_domain_sum([2.0], np.array([[1.0, 2.0j]]), duration_s=1.0, fs=400.0, seed=5)
    assert x.shape == (2, 400)
    t = np.arange(400) / 400.0
    phi = np.angle(np.sum(x[0] * np.exp(-1j * 2 * np.pi * 2.0 * t)) * 1j)  # x0 = sin(ωt + φ)
    np.testing.assert_allclose(x[0], np.sin(2 * np.pi * 2.0 * t + phi), atol=1e-12)
    np.testing.assert_allclose(x[1], 2 * np.sin(2 * np.pi * 2.0 * t + phi + np.pi / 2), atol=1e-12)


def test_time_domain_sum_refuses_bad_input() -> None:
    with pytest.raises(ValueError, match="amplitudes must have shape"):
        time_domain_sum([1.0, 2.0], [1.0], 1.0, 10.0, 0)
    with pytest.raises(ValueError, match="fs"):
        time_domain_sum([1.0], [1.0], 1.0, 0.0, 0)
    with pytest.raises(ValueError, match="seed"):
        time_domain_sum([1.0], [1.0], 1.0, 10.0, -1)
    with pytest.raises(ValueError, match="no sample"):
        time_domain_sum([1.0], [1.0], 0.01, 10.0, 0)
    with pytest.raises(ValueError, match="exceeds"):
        time_domain_sum(np.ones(1000), np.ones(1000), 1e4, 1e3, 0)
