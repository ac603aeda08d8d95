"""Dynamics models as representations (dmhub.science.dynamics.representations): exact dict / JSON round
trips, registration with representation_from_dict, and evaluation against closed forms written out here
independently of the science modules (App. V eq. V-1/V-5, eq. 10.2.2.2-5, fig. 10.3.1.2-2, §10.4)."""

from __future__ import annotations

import json
import math
import re
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.dynamics.representations import (
    DYNAMICS_KINDS,
    FIELD_DESCRIPTIONS,
    CryocoolerPairModel,
    IsolatedGyroLines,
    StepperDriveModel,
    WheelAnalyticalModel,
)
from dmhub.science.dynamics.stepper import pulse_train, stepper_response
from dmhub.science.representations import (
    REPRESENTATION_KINDS,
    representation_from_dict,
    representation_kinds,
)

WHEEL = {
    "rotor_mass_kg": 3.2,
    "radial_stiffness_n_m": 2.0e7,
    "radial_damping_n_s_m": 350.0,
    "i_rr_kg_m2": 0.011,
    "i_zz_kg_m2": 0.0195,
    "rocking_stiffness_n_m_rad": 9.0e3,
    "rocking_damping_n_m_s_rad": 0.6,
}
STEPPER = {
    "axis": "Mz",
    "unit": "N m",
    "pulse_rate_hz": 1 / 0.0156,  # table 10.4.3.2-2: 15.6 ms pulses, back to back in slew
    "pulse_width_s": 0.0156,
    "motor_model": "magnetic_spring",
    "motor_inertia_kg_m2": 2e-5,
    "load_inertia_kg_m2": 5.0,
    "gear_stiffness_n_m_rad": 5e4,
    "gear_damping_n_m_s_rad": 60.0,
    "gear_ratio": 100.0,
    "motor_damping_n_m_s_rad": 2e-3,
    "step_angle_rad": math.radians(1.8),
    "energized_stiffness_n_m_rad": 2.0,
    "detent_stiffness_n_m_rad": 2.0,
    "settle_s": 8.0,
}


def _examples() -> list[Any]:
    return [
        WheelAnalyticalModel(
            axis="Fy",
            unit="N",
            **WHEEL,
            h=(1.0, 2.0, 4.87),
            coefficient=(2.5e-6, 1.5e-7, 1 / 3 * 1e-7),
            phase_rad=(0.1, -math.pi, 5e-324),
            labels=("1N", "2N", "cage"),
            sense="backward",
            transmitted="spring_only",
            speed_min_rad_s=0.0,
            speed_max_rad_s=628.3,
        ),
        WheelAnalyticalModel(axis="Mx", unit="N m", **WHEEL, h=(), coefficient=(), speed_unit="Hz"),
        IsolatedGyroLines(
            axis="Fx",
            unit="N",
            spin_rate_hz=(154.9, 155.1, 155.3),
            imbalance_force_n=(0.01, 0.1 + 0.2, 1e-300),
            natural_freq_hz=60.0,
            damping_ratio=0.12,
            phase_rad=(0.0, 1.0, 2.0),
            labels=("A", "B", "ç"),
        ),
        CryocoolerPairModel(
            axis="Fz",
            unit="N",
            drive_freq_hz=50.0,
            mass_kg=0.5,
            damping_n_s_m=20.0,
            stiffness_n_m=4e4,
            force_amplitude_n=30.0,
            delta_mass_kg=0.01,
            delta_damping_n_s_m=-0.3,
            delta_stiffness_n_m=1 / 7,
            delta_force_n=0.2,
            delta_phase_rad=1e-3,
            cubic_stiffness_n_m3=1e9,
            n_harmonics=5,
        ),
        StepperDriveModel(**STEPPER),
        StepperDriveModel(
            **{**STEPPER, "motor_model": "torque_doublet", "pulse_torque_n_m": 0.05, "direction": "ccw"},
            record_periods=2,
            oversampling=8,
        ),
    ]


# ---------------------------------------------------------------------------------------------- round trip


