"""IRU isolator transmissibility, its identification, and gyro-line sums (manual §10.2.2.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.dynamics.isolator import (
    gyro_vector_sum,
    identify_isolator,
    isolated_line,
    isolator_from_modal,
    isolator_parameters,
    transmissibility,
    transmissibility_complex,
    transmissibility_peak_ratio,
    vector_sum_bound,
)


@settings(max_examples=40, deadline=None)
@given(zeta=st.floats(min_value=0.0, max_value=2.0), r=st.floats(min_value=0.0, max_value=20.0))
def test_transmissibility_is_the_modulus_of_the_complex_ratio(zeta: float, r: float) -> None:
    if abs(r - 1.0) < 1e-6 and zeta == 0.0:
        return
    magnitude = transmissibility(r * 50.0, natural_freq_hz=50.0, damping_ratio=zeta)
    complex_ratio = transmissibility_complex(r * 50.0, natural_freq_hz=50.0, damping_ratio=zeta)
    assert float(magnitude) == pytest.approx(abs(complex(complex_ratio)), rel=1e-12)


@settings(max_examples=30, deadline=None)
@given(zeta=st.floats(min_value=0.0, max_value=2.0))
def test_transmissibility_invariants(zeta: float) -> None:
    # T(0) = 1 and every damping curve passes T = 1 at r = √2 (the start of isolation)
    assert float(transmissibility(0.0, natural_freq_hz=80.0, damping_ratio=zeta)) == pytest.approx(
        1.0, rel=1e-15
    )
    assert float(
        transmissibility(math.sqrt(2) * 80.0, natural_freq_hz=80.0, damping_ratio=zeta)
    ) == pytest.approx(1.0, rel=1e-12)


@settings(max_examples=30, deadline=None)
@given(zeta=st.floats(min_value=0.01, max_value=0.6))
def test_true_peak_of_the_transmissibility(zeta: float) -> None:
    r = np.linspace(0.3, 1.2, 900001)
    numeric = r[int(np.argmax(transmissibility(r, natural_freq_hz=1.0, damping_ratio=zeta)))]
    assert transmissibility_peak_ratio(zeta) == pytest.approx(numeric, abs=2e-6)
    # the closed form (sqrt(1 + 8ζ²) − 1)/(4ζ²)
    assert transmissibility_peak_ratio(zeta) ** 2 == pytest.approx(
        (math.sqrt(1 + 8 * zeta**2) - 1) / (4 * zeta**2)
    )


def test_manual_resonance_formula_is_the_displacement_peak() -> None:
    zeta = 0.3
    r = np.linspace(0.5, 1.2, 700001)
    displacement = 1.0 / np.abs(1 - r**2 + 2j * zeta * r)
    assert r[int(np.argmax(displacement))] == pytest.approx(math.sqrt(1 - 2 * zeta**2), abs=2e-6)
    # … while |T| peaks higher: 0.93018 against 0.90554
    assert transmissibility_peak_ratio(zeta) == pytest.approx(0.93018, abs=1e-5)
    assert transmissibility_peak_ratio(zeta) / math.sqrt(1 - 2 * zeta**2) - 1 == pytest.approx(
        0.0272, abs=1e-4
    )


def test_isolator_parameters_round_trip() -> None:
    params = isolator_parameters(mass_kg=1.2, stiffness_n_m=3.0e5, damping_n_s_m=60.0)
    assert params.natural_freq_hz == pytest.approx(math.sqrt(3.0e5 / 1.2) / (2 * math.pi), rel=1e-15)
    assert params.damping_ratio == pytest.approx(60.0 / (2 * math.sqrt(3.0e5 * 1.2)), rel=1e-15)
    assert params.displacement_peak_freq_hz < params.peak_freq_hz < params.natural_freq_hz
    back = isolator_from_modal(
        mass_kg=1.2, natural_freq_hz=params.natural_freq_hz, damping_ratio=params.damping_ratio
    )
    assert back.stiffness_n_m == pytest.approx(3.0e5, rel=1e-12)
    assert back.damping_n_s_m == pytest.approx(60.0, rel=1e-12)
    assert params.peak_transmissibility == pytest.approx(
        float(
            np.max(
                transmissibility(
                    np.linspace(50, 120, 200001),
                    natural_freq_hz=params.natural_freq_hz,
                    damping_ratio=params.damping_ratio,
                )
            )
        ),
        rel=1e-9,
    )


@pytest.mark.parametrize("kind", ["magnitude", "complex"])
def test_identification_round_trip_with_noise(kind: str) -> None:
    fn, zeta = 72.0, 0.08
    freq = np.linspace(10.0, 300.0, 600)
    rng = np.random.default_rng(11)
    frf = transmissibility_complex(freq, natural_freq_hz=fn, damping_ratio=zeta)
    noisy = (
        frf * (1 + 0.01 * rng.standard_normal(freq.size)) * np.exp(1j * 0.01 * rng.standard_normal(freq.size))
    )
    response = np.abs(noisy) if kind == "magnitude" else noisy
    fit = identify_isolator(freq, response, kind=kind)  # type: ignore[arg-type]
    assert fit.natural_freq_hz == pytest.approx(fn, rel=2e-3)
    assert fit.damping_ratio == pytest.approx(zeta, rel=3e-2)
    assert fit.relative_rms_residual == pytest.approx(0.01 if kind == "magnitude" else 0.014, rel=0.3)
    # the quick half-power estimate is in the neighbourhood
    assert fit.half_power_natural_freq_hz == pytest.approx(fn, rel=2e-2)
    assert fit.half_power_damping_ratio == pytest.approx(zeta, rel=0.15)


def test_half_power_method_alone() -> None:
    freq = np.linspace(20.0, 200.0, 4000)
    fit = identify_isolator(
        freq, transmissibility(freq, natural_freq_hz=90.0, damping_ratio=0.03), method="half_power"
    )
    assert fit.method == "half_power"
    assert fit.natural_freq_hz == pytest.approx(90.0, rel=2e-3)
    assert fit.damping_ratio == pytest.approx(0.03, rel=5e-2)


def test_identification_needs_the_resonance_in_range() -> None:
    freq = np.linspace(200.0, 400.0, 100)
    with pytest.raises(ValueError, match="edge of the frequency range"):
        identify_isolator(freq, transmissibility(freq, natural_freq_hz=50.0, damping_ratio=0.05))


def test_gyro_line_through_the_isolator() -> None:
    line = isolated_line(155.0, 0.02, natural_freq_hz=60.0, damping_ratio=0.1)
    r = 155.0 / 60.0
    expected = math.sqrt((1 + (0.2 * r) ** 2) / ((1 - r**2) ** 2 + (0.2 * r) ** 2))
    assert line.gain == pytest.approx(expected, rel=1e-12)
    assert line.output_amplitude == pytest.approx(0.02 * expected, rel=1e-12)
    assert -math.pi < line.phase_shift_rad < -math.pi / 2  # above resonance the base force lags


def test_two_gyros_on_one_axis_beat_between_difference_and_sum() -> None:
    result = gyro_vector_sum(
        2000.0,
        10.0,
        amplitudes_n=[1.0, 0.6],
        spin_freq_hz=[155.0, 155.5],
        spin_axes=[[0, 0, 1], [0, 0, 1]],
        phase_rad=[0.0, 0.0],
    )
    # both rotate in the x-y plane: the envelope is |A1 + A2 e^{jΔωt}|
    expected = np.abs(1.0 + 0.6 * np.exp(1j * 2 * math.pi * 0.5 * result.time_s))
    np.testing.assert_allclose(result.envelope_n, expected, rtol=1e-12)
    assert result.max_magnitude_n == pytest.approx(1.6, rel=1e-12)
    assert float(np.min(result.envelope_n)) == pytest.approx(0.4, rel=1e-6)
    assert result.beat_freq_hz[0] == pytest.approx(0.5)
    assert np.all(result.magnitude_n <= result.envelope_n * (1 + 1e-12))
    assert result.bound_n == pytest.approx(1.6, rel=1e-9)


def test_n_gyros_in_phase_reach_n_times_one() -> None:
    result = gyro_vector_sum(
        2000.0,
        1.0,
        amplitudes_n=[1.0, 1.0, 1.0],
        spin_freq_hz=[150.0, 150.2, 150.4],
        spin_axes=np.tile([1.0, 0, 0], (3, 1)),
        phase_rad=[0.0, 0.0, 0.0],
    )
    assert result.max_ratio == pytest.approx(3.0, rel=1e-12)


def test_three_orthogonal_gyros_reach_sqrt6_in_magnitude_and_2_per_axis() -> None:
    bound, direction, per_axis = vector_sum_bound([1.0, 1.0, 1.0], np.eye(3))
    assert bound == pytest.approx(math.sqrt(6.0), rel=1e-9)
    np.testing.assert_allclose(np.abs(direction), np.full(3, 1 / math.sqrt(3)), atol=1e-5)
    np.testing.assert_allclose(per_axis, [2.0, 2.0, 2.0], rtol=1e-12)
    # a long record with incommensurate speed differences gets close to the supremum, never above
    result = gyro_vector_sum(
        1000.0,
        60.0,
        amplitudes_n=[1.0, 1.0, 1.0],
        spin_freq_hz=[155.0, 155.3, 155.0 + 0.3 * math.sqrt(2)],
        spin_axes=np.eye(3),
        seed=5,
    )
    assert 2.40 < result.max_ratio <= math.sqrt(6.0) * (1 + 1e-9)
    assert np.all(result.max_axis_n <= 2.0 * (1 + 1e-9))
    assert float(np.max(result.max_axis_n)) > 1.99
    assert float(np.max(result.magnitude_n)) == pytest.approx(result.max_magnitude_n, rel=5e-3)


def test_gyro_sum_validation() -> None:
    with pytest.raises(ValueError, match="same, non-zero number"):
        gyro_vector_sum(
            1000.0, 1.0, amplitudes_n=[1.0], spin_freq_hz=[100.0, 101.0], spin_axes=np.eye(3)[:1], seed=1
        )
    with pytest.raises(ValueError, match="phase_rad or a seed"):
        gyro_vector_sum(1000.0, 1.0, amplitudes_n=[1.0], spin_freq_hz=[100.0], spin_axes=[[0, 0, 1]])
