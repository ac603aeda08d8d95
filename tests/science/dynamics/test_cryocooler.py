"""Cryocooler residual force of two opposed drive mechanisms (manual §10.3.1.2, fig. 10.3.1.2-2)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate

from dmhub.science.dynamics.cryocooler import (
    DriveMechanism,
    opposed_pair,
    residual_force,
    residual_force_harmonics,
)

DRIVE_HZ = 50.0
MASS = 0.3
STIFFNESS = MASS * (2 * math.pi * 52.0) ** 2  # tuned a little above the drive
DAMPING = 2 * 0.15 * math.sqrt(STIFFNESS * MASS)
NOMINAL = DriveMechanism(MASS, DAMPING, STIFFNESS, 20.0)


def _integrated_residual(a: DriveMechanism, b: DriveMechanism) -> complex:
    """Independent reference: integrate both linear mechanisms, fit −m_a ẍ_a + m_b ẍ_b at the drive."""
    w = 2 * math.pi * DRIVE_HZ

    def rhs(t: float, y: np.ndarray) -> np.ndarray:  # type: ignore[type-arg]
        out = []
        for mech, (x, v) in ((a, y[:2]), (b, y[2:])):
            f = mech.force_amplitude_n * math.sin(w * t + mech.force_phase_rad)
            out += [v, (f - mech.damping_n_s_m * v - mech.stiffness_n_m * x) / mech.mass_kg]
        return np.array(out)

    t_end = 40 * 2 * MASS / DAMPING
    t = np.linspace(t_end - 0.2, t_end, 4001)
    sol = integrate.solve_ivp(rhs, (0, t_end), np.zeros(4), method="DOP853", rtol=1e-11, atol=1e-14, t_eval=t)
    acc = np.array([rhs(ti, yi)[[1, 3]] for ti, yi in zip(t, sol.y.T, strict=True)])
    force = -a.mass_kg * acc[:, 0] + b.mass_kg * acc[:, 1]
    basis = np.column_stack([np.sin(w * t), np.cos(w * t)])
    (s, c), *_ = np.linalg.lstsq(basis, force, rcond=None)
    return complex(s, c)  # s·sin + c·cos = |·| sin(ωt + atan2(c, s))


def test_symmetric_pair_cancels() -> None:
    a, b = opposed_pair(NOMINAL)
    result = residual_force(a, b, DRIVE_HZ)
    assert result.residual_amplitude_n == 0.0
    assert result.base_force_a_n > 10.0  # each mechanism alone shakes the base hard
    harmonics = residual_force_harmonics(
        replace(a, cubic_stiffness_n_m3=5e8), replace(b, cubic_stiffness_n_m3=5e8), DRIVE_HZ
    )
    np.testing.assert_array_equal(harmonics.amplitude_n, 0.0)


@pytest.mark.parametrize(
    "deltas",
    [
        {"delta_mass_kg": 0.003},
        {"delta_damping_n_s_m": 2.0},
        {"delta_stiffness_n_m": 300.0},
        {"delta_force_n": 0.2},
        {"delta_phase_rad": 0.01},
        {"delta_mass_kg": 0.002, "delta_stiffness_n_m": -150.0, "delta_force_n": 0.1},
    ],
)
def test_residual_closed_form_against_time_integration(deltas: dict[str, float]) -> None:
    a, b = opposed_pair(NOMINAL, **deltas)
    result = residual_force(a, b, DRIVE_HZ)
    reference = _integrated_residual(a, b)
    assert result.residual_amplitude_n == pytest.approx(abs(reference), rel=1e-6)
    assert math.remainder(
        result.residual_phase_rad - math.atan2(reference.imag, reference.real), 2 * math.pi
    ) == pytest.approx(0.0, abs=1e-6)


def test_residual_closed_form_formula() -> None:
    a, b = opposed_pair(NOMINAL, delta_mass_kg=0.004, delta_force_n=0.3)
    w = 2 * math.pi * DRIVE_HZ

    def base(m: DriveMechanism) -> complex:
        x = -1j * m.force_amplitude_n / (m.stiffness_n_m - m.mass_kg * w**2 + 1j * w * m.damping_n_s_m)
        return m.mass_kg * w**2 * x

    assert residual_force(a, b, DRIVE_HZ).residual_amplitude_n == pytest.approx(
        abs(base(a) - base(b)), rel=1e-14
    )


@settings(max_examples=25, deadline=None)
@given(delta=st.floats(min_value=1e-5, max_value=1e-3))
def test_small_mass_asymmetry_is_linear(delta: float) -> None:
    small = residual_force(*opposed_pair(NOMINAL, delta_mass_kg=delta), DRIVE_HZ).residual_amplitude_n
    unit = residual_force(*opposed_pair(NOMINAL, delta_mass_kg=1e-6), DRIVE_HZ).residual_amplitude_n
    assert small == pytest.approx(unit * delta / 1e-6, rel=2e-3)


def test_linear_mechanisms_have_only_the_drive_line() -> None:
    a, b = opposed_pair(NOMINAL, delta_stiffness_n_m=400.0)
    harmonics = residual_force_harmonics(a, b, DRIVE_HZ, n_harmonics=4)
    assert harmonics.amplitude_n[0] == pytest.approx(
        residual_force(a, b, DRIVE_HZ).residual_amplitude_n, rel=1e-9
    )
    assert np.all(harmonics.amplitude_n[1:] < 1e-12 * harmonics.amplitude_n[0])


def test_cubic_spring_harmonics_balance_against_time_integration() -> None:
    a, b = opposed_pair(NOMINAL, delta_mass_kg=0.003)
    a = replace(a, cubic_stiffness_n_m3=6e8, quadratic_stiffness_n_m2=3e5)
    b = replace(b, cubic_stiffness_n_m3=4e8, quadratic_stiffness_n_m2=1e5)
    balance = residual_force_harmonics(a, b, DRIVE_HZ, n_harmonics=7)
    integration = residual_force_harmonics(a, b, DRIVE_HZ, n_harmonics=7, method="time_integration")
    np.testing.assert_allclose(balance.amplitude_n[:4], integration.amplitude_n[:4], rtol=2e-5)
    np.testing.assert_allclose(balance.freq_hz, DRIVE_HZ * np.arange(1, 8))
    assert balance.amplitude_n[1] > 1e-3 and balance.amplitude_n[2] > 1e-2  # 2nd (quadratic) and 3rd (cubic)
    # the quadratic term shifts the mean position but exerts no DC force
    assert balance.mechanism_a.mean_displacement_m == pytest.approx(
        integration.mechanism_a.mean_displacement_m, rel=1e-5
    )


def test_cubic_spring_alone_makes_odd_harmonics() -> None:
    a, b = opposed_pair(NOMINAL)
    result = residual_force_harmonics(
        replace(a, cubic_stiffness_n_m3=6e8), replace(b, cubic_stiffness_n_m3=3e8), DRIVE_HZ
    )
    assert result.amplitude_n[2] > 1e-3  # 3rd
    assert result.amplitude_n[1] < 1e-12 and result.amplitude_n[3] < 1e-12  # no even ones


def test_validation() -> None:
    with pytest.raises(ValueError, match="mass_kg"):
        DriveMechanism(0.0, 1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="drive_freq_hz"):
        residual_force(NOMINAL, NOMINAL, -1.0)