@pytest.mark.parametrize("model", _examples(), ids=lambda m: m.kind)
def test_every_dynamics_representation_round_trips_through_json_exactly(model: Any) -> None:
    data = model.to_dict()
    assert data["kind"] == model.kind and data["version"] == 1
    text = json.dumps(data, allow_nan=False)
    back = representation_from_dict(json.loads(text))
    assert type(back) is type(model)
    assert back == model
    assert json.dumps(back.to_dict(), allow_nan=False) == text
    # every stored field is described for the model documents (coefficient_unit is derived)
    assert set(data) - {"kind", "version"} == set(FIELD_DESCRIPTIONS[model.kind])


def test_the_kinds_are_registered_without_changing_the_core_list() -> None:
    assert {m.kind for m in _examples()} == set(DYNAMICS_KINDS)
    assert set(representation_kinds()) == set(REPRESENTATION_KINDS) | set(DYNAMICS_KINDS)
    assert not set(DYNAMICS_KINDS) & set(REPRESENTATION_KINDS)
    with pytest.raises(ValueError, match="version=2 is not supported"):
        IsolatedGyroLines.from_dict({**_examples()[2].to_dict(), "version": 2})
    with pytest.raises(ValueError, match="kind='isolated_gyro_lines' in the dict"):
        CryocoolerPairModel.from_dict(_examples()[2].to_dict())


finite = st.floats(min_value=1e-12, max_value=1e12, allow_nan=False, allow_infinity=False)


@settings(max_examples=40, deadline=None)
@given(
    mass=finite,
    k=finite,
    c=st.floats(min_value=0.0, max_value=1e6),
    i_rr=finite,
    ratio=st.floats(min_value=0.1, max_value=3.0),
    hs=st.lists(st.floats(min_value=0.05, max_value=50.0), max_size=6),
)
def test_wheel_model_round_trip_property(
    mass: float, k: float, c: float, i_rr: float, ratio: float, hs: list[float]
) -> None:
    model = WheelAnalyticalModel(
        axis="Mx",
        unit="N m",
        rotor_mass_kg=mass,
        radial_stiffness_n_m=k,
        radial_damping_n_s_m=c,
        i_rr_kg_m2=i_rr,
        i_zz_kg_m2=i_rr * ratio,
        rocking_stiffness_n_m_rad=k,
        rocking_damping_n_m_s_rad=c,
        h=tuple(hs),
        coefficient=tuple(h * 1e-8 for h in hs),
    )
    assert representation_from_dict(json.loads(json.dumps(model.to_dict()))) == model


# ---------------------------------------------------------------------------------------- wheel (App. V)


def _radial_gain(f_hz: np.ndarray) -> np.ndarray:  # type: ignore[type-arg]
    w = 2 * math.pi * f_hz
    k, c, m = WHEEL["radial_stiffness_n_m"], WHEEL["radial_damping_n_s_m"], WHEEL["rotor_mass_kg"]
    return (k + 1j * w * c) / (k - m * w**2 + 1j * w * c)  # type: ignore[no-any-return]


def _rocking_gain(f_hz: np.ndarray, speed: float, sign: float) -> np.ndarray:  # type: ignore[type-arg]
    w = 2 * math.pi * f_hz
    k, c = WHEEL["rocking_stiffness_n_m_rad"], WHEEL["rocking_damping_n_m_s_rad"]
    i_rr, i_zz = WHEEL["i_rr_kg_m2"], WHEEL["i_zz_kg_m2"]
    return (k + 1j * w * c) / (k - i_rr * w**2 + sign * speed * i_zz * w + 1j * w * c)  # type: ignore[no-any-return]


H = (1.0, 2.0, 3.3)
C_FORCE = (2.5e-6, 1.5e-7, 6e-8)
C_TORQUE = (4e-7, 4e-8, 2e-8)


