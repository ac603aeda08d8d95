"""Wheel harmonic model with structural modes (manual §10.1, App. V; issue #20 item 1).

Synthetic campaigns with known truth: A_ik = C_i·Ω_k²·|G(h_iΩ_k)|·(1 + ε_ik), ε seeded Gaussian
(2 % rms — the scatter of a band-power line amplitude from ~1000 averaged bins, relative std
1/sqrt(2·n_avg·bins)). The acceptance tolerances are those of the issue (C_i 3 %, f_n 2 %, ζ 25 %); a
Monte-Carlo over 20 seeds of these campaigns (docs/science/wheelmodes.md) gives for the C_i a spread
of 0.6–1.6 % (1σ), f_n 0.15–0.3 %, ζ 3–14 %, so each tolerance is ≥ 2σ of the estimator.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmhub.science.dynamics.wheel_modes import (
    ModeStart,
    fit_harmonics_with_modes,
    mode_gain,
    natural_frequency_hz,
)

RPM = 2.0 * math.pi / 60.0
H = np.array([1.0, 2.0, 4.7])  # imbalance, 2N, a bearing tone
C_TRUE = np.array([5e-6, 3e-7, 8e-8])  # kg m


def _campaign(
    speeds_rpm: np.ndarray,
    modes: list[tuple[str, float, float, float | None]],
    *,
    seed: int,
    noise: float = 0.02,
    h: np.ndarray = H,
    c: np.ndarray = C_TRUE,
) -> tuple[np.ndarray, np.ndarray]:
    speed = np.asarray(speeds_rpm, dtype=float) * RPM
    f = np.outer(h, speed) / (2.0 * math.pi)
    gain = np.ones(f.shape)
    for kind, fn, zeta, rho in modes:
        gain *= mode_gain(kind, fn, zeta, rho, f, speed[np.newaxis, :])
    rng = np.random.default_rng(seed)
    return speed, c[:, np.newaxis] * speed**2 * gain * (1.0 + noise * rng.standard_normal(f.shape))


@pytest.mark.parametrize(
    ("f_n", "zeta", "n_speeds", "seed", "crossing"),
    [
        (150.0, 0.03, 12, 1, "4.7N crosses at 1915 rpm; 2N on the flank up to r = 0.89"),
        (100.0, 0.10, 12, 2, "2N crosses at 3000 rpm, 4.7N at 1277 rpm, 1N at r = 0.67"),
        (250.0, 0.05, 16, 3, "only 4.7N crosses (3190 rpm)"),
        (150.0, 0.01, 30, 4, "lightly damped: 30 speeds so that points sit inside the ±1 % peak"),
        (60.0, 0.05, 20, 5, "1N (the imbalance) crosses at 3600 rpm"),
    ],
)
def test_fixed_mode_is_detected_and_fitted_jointly(
    f_n: float, zeta: float, n_speeds: int, seed: int, crossing: str
) -> None:
    speed, amp = _campaign(np.linspace(1000.0, 4000.0, n_speeds), [("fixed", f_n, zeta, None)], seed=seed)
    fit = fit_harmonics_with_modes(speed, H, amp)
    assert len(fit.modes) == 1, crossing
    mode = fit.modes[0]
    assert mode.kind == "fixed" and mode.detected
    assert mode.freq_hz == pytest.approx(f_n, rel=0.02), crossing
    assert mode.damping_ratio == pytest.approx(zeta, rel=0.25), crossing
    for harmonic, c in zip(fit.harmonics, C_TRUE, strict=True):
        assert harmonic.coefficient == pytest.approx(c, rel=0.03), (harmonic.h, crossing)
        assert not harmonic.flagged, harmonic.flag_reason
        # the reported standard uncertainty explains the error (4σ: 3 harmonics × 5 cases)
        assert abs(harmonic.coefficient - c) < 4.0 * harmonic.coefficient_standard_uncertainty + 1e-3 * c
    assert abs(mode.freq_hz - f_n) < 4.0 * mode.freq_standard_uncertainty_hz
    assert fit.reduced_chi_square == pytest.approx(1.0, abs=0.5)  # weights are the noise actually seen


def test_classic_fit_without_the_mode_is_biased_on_the_same_campaign() -> None:
    """The finding of issue #20: the Ω² fit is far off even for crossings far from the mode."""
    speed, amp = _campaign(np.linspace(1000.0, 4000.0, 12), [("fixed", 150.0, 0.03, None)], seed=1)
    plain = fit_harmonics_with_modes(speed, H, amp, modes=())
    errors = [abs(hm.coefficient / c - 1.0) for hm, c in zip(plain.harmonics, C_TRUE, strict=True)]
    assert max(errors) > 0.5
    assert any(hm.flagged for hm in plain.harmonics)  # and it says so


