"""Stepping-motor drive: pulse train through a spring–damper gear, and the ideal waveforms of fig. 9.2-3
(manual §6.3.2, §6.3.3, §10.4)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import signal

from dmhub.science.dynamics.stepper import (
    GearTrain,
    StepperMotor,
    ideal_waveform,
    ideal_waveform_fourier,
    pulse_train,
    stepper_response,
)

FS = 3000.0
PULSE_S = 0.0156  # table 10.4.3.2-2: 15.6 ms pulses, 3 per 46.8 ms in slew
GEAR = GearTrain(
    motor_inertia_kg_m2=2e-5,
    load_inertia_kg_m2=5.0,
    gear_stiffness_n_m_rad=5e4,
    gear_damping_n_m_s_rad=60.0,
    gear_ratio=100.0,
    motor_damping_n_m_s_rad=2e-3,
)
MOTOR = StepperMotor(
    "magnetic_spring",
    step_angle_rad=math.radians(1.8),
    energized_stiffness_n_m_rad=2.0,
    detent_stiffness_n_m_rad=2.0,
)


def _torque_per_command(freq_hz: np.ndarray, gear: GearTrain, k_e: float) -> np.ndarray:  # type: ignore[type-arg]
    """Independent frequency-domain solution: interface torque per unit commanded motor angle."""
    w = 2 * math.pi * freq_hz
    n = gear.gear_ratio
    zg = gear.gear_stiffness_n_m_rad + 1j * w * gear.gear_damping_n_m_s_rad
    a11 = -(w**2) * gear.motor_inertia_kg_m2 + 1j * w * gear.motor_damping_n_m_s_rad + k_e + zg / n**2
    a12 = -zg / n
    a22 = -(w**2) * gear.load_inertia_kg_m2 + 1j * w * gear.load_damping_n_m_s_rad + zg
    det = a11 * a22 - a12 * a12
    theta_m = k_e * a22 / det
    theta_l = -a12 * k_e / det
    return w**2 * (gear.motor_inertia_kg_m2 * theta_m + gear.load_inertia_kg_m2 * theta_l)  # −J·(−ω²)Θ


def test_pulse_train_slew_and_clock() -> None:
    slew = pulse_train(FS, 1.0, pulse_rate_hz=1 / PULSE_S, pulse_width_s=PULSE_S, direction="cw")
    assert slew.pulse_times_s.size == 65  # 0, 15.6 ms, … < 1 s
    np.testing.assert_allclose(np.diff(slew.pulse_times_s), PULSE_S, rtol=1e-12)
    clock = pulse_train(FS, 10.0, pulse_rate_hz=1 / 0.72, pulse_width_s=PULSE_S, direction="ccw")
    assert clock.pulse_times_s.size == 14 and clock.sign == -1.0
    with pytest.raises(ValueError, match="exceeds the pulse spacing"):
        pulse_train(FS, 1.0, pulse_rate_hz=100.0, pulse_width_s=0.02)


def test_slew_lines_at_pulse_rate_multiples_match_the_transfer_function() -> None:
    pulses = pulse_train(FS, 14.0, pulse_rate_hz=1 / PULSE_S, pulse_width_s=PULSE_S, direction="cw")
    response = stepper_response(pulses, GEAR, MOTOR)
    settled = response.interface_torque_n_m[int(4 * FS) :]  # transients of the start have decayed
    nperseg = 8192  # the manual's 2¹³-point periodogram
    freq, psd = signal.welch(settled, fs=FS, nperseg=nperseg, window="hann", detrend=False)
    df = FS / nperseg
    rate = 1 / PULSE_S
    peaks, _ = signal.find_peaks(psd, height=1e-3 * psd.max(), distance=7)
    strongest = peaks[np.argsort(psd[peaks])[::-1][:3]]
    np.testing.assert_allclose(
        np.sort(freq[strongest]), rate * np.array([1, 2, 3]), atol=df
    )  # 64, 128, 192 Hz
    # the staircase command is a ramp plus step·Σ sin(2πnt/T)/(πn): line n = |H(nω)|·step/(πn)
    for n in (1, 2, 3):
        f_n = n * rate
        k = round(f_n / df)
        band = psd[k - 3 : k + 4].sum() * df
        expected = (
            abs(_torque_per_command(np.array([f_n]), GEAR, 2.0)[0]) * MOTOR.step_angle_rad / (math.pi * n)
        )
        assert math.sqrt(2 * band) == pytest.approx(expected, rel=1e-2)


def test_torque_pulses_transfer_exact_momentum() -> None:
    # rectangular torque pulses whose edges fall between samples; no gear reduction and no damping to
    # the housing, so the moving parts end with exactly Σ T_p·τ of angular momentum
    gear = GearTrain(2e-5, 5.0, 5e4, 60.0, gear_ratio=1.0)
    motor = StepperMotor("torque_pulse", pulse_torque_n_m=0.05)
    pulses = pulse_train(FS, 0.5, pulse_rate_hz=1 / 0.0137, pulse_width_s=0.0041, direction="ccw")
    response = stepper_response(pulses, gear, motor)
    impulse = -0.05 * 0.0041 * pulses.pulse_times_s.size
    assert response.angular_momentum_n_m_s[-1] == pytest.approx(impulse, rel=1e-9)


def test_interface_torque_is_minus_the_momentum_rate() -> None:
    # with a 100:1 gear the fixed gear element also pushes on the housing: τ_I = −dH/dt still holds
    motor = StepperMotor("torque_pulse", pulse_torque_n_m=0.05)
    pulses = pulse_train(FS, 0.5, pulse_rate_hz=1 / 0.0137, pulse_width_s=0.0041)
    response = stepper_response(pulses, GEAR, motor)
    momentum = response.angular_momentum_n_m_s
    torque_integral = np.concatenate([[0.0], np.cumsum(response.interface_torque_n_m[:-1]) / FS])
    scale = float(np.max(np.abs(momentum)))
    assert np.max(np.abs(torque_integral + momentum)) < 2e-2 * scale
    rate = np.gradient(momentum, 1 / FS)
    smooth = np.abs(np.diff(response.motor_torque_n_m, prepend=0.0)) == 0.0  # away from pulse edges
    smooth &= np.roll(smooth, 1) & np.roll(smooth, -1)
    np.testing.assert_allclose(
        response.interface_torque_n_m[smooth][5:-5],
        -rate[smooth][5:-5],
        rtol=0,
        atol=1e-2 * float(np.max(np.abs(rate))),  # central-difference error at the gear mode
    )


def test_torque_doublets_leave_no_net_momentum() -> None:
    gear = GearTrain(2e-5, 5.0, 5e4, 60.0, gear_ratio=1.0)
    motor = StepperMotor("torque_doublet", pulse_torque_n_m=0.05)
    pulses = pulse_train(FS, 0.3, pulse_rate_hz=20.0, pulse_width_s=0.0077)
    response = stepper_response(pulses, gear, motor)
    peak = float(np.max(np.abs(response.angular_momentum_n_m_s)))
    assert abs(response.angular_momentum_n_m_s[-1]) < 1e-9 * peak


def test_magnetic_spring_steps_the_load() -> None:
    gear = GearTrain(2e-5, 5.0, 5e4, 60.0, gear_ratio=100.0, motor_damping_n_m_s_rad=0.02)
    pulses = pulse_train(FS, 4.0, pulse_rate_hz=1.0, pulse_width_s=PULSE_S, n_pulses=3)
    response = stepper_response(pulses, gear, MOTOR)
    assert response.load_angle_rad[-1] == pytest.approx(3 * MOTOR.step_angle_rad / gear.gear_ratio, rel=1e-4)
    assert abs(response.angular_momentum_n_m_s[-1]) < 1e-4 * float(
        np.max(np.abs(response.angular_momentum_n_m_s))
    )


@pytest.mark.parametrize("kind", ["rectangular", "trapezoidal"])
def test_ideal_waveform_fourier_closed_form_against_numerical(kind: str) -> None:
    params = {"h_m_n_m_s": 2e-3, "tau_m_s": 0.006, "period_s": PULSE_S, "tau_0_s": 0.0015}
    fs = 2.0e6
    wave = ideal_waveform(kind, fs, PULSE_S, **params)  # type: ignore[arg-type]
    fourier = ideal_waveform_fourier(kind, n_harmonics=8, **params)  # type: ignore[arg-type]
    t = wave.time_s
    for n, f in zip(fourier.harmonic, fourier.freq_hz, strict=True):
        cos, sin = np.cos(2 * math.pi * f * t), np.sin(2 * math.pi * f * t)
        a_h = 2 / PULSE_S * np.sum(wave.angular_momentum_n_m_s * cos) / fs
        b_h = 2 / PULSE_S * np.sum(wave.angular_momentum_n_m_s * sin) / fs
        assert a_h == pytest.approx(fourier.momentum_a_n[n - 1], abs=2e-3 * 2e-3)
        assert b_h == pytest.approx(fourier.momentum_b_n[n - 1], abs=2e-3 * 2e-3)
        a_t = 2 / PULSE_S * np.sum(wave.torque_n_m * cos) / fs
        b_t = 2 / PULSE_S * np.sum(wave.torque_n_m * sin) / fs
        scale = float(np.max(fourier.torque_amplitude_n_m))
        assert a_t == pytest.approx(fourier.torque_a_n[n - 1], abs=2e-3 * scale)
        assert b_t == pytest.approx(fourier.torque_b_n[n - 1], abs=2e-3 * scale)
    assert fourier.freq_hz[0] == pytest.approx(64.1026, rel=1e-5)  # 1/15.6 ms
    assert fourier.momentum_a0 / 2 == pytest.approx(np.mean(wave.angular_momentum_n_m_s), rel=1e-4)
    assert float(np.sum(wave.torque_n_m)) / fs == pytest.approx(0.0, abs=1e-12)  # h_D returns to 0


def test_trapezoid_peak_torque_and_rectangle_limit() -> None:
    wave = ideal_waveform(
        "trapezoidal", 1e5, 0.05, h_m_n_m_s=1e-3, tau_m_s=0.01, period_s=0.025, tau_0_s=0.002
    )
    assert wave.peak_torque_n_m == pytest.approx(0.5)  # T_M = h_M/τ_0
    assert float(np.max(wave.torque_n_m)) == pytest.approx(0.5)
    rect = ideal_waveform_fourier("rectangular", h_m_n_m_s=1e-3, tau_m_s=0.01, period_s=0.025, n_harmonics=5)
    almost = ideal_waveform_fourier(
        "trapezoidal", h_m_n_m_s=1e-3, tau_m_s=0.01, period_s=0.025, tau_0_s=1e-7, n_harmonics=5
    )
    np.testing.assert_allclose(almost.torque_amplitude_n_m, rect.torque_amplitude_n_m, rtol=1e-5)


@settings(max_examples=30, deadline=None)
@given(
    tau_m=st.floats(min_value=1e-3, max_value=8e-3),
    tau_0=st.floats(min_value=1e-4, max_value=1e-3),
    n=st.integers(min_value=1, max_value=20),
)
def test_torque_lines_are_momentum_lines_times_omega(tau_m: float, tau_0: float, n: int) -> None:
    fourier = ideal_waveform_fourier(
        "trapezoidal", h_m_n_m_s=1e-3, tau_m_s=tau_m, period_s=PULSE_S, tau_0_s=tau_0, n_harmonics=n
    )
    w = 2 * math.pi * fourier.freq_hz
    np.testing.assert_allclose(fourier.torque_a_n, w * fourier.momentum_b_n, rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(fourier.torque_b_n, -w * fourier.momentum_a_n, rtol=1e-12, atol=1e-18)


def test_waveform_validation() -> None:
    with pytest.raises(ValueError, match="tau_0_s"):
        ideal_waveform_fourier("trapezoidal", h_m_n_m_s=1.0, tau_m_s=0.001, period_s=0.01, tau_0_s=0.002)
    with pytest.raises(ValueError, match="period_s"):
        ideal_waveform_fourier("rectangular", h_m_n_m_s=1.0, tau_m_s=0.02, period_s=0.01)