@pytest.mark.parametrize("speed_rpm", [600.0, 2350.0, 4100.0])
def test_wheel_radial_lines_are_the_table_through_eq_V1(speed_rpm: float) -> None:
    speed = speed_rpm * 2 * math.pi / 60
    model = WheelAnalyticalModel(axis="Fx", unit="N", **WHEEL, h=H, coefficient=C_FORCE)
    lines = model.to_lines(speed_rad_s=speed)
    f = np.array(H) * speed / (2 * math.pi)
    np.testing.assert_allclose(lines.freq_hz, f, rtol=1e-15)
    np.testing.assert_allclose(
        lines.amplitude, np.array(C_FORCE) * speed**2 * np.abs(_radial_gain(f)), rtol=1e-12
    )
    assert lines.phase_rad is None  # a table without phases gives lines without phases
    # the y member of a forward pair has the same amplitude; a planar excitation leaves it at zero
    fy = WheelAnalyticalModel(axis="Fy", unit="N", **WHEEL, h=H, coefficient=C_FORCE).to_lines(
        speed_rad_s=speed
    )
    np.testing.assert_allclose(fy.amplitude, lines.amplitude, rtol=1e-12)
    planar = WheelAnalyticalModel(axis="Fy", unit="N", **WHEEL, h=H, coefficient=C_FORCE, sense="planar")
    assert planar.to_lines(speed_rad_s=speed).freq_hz.size == 0


@pytest.mark.parametrize(("sense", "sign"), [("forward", 1.0), ("backward", -1.0)])
def test_wheel_rocking_lines_follow_the_gyroscopic_eq_V5(sense: str, sign: float) -> None:
    speed = 3000 * 2 * math.pi / 60
    model = WheelAnalyticalModel(axis="Mx", unit="N m", **WHEEL, h=H, coefficient=C_TORQUE, sense=sense)  # type: ignore[arg-type]
    lines = model.to_lines(speed_rad_s=speed, quantity="line_rms")
    f = np.array(H) * speed / (2 * math.pi)
    expected = np.array(C_TORQUE) * speed**2 * np.abs(_rocking_gain(f, speed, sign)) / math.sqrt(2)
    np.testing.assert_allclose(lines.amplitude, expected, rtol=1e-12)
    # planar: half forward, half backward; the cross-coupled My carries |G_f − G_b|/2
    planar_x = WheelAnalyticalModel(axis="Mx", unit="N m", **WHEEL, h=H, coefficient=C_TORQUE, sense="planar")
    planar_y = WheelAnalyticalModel(axis="My", unit="N m", **WHEEL, h=H, coefficient=C_TORQUE, sense="planar")
    gf, gb = _rocking_gain(f, speed, 1.0), _rocking_gain(f, speed, -1.0)
    a = np.array(C_TORQUE) * speed**2
    np.testing.assert_allclose(
        planar_x.to_lines(speed_rad_s=speed).amplitude, a * np.abs(gf + gb) / 2, rtol=1e-12
    )
    np.testing.assert_allclose(
        planar_y.to_lines(speed_rad_s=speed).amplitude, a * np.abs(gf - gb) / 2, rtol=1e-12
    )


def test_wheel_spring_only_and_time_series() -> None:
    speed = 2000 * 2 * math.pi / 60
    spring = WheelAnalyticalModel(
        axis="Fx",
        unit="N",
        **WHEEL,
        h=H,
        coefficient=C_FORCE,
        transmitted="spring_only",
        phase_rad=(0.0, 1.0, 2.0),
    )
    f = np.array(H) * speed / (2 * math.pi)
    w = 2 * math.pi * f
    k, c, m = WHEEL["radial_stiffness_n_m"], WHEEL["radial_damping_n_s_m"], WHEEL["rotor_mass_kg"]
    gain = k / (k - m * w**2 + 1j * w * c)  # eq. V-17 keeps only F = k x
    lines = spring.to_lines(speed_rad_s=speed)
    np.testing.assert_allclose(lines.amplitude, np.array(C_FORCE) * speed**2 * np.abs(gain), rtol=1e-12)
    assert lines.phase_rad is not None
    np.testing.assert_allclose(lines.phase_rad, np.array([0.0, 1.0, 2.0]) + np.angle(gain), atol=1e-12)
    series = spring.to_time_series(fs_hz=4000.0, duration_s=0.25, speed_rad_s=speed)
    t = np.arange(1000) / 4000.0
    direct = sum(
        a * np.sin(2 * math.pi * fk * t + p)
        for fk, a, p in zip(lines.freq_hz, lines.amplitude, lines.phase_rad, strict=True)
    )
    np.testing.assert_allclose(series.data, direct, rtol=0, atol=1e-12 * float(np.max(np.abs(direct))))
    assert series.phase_source == "given"
    seeded = spring.to_time_series(fs_hz=4000.0, duration_s=0.25, speed_rad_s=speed, phase_seed=7)
    again = spring.to_time_series(fs_hz=4000.0, duration_s=0.25, speed_rad_s=speed, phase_seed=7)
    assert seeded.phase_seed == 7 and np.array_equal(seeded.data, again.data)