def test_without_a_mode_it_is_the_through_origin_least_squares() -> None:
    speed, amp = _campaign(np.linspace(1000.0, 4000.0, 12), [], seed=11, noise=0.03)
    amp[2, 3] = np.nan  # a speed where one line was not measured
    fit = fit_harmonics_with_modes(speed, H, amp)
    assert fit.modes == ()
    for i, harmonic in enumerate(fit.harmonics):
        m = np.isfinite(amp[i])
        x, y = speed[m] ** 2, amp[i, m]
        c = float(np.sum(y * x) / np.sum(x**2))  # C_i = Σ A_ik Ω_k² / Σ Ω_k⁴
        assert harmonic.coefficient == pytest.approx(c, rel=1e-10)
        stderr = math.sqrt(float(np.sum((y - c * x) ** 2)) / (x.size - 1) / float(np.sum(x**2)))
        assert harmonic.coefficient_standard_uncertainty == pytest.approx(stderr, rel=1e-6)
        assert not harmonic.flagged
    explicit = fit_harmonics_with_modes(speed, H, amp, modes=())
    assert [hm.coefficient for hm in explicit.harmonics] == [hm.coefficient for hm in fit.harmonics]


def test_a_harmonic_that_grows_as_omega_cubed_is_flagged_and_does_not_bias_the_mode() -> None:
    speeds_rpm = np.linspace(1000.0, 4000.0, 16)
    speed, amp = _campaign(speeds_rpm, [("fixed", 150.0, 0.04, None)], seed=6)
    h = np.append(H, 0.6)  # a cage-like line well below the mode (r ≤ 0.27) that grows as Ω³
    rogue = 2e-10 * speed**3 * (1.0 + 0.02 * np.random.default_rng(60).standard_normal(speed.size))
    fit = fit_harmonics_with_modes(speed, h, np.vstack([amp, rogue]))
    assert [hm.flagged for hm in fit.harmonics] == [False, False, False, True]
    assert "Ω^" in fit.harmonics[3].flag_reason
    assert fit.harmonics[3].speed_exponent == pytest.approx(3.0, abs=0.15)  # |G| ≤ 1.08 divided out
    assert fit.modes[0].freq_hz == pytest.approx(150.0, rel=0.02)
    for harmonic, c in zip(fit.harmonics[:3], C_TRUE, strict=True):
        assert harmonic.coefficient == pytest.approx(c, rel=0.03)


def test_declared_start_values_are_refined() -> None:
    speed, amp = _campaign(np.linspace(1000.0, 4000.0, 12), [("fixed", 150.0, 0.03, None)], seed=7)
    fit = fit_harmonics_with_modes(speed, H, amp, modes=[ModeStart("fixed", 140.0, 0.05)])
    assert fit.modes[0].freq_hz == pytest.approx(150.0, rel=0.02)
    assert not fit.modes[0].detected
    assert fit.harmonics[2].coefficient == pytest.approx(C_TRUE[2], rel=0.03)


def test_two_fixed_modes() -> None:
    speed, amp = _campaign(
        np.linspace(1000.0, 4000.0, 24), [("fixed", 90.0, 0.04, None), ("fixed", 260.0, 0.05, None)], seed=8
    )
    fit = fit_harmonics_with_modes(speed, H, amp)
    found = sorted((m.freq_hz, m.damping_ratio) for m in fit.modes)
    assert len(found) == 2
    for (f, z), (f_true, z_true) in zip(found, [(90.0, 0.04), (260.0, 0.05)], strict=True):
        assert f == pytest.approx(f_true, rel=0.02)
        assert z == pytest.approx(z_true, rel=0.25)
    for harmonic, c in zip(fit.harmonics, C_TRUE, strict=True):
        assert harmonic.coefficient == pytest.approx(c, rel=0.03)


def test_backward_whirl_ridge_moving_with_speed() -> None:
    """Rocking whirl (App. V): ω_b(Ω) falls with speed, so 2N and 4.7N meet it at different frequencies."""
    f0, rho, zeta = 110.0, 1.2, 0.04
    speed, amp = _campaign(np.linspace(1000.0, 4000.0, 24), [("backward_whirl", f0, zeta, rho)], seed=9)
    fit = fit_harmonics_with_modes(speed, H, amp, whirl_inertia_ratios=(0.6, 1.5))
    assert len(fit.modes) == 1
    mode = fit.modes[0]
    assert mode.kind == "backward_whirl"
    assert mode.freq_hz == pytest.approx(f0, rel=0.02)
    assert mode.damping_ratio == pytest.approx(zeta, rel=0.25)
    assert mode.inertia_ratio == pytest.approx(rho, rel=0.1)
    for harmonic, c in zip(fit.harmonics, C_TRUE, strict=True):
        assert harmonic.coefficient == pytest.approx(c, rel=0.03)