def test_wheel_validation_names_the_field() -> None:
    with pytest.raises(ValueError, match="axis='Fz' is not one of"):
        WheelAnalyticalModel(axis="Fz", unit="N", **WHEEL, h=H, coefficient=C_FORCE)
    with pytest.raises(ValueError, match="unit='N' must be 'N m' for axis Mx"):
        WheelAnalyticalModel(axis="Mx", unit="N", **WHEEL, h=H, coefficient=C_FORCE)
    with pytest.raises(ValueError, match=re.escape("i_rr_kg_m2=0.0 must be > 0")):
        WheelAnalyticalModel(axis="Fx", unit="N", **{**WHEEL, "i_rr_kg_m2": 0.0}, h=H, coefficient=C_FORCE)
    with pytest.raises(ValueError, match="coefficient has 2 values but h has 3"):
        WheelAnalyticalModel(axis="Fx", unit="N", **WHEEL, h=H, coefficient=C_FORCE[:2])
    model = WheelAnalyticalModel(
        axis="Fx", unit="N", **WHEEL, h=H, coefficient=C_FORCE, speed_max_rad_s=400.0
    )
    with pytest.raises(ValueError, match="speed_rad_s=500 is above the model's range"):
        model.to_lines(speed_rad_s=500.0)
    with pytest.raises(ValueError, match="give speed_rad_s"):
        model.to_lines()
    with pytest.raises(ValueError, match="no psd"):
        model.to_spectrum(quantity="psd", freq_hz=np.arange(10.0), speed_rad_s=100.0)


# ------------------------------------------------------------------------------- gyro through the isolator


def test_isolated_gyro_lines_follow_eq_10_2_2_2_5_and_beat() -> None:
    model = IsolatedGyroLines(
        axis="Fx",
        unit="N",
        spin_rate_hz=(155.0, 156.0),
        imbalance_force_n=(0.02, 0.015),
        natural_freq_hz=60.0,
        damping_ratio=0.1,
        phase_rad=(0.3, 0.3),
    )
    r = np.array([155.0, 156.0]) / 60.0
    gain = np.sqrt((1 + (0.2 * r) ** 2) / ((1 - r**2) ** 2 + (0.2 * r) ** 2))
    lines = model.to_lines()
    np.testing.assert_allclose(lines.amplitude, np.array([0.02, 0.015]) * gain, rtol=1e-13)
    np.testing.assert_allclose(model.gain, gain, rtol=1e-13)
    assert model.peak_sum_n == pytest.approx(float(np.sum(lines.amplitude)), rel=1e-14)
    # 1 Hz beat: the sum swings between the difference and the sum of the two isolated lines
    series = model.to_time_series(fs_hz=40000.0, duration_s=2.0)
    assert float(np.max(np.abs(series.data))) == pytest.approx(model.peak_sum_n, rel=2e-3)
    same = IsolatedGyroLines.from_isolator(
        axis="Fx",
        spin_rate_hz=(155.0, 156.0),
        imbalance_force_n=(0.02, 0.015),
        mass_kg=0.8,
        stiffness_n_m=0.8 * (2 * math.pi * 60.0) ** 2,
        damping_n_s_m=2 * 0.1 * math.sqrt(0.8 * 0.8 * (2 * math.pi * 60.0) ** 2),
    )
    np.testing.assert_allclose(same.to_lines().amplitude, lines.amplitude, rtol=1e-12)
    with pytest.raises(ValueError, match=re.escape("damping_ratio=1.2 must be below 1")):
        IsolatedGyroLines(
            axis="Fx",
            unit="N",
            spin_rate_hz=(155.0,),
            imbalance_force_n=(0.1,),
            natural_freq_hz=60.0,
            damping_ratio=1.2,
        )
    with pytest.raises(ValueError, match="spin_rate_hz must be strictly increasing"):
        IsolatedGyroLines(
            axis="Fx",
            unit="N",
            spin_rate_hz=(156.0, 155.0),
            imbalance_force_n=(0.1, 0.1),
            natural_freq_hz=60.0,
            damping_ratio=0.1,
        )


# ----------------------------------------------------------------------------------------------- cryocooler


def test_cryocooler_residual_against_the_closed_form() -> None:
    m, c, k, force, f = 0.5, 20.0, 4e4, 30.0, 50.0
    dm, dk, df = 0.01, 300.0, 0.2
    model = CryocoolerPairModel(
        axis="Fz",
        unit="N",
        drive_freq_hz=f,
        mass_kg=m,
        damping_n_s_m=c,
        stiffness_n_m=k,
        force_amplitude_n=force,
        delta_mass_kg=dm,
        delta_stiffness_n_m=dk,
        delta_force_n=df,
    )
    w = 2 * math.pi * f

    def base_force(sign: float) -> complex:
        mm, kk, ff = m + sign * dm / 2, k + sign * dk / 2, force + sign * df / 2
        x = -1j * ff / (kk - mm * w**2 + 1j * w * c)  # F sin ωt = Re(−jF e^{jωt})
        return w**2 * mm * x  # −m ẍ = ω² m X

    residual = base_force(1.0) - base_force(-1.0)
    lines = model.to_lines()
    assert lines.freq_hz.tolist() == [f] and lines.labels == ("1f",)
    assert lines.amplitude[0] == pytest.approx(abs(residual), rel=1e-12)
    assert lines.phase_rad is not None
    assert math.remainder(
        lines.phase_rad[0] - (math.atan2(residual.imag, residual.real) + math.pi / 2), 2 * math.pi
    ) == pytest.approx(0.0, abs=1e-12)
    # identical mechanisms cancel completely; a cubic spring adds odd harmonics only
    balanced = CryocoolerPairModel.from_dict(
        {**model.to_dict(), "delta_mass_kg": 0.0, "delta_stiffness_n_m": 0.0, "delta_force_n": 0.0}
    )
    assert balanced.to_lines().freq_hz.size == 0
    cubic = CryocoolerPairModel.from_dict({**model.to_dict(), "cubic_stiffness_n_m3": 1e9, "n_harmonics": 5})
    assert cubic.to_lines().labels == ("1f", "3f", "5f")
    with pytest.raises(
        ValueError, match=re.escape("delta_mass_kg=1.0 leaves one mechanism with mass_kg <= 0")
    ):
        CryocoolerPairModel.from_dict({**model.to_dict(), "delta_mass_kg": 1.0})
    with pytest.raises(ValueError, match="phase_seed does not apply"):
        model.to_time_series(fs_hz=1000.0, duration_s=0.1, phase_seed=1)


# -------------------------------------------------------------------------------------------------- stepper


def _torque_per_command(freq_hz: np.ndarray) -> np.ndarray:  # type: ignore[type-arg]
    """Interface torque per unit commanded motor angle of the linear drive (k_e constant)."""
    w = 2 * math.pi * freq_hz
    n, k_e = STEPPER["gear_ratio"], STEPPER["energized_stiffness_n_m_rad"]
    zg = STEPPER["gear_stiffness_n_m_rad"] + 1j * w * STEPPER["gear_damping_n_m_s_rad"]
    jm, jl = STEPPER["motor_inertia_kg_m2"], STEPPER["load_inertia_kg_m2"]
    a11 = -(w**2) * jm + 1j * w * STEPPER["motor_damping_n_m_s_rad"] + k_e + zg / n**2
    a12 = -zg / n
    a22 = -(w**2) * jl + zg
    det = a11 * a22 - a12 * a12
    return w**2 * (jm * k_e * a22 / det + jl * (-a12 * k_e / det))  # type: ignore[no-any-return]