def test_whirl_branch_frequencies_are_eq_V9() -> None:
    speed = np.array([0.0, 100.0, 400.0])
    f0, rho = 80.0, 1.7
    fwd = natural_frequency_hz("forward_whirl", f0, rho, speed) * 2 * math.pi
    bwd = natural_frequency_hz("backward_whirl", f0, rho, speed) * 2 * math.pi
    np.testing.assert_allclose(fwd * bwd, (2 * math.pi * f0) ** 2, rtol=1e-12)  # ω_f·ω_b = k_θ/I_rr
    np.testing.assert_allclose(fwd - bwd, speed * rho, rtol=1e-12, atol=1e-9)  # ω_f − ω_b = Ω·I_zz/I_rr
    # the gain peaks (undamped: diverges) on the branch
    assert mode_gain("backward_whirl", f0, 1e-4, rho, bwd[2] / (2 * math.pi), 400.0) > 1e3


def test_compliance_gain_closed_form() -> None:
    r = np.array([0.0, 0.7, 1.0, 2.0])
    g = mode_gain("fixed", 100.0, 0.03, None, 100.0 * r, 0.0)
    np.testing.assert_allclose(g, 1.0 / np.sqrt((1 - r**2) ** 2 + (0.06 * r) ** 2), rtol=1e-14)
    assert g[1] == pytest.approx(1.96, abs=0.01)  # ≈ 2× at f/f_n = 0.7 (DOMAIN §6)
    t = mode_gain("fixed", 100.0, 0.03, None, 100.0 * r, 0.0, gain="transmissibility")
    np.testing.assert_allclose(t, np.sqrt(1 + (0.06 * r) ** 2) * g, rtol=1e-14)


def test_validation_names_the_value() -> None:
    with pytest.raises(ValueError, match="amplitude has shape"):
        fit_harmonics_with_modes([1.0, 2.0], [1.0], np.ones((2, 2)))
    with pytest.raises(ValueError, match="detection_ratio"):
        fit_harmonics_with_modes([1.0, 2.0], [1.0], np.ones((1, 2)), detection_ratio=0.9)
    with pytest.raises(ValueError, match="damping_ratio"):
        ModeStart("fixed", 100.0, 2.0)


# ------------------------------------------------------------------------------------------------
# through the waterfall: fit_harmonic_model on a synthetic campaign with a radial mode in band
# ------------------------------------------------------------------------------------------------


def _mode_campaign() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    from scipy import signal

    from dmhub.science.dynamics.wheel import HarmonicTable
    from dmhub.science.synth import StructuralMode, WheelSynthSpec, synth_wheel_campaign

    spec = WheelSynthSpec(
        harmonics=(HarmonicTable("Fx", "N", h=np.array([2.0, 4.7]), coefficient=C_TRUE[1:].copy()),),
        static_imbalance_kg_m=float(C_TRUE[0]),
        # the radial translation mode of App. V (eq. V-1): base force (k + jωc)x = transmissibility
        structural_modes=(StructuralMode(150.0, 0.03, kind="transmissibility", components=("Fx", "Fy")),),
        sensor_noise_rms=1e-3,
        broadband_rms=2e-3,
    )
    speeds = np.linspace(1000.0, 4000.0, 12) * RPM
    runs = synth_wheel_campaign(spec, speeds, fs_hz=3000.0, duration_s=8.0, seed=20)
    data = np.stack([run.data[0] for run in runs])
    freq, psd = signal.welch(data, fs=3000.0, nperseg=6000, window="hann", detrend=False, axis=-1)
    return speeds, freq, psd


def test_waterfall_fit_with_a_mode_in_band_recovers_the_table() -> None:
    """Issue #20's finding, redone: 12 speeds, a radial mode at 150 Hz; the classic fit excluding ±10 %
    of the declared mode is off by tens of %, the joint fit is within 3 %."""
    from dmhub.science.dynamics.wheel import fit_harmonic_model

    speeds, freq, psd = _mode_campaign()
    common = {"df_hz": 0.5, "component": "Fx", "unit": "N"}
    classic = fit_harmonic_model(speeds, freq, psd, mode_freq_hz=[150.0], mode_model="exclude", **common)  # type: ignore[arg-type]
    joint = fit_harmonic_model(speeds, freq, psd, mode_gain="transmissibility", **common)  # type: ignore[arg-type]
    assert joint.mode_model == "auto"
    assert joint.table.h.size == 3 and classic.table.h.size == 3
    classic_errors = np.abs(classic.table.coefficient / C_TRUE - 1.0)
    assert np.max(classic_errors) > 0.3
    np.testing.assert_allclose(joint.table.coefficient, C_TRUE, rtol=0.03)
    assert len(joint.modes) == 1
    assert joint.modes[0].freq_hz == pytest.approx(150.0, rel=0.02)
    assert joint.modes[0].damping_ratio == pytest.approx(0.03, rel=0.25)
    assert not any(h.flagged for h in joint.harmonics)
    assert all(h.coefficient_standard_error > 0 for h in joint.harmonics)