def test_stepper_slew_lines_at_pulse_rate_multiples_match_the_transfer_function() -> None:
    model = StepperDriveModel(**STEPPER)
    lines = model.to_lines(f_max_hz=200.0)
    rate = 1 / 0.0156
    np.testing.assert_allclose(lines.freq_hz, rate * np.array([1, 2, 3]), rtol=1e-13)  # 64, 128, 192 Hz
    # the staircase command is a ramp plus step·Σ sin(2πnt/T)/(πn): line n = |H(nω)|·step/(πn)
    n = np.array([1, 2, 3])
    expected = np.abs(_torque_per_command(lines.freq_hz)) * STEPPER["step_angle_rad"] / (math.pi * n)
    np.testing.assert_allclose(lines.amplitude, expected, rtol=1e-4)
    assert abs(lines.dc_value) < 1e-4 * float(lines.amplitude[0])  # settled: no mean torque


def test_stepper_torque_pulses_give_the_rectangle_lines_and_the_mean_reaction() -> None:
    # no gear reduction and nothing to the housing: the interface torque is exactly −T_em, a rectangular
    # pulse train of height T_p, width w, period T — lines 2T_p|sin(πnw/T)|/(πn), mean −T_p·w/T
    tp, width, rate = 0.05, 0.0041, 1 / 0.0137
    model = StepperDriveModel(
        **{
            **STEPPER,
            "motor_model": "torque_pulse",
            "pulse_torque_n_m": tp,
            "pulse_width_s": width,
            "pulse_rate_hz": rate,
            "gear_ratio": 1.0,
            "motor_damping_n_m_s_rad": 0.0,
            "settle_s": 0.5,
        }
    )
    lines = model.to_lines(f_max_hz=400.0)
    n = np.arange(1, lines.freq_hz.size + 1)
    expected = 2 * tp * np.abs(np.sin(math.pi * n * width * rate)) / (math.pi * n)
    np.testing.assert_allclose(lines.amplitude, expected, rtol=1.5e-3)  # aliasing ≈ 0.1 % at the top line
    assert lines.dc_value == pytest.approx(-tp * width * rate, rel=1e-8)  # pulse edges rounded to 1 ps
    series = model.to_time_series(fs_hz=3000.0, duration_s=0.2)
    direct = stepper_response(
        pulse_train(3000.0, 0.2, pulse_rate_hz=rate, pulse_width_s=width), model.gear(), model.motor()
    )
    np.testing.assert_array_equal(series.data, direct.interface_torque_n_m)
    spectrum = model.to_spectrum(quantity="narrowband_rms", freq_hz=np.arange(0.0, 300.0, 0.5))
    rms = model.to_lines(quantity="line_rms", f_max_hz=299.5)  # the grid's top sets the simulation rate
    k = round(float(rms.freq_hz[0]) / 0.5)
    assert spectrum.value[k] == pytest.approx(rms.amplitude[0], rel=1e-12)
    assert np.count_nonzero(spectrum.value) == rms.freq_hz.size


def test_stepper_validation_names_the_field() -> None:
    with pytest.raises(ValueError, match=re.escape("pulse_width_s=0.02 exceeds the pulse spacing")):
        StepperDriveModel(**{**STEPPER, "pulse_width_s": 0.02})
    with pytest.raises(ValueError, match=re.escape("step_angle_rad=0.0 must be")):
        StepperDriveModel(**{**STEPPER, "step_angle_rad": 0.0})
    with pytest.raises(ValueError, match="f_max_hz is required"):
        StepperDriveModel(**STEPPER).to_lines()
    with pytest.raises(ValueError, match="unit='N' must be 'N m'"):
        StepperDriveModel(**{**STEPPER, "unit": "N"})
