"""Reaction-wheel science: bearings, imbalance, harmonic model identification, App. V dynamics,
loss torque and zero crossing (manual §10.1, App. V)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate, signal

from dmhub.science.dynamics.isolator import transmissibility
from dmhub.science.dynamics.wheel import (
    KG_M2_TO_G_CM2,
    KG_M_TO_G_CM,
    BearingGeometry,
    HarmonicTable,
    WheelStructure,
    bearing_frequencies,
    campbell_diagram,
    fit_harmonic_model,
    harmonic_amplification,
    imbalance_from_1n_lines,
    line_band_power,
    loss_torque_from_tach,
    radial_gain,
    rocking_gain,
    transmitted_lines,
    whirl_frequencies,
    zero_crossing_torque,
)
from dmhub.science.synth import (
    BearingLine,
    StructuralMode,
    WheelSynthSpec,
    synth_wheel_campaign,
)
from dmhub.science.units import RAD_S_PER_RPM

# ------------------------------------------------------------------------------------------------
# bearings
# ------------------------------------------------------------------------------------------------


def test_bearing_frequencies_hand_computed_inner_ring() -> None:
    # D_w = 8 mm, D_pw = 40 mm, α = 0 → γ = 0.2; Z = 10, n = 50 Hz
    geometry = BearingGeometry(
        ball_diameter_m=8e-3, pitch_diameter_m=40e-3, contact_angle_rad=0.0, n_balls=10
    )
    result = bearing_frequencies(50.0, geometry, rotating_ring="inner")
    assert result.gamma == pytest.approx(0.2, rel=1e-15)
    assert result.cage_hz == pytest.approx(0.4 * 50.0, rel=1e-14)  # (1 − γ)/2·n
    assert result.ball_spin_hz == pytest.approx(2.5 * 0.96 * 50.0, rel=1e-14)  # D_pw/(2D_w)(1 − γ²)n = 120
    assert result.ball_defect_hz == pytest.approx(240.0, rel=1e-14)
    assert result.outer_race_hz == pytest.approx(200.0, rel=1e-14)  # Z·FTF
    assert result.inner_race_hz == pytest.approx(300.0, rel=1e-14)  # Z·(n − FTF)


def test_bearing_frequencies_hand_computed_outer_ring() -> None:
    geometry = BearingGeometry(
        ball_diameter_m=8e-3, pitch_diameter_m=40e-3, contact_angle_rad=0.0, n_balls=10
    )
    result = bearing_frequencies(50.0, geometry, rotating_ring="outer")
    assert result.cage_hz == pytest.approx(0.6 * 50.0, rel=1e-14)  # (1 + γ)/2·n, the "≈ 0.6 n" of §7.2.2.2
    assert result.ball_spin_hz == pytest.approx(120.0, rel=1e-14)
    assert result.outer_race_hz == pytest.approx(10 * (50.0 - 30.0), rel=1e-14)  # balls over the turning ring
    assert result.inner_race_hz == pytest.approx(10 * 30.0, rel=1e-14)  # fixed inner race: Z·FTF
    assert result.orders()["cage"] == pytest.approx(0.6, rel=1e-14)


def test_bearing_ball_defect_matches_seed_form_with_contact_angle() -> None:
    # seed eq. 10.1.2-2: S_b = (1/γ − γ)·n/2·cos α × 2
    alpha = math.radians(20.0)
    geometry = BearingGeometry(7.144e-3, 35e-3, alpha, 11)
    n = 4000.0 / 60.0
    result = bearing_frequencies(n, geometry)
    g = 7.144 * math.cos(alpha) / 35.0
    assert result.ball_defect_hz == pytest.approx((1 / g - g) * n / 2 * math.cos(alpha) * 2, rel=1e-13)
    assert result.outer_race_hz + result.inner_race_hz == pytest.approx(11 * n, rel=1e-13)


def test_bearing_geometry_validation() -> None:
    with pytest.raises(ValueError, match="ball_diameter_m"):
        BearingGeometry(ball_diameter_m=50e-3, pitch_diameter_m=40e-3, contact_angle_rad=0.0, n_balls=10)
    with pytest.raises(ValueError, match="rotating_ring"):
        bearing_frequencies(10.0, BearingGeometry(8e-3, 40e-3, 0.0, 10), rotating_ring="cage")  # type: ignore[arg-type]


# ------------------------------------------------------------------------------------------------
# harmonic table
# ------------------------------------------------------------------------------------------------


def test_harmonic_table_speed_unit_conversion_is_two_pi_squared() -> None:
    table = HarmonicTable("Fx", "N", h=np.array([1.0, 2.5]), coefficient=np.array([5e-6, 1e-7]))
    in_hz = table.in_speed_unit("Hz")
    assert in_hz.coefficient_unit == "N/Hz^2" and table.coefficient_unit == "kg m"
    np.testing.assert_allclose(in_hz.coefficient, table.coefficient * (2 * math.pi) ** 2, rtol=1e-15)
    omega = 3000.0 * RAD_S_PER_RPM
    np.testing.assert_allclose(in_hz.amplitude(omega), table.amplitude(omega), rtol=1e-14)
    np.testing.assert_allclose(table.amplitude(omega), [5e-6 * omega**2, 1e-7 * omega**2], rtol=1e-15)
    np.testing.assert_allclose(in_hz.in_speed_unit("rad/s").coefficient, table.coefficient, rtol=1e-15)


def test_harmonic_table_time_series_recovers_amplitudes_and_phases() -> None:
    # Ω = 2π·10 rad/s, fs = 1000 Hz, 1 s: every line sits on an FFT bin
    omega = 2 * math.pi * 10.0
    table = HarmonicTable(
        "Mz",
        "N m",
        h=np.array([1.0, 3.0, 4.5]),
        coefficient=np.array([1e-4, 2e-5, 5e-6]),
        phase_rad=np.array([0.3, -1.0, 2.0]),
    )
    series = table.time_series(omega, fs_hz=1000.0, n_samples=1000)
    spectrum = np.fft.rfft(series.data) / 500.0
    for h, a, p in zip(table.h, table.amplitude(omega), table.phase_rad, strict=True):  # type: ignore[arg-type]
        k = round(h * 10.0)
        assert abs(spectrum[k]) == pytest.approx(a, rel=1e-12)
        # a·sin(ωt + φ) has FFT coefficient a·e^{j(φ − π/2)}
        assert np.angle(spectrum[k] * np.exp(-1j * (p - math.pi / 2))) == pytest.approx(0.0, abs=1e-10)


def test_harmonic_table_random_phases_are_recorded_and_reproducible() -> None:
    table = HarmonicTable("Fx", "N", h=np.array([1.0, 2.0]), coefficient=np.array([1e-6, 1e-7]))
    with pytest.raises(ValueError, match="phase_seed"):
        table.time_series(100.0, fs_hz=1000.0, n_samples=10)
    first = table.time_series(100.0, fs_hz=1000.0, n_samples=100, phase_seed=42)
    second = table.time_series(100.0, fs_hz=1000.0, n_samples=100, phase_seed=42)
    assert first.phase_seed == 42
    np.testing.assert_array_equal(first.data, second.data)
    lines = table.line_spectrum(100.0)
    assert np.all(np.isnan(lines.phase_rad))
    np.testing.assert_allclose(lines.freq_hz, table.h * 100.0 / (2 * math.pi))


@settings(max_examples=30, deadline=None)
@given(
    offset=st.floats(min_value=-0.5, max_value=0.5),
    amplitude=st.floats(min_value=1e-3, max_value=10.0),
)
def test_line_band_power_of_a_sine_is_half_the_square(offset: float, amplitude: float) -> None:
    fs, nperseg = 1000.0, 1000
    f0 = 100.0 + offset
    t = np.arange(20000) / fs
    x = amplitude * np.sin(2 * math.pi * f0 * t + 0.7)
    freq, psd = signal.welch(x, fs=fs, nperseg=nperseg, window="hann", detrend=False)
    power = line_band_power(freq, psd, f0, df_hz=fs / nperseg, half_width_bins=3, floor_half_width_bins=None)
    assert float(power) == pytest.approx(amplitude**2 / 2, rel=2e-4)


# ------------------------------------------------------------------------------------------------
# identification from a synthetic waterfall
# ------------------------------------------------------------------------------------------------

MODE_HZ = 150.0
FS = 3000.0
SEGMENT = 6000  # 2 s segments, Δf = 0.5 Hz


def _truth_spec() -> WheelSynthSpec:
    return WheelSynthSpec(
        harmonics=(
            HarmonicTable("Fx", "N", h=np.array([2.0, 3.0, 4.7]), coefficient=np.array([3e-7, 1.5e-7, 8e-8])),
            HarmonicTable("Fy", "N", h=np.array([2.0, 3.0, 4.7]), coefficient=np.array([3e-7, 1.5e-7, 8e-8])),
            HarmonicTable("Mx", "N m", h=np.array([2.0, 3.3]), coefficient=np.array([6e-8, 3e-8])),
            HarmonicTable("My", "N m", h=np.array([2.0, 3.3]), coefficient=np.array([6e-8, 3e-8])),
        ),
        static_imbalance_kg_m=5e-6,
        dynamic_imbalance_kg_m2=8e-7,
        bearing=BearingGeometry(7.144e-3, 35e-3, math.radians(15.0), 11),
        bearing_lines=(BearingLine("cage", {"Fx": 4e-7, "Fy": 4e-7, "Mx": 5e-8, "My": 5e-8}),),
        structural_modes=(StructuralMode(MODE_HZ, 0.005, peak_gain=5.0),),
        sensor_noise_rms=(1e-3, 1e-3, 1e-3, 1e-4, 1e-4, 1e-4),
        broadband_rms=(2e-3, 2e-3, 2e-3, 2e-4, 2e-4, 2e-4),
    )


@pytest.fixture(scope="module")
def waterfall() -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple]:  # type: ignore[type-arg]
    # 13 constant-speed runs 1000–4000 rpm; h = 3 crosses the 150 Hz mode at 3000 rpm
    speeds = np.linspace(1000.0, 4000.0, 13) * RAD_S_PER_RPM
    runs = synth_wheel_campaign(_truth_spec(), speeds, fs_hz=FS, duration_s=8.0, seed=7)
    data = np.stack([run.data for run in runs])
    freq, psd = signal.welch(data, fs=FS, nperseg=SEGMENT, window="hann", detrend=False, axis=-1)
    return speeds, freq, psd, runs


@pytest.mark.parametrize(
    ("row", "component", "unit"), [(0, "Fx", "N"), (1, "Fy", "N"), (3, "Mx", "N m"), (4, "My", "N m")]
)
def test_fit_recovers_harmonic_table(waterfall, row: int, component: str, unit: str) -> None:  # type: ignore[no-untyped-def]
    speeds, freq, psd, runs = waterfall
    result = fit_harmonic_model(
        speeds,
        freq,
        psd[:, row, :],
        df_hz=FS / SEGMENT,
        component=component,
        unit=unit,
        mode_freq_hz=[MODE_HZ],
        mode_tolerance=0.15,
    )
    truth = runs[0].truth_for(component)
    assert result.table.h.size == truth.h.size, (result.table.h, truth.h)  # nothing missed, nothing spurious
    for h_true, c_true in zip(truth.h, truth.coefficient, strict=True):
        i = int(np.argmin(np.abs(result.table.h - h_true)))
        assert abs(result.table.h[i] - h_true) < 0.005
        assert result.table.coefficient[i] == pytest.approx(c_true, rel=0.03)
    assert result.table.coefficient_unit == ("kg m" if unit == "N" else "kg m^2")
    crossing = result.harmonics[int(np.argmin(np.abs(result.table.h - 3.0)))] if unit == "N" else None
    if crossing is not None:
        # the run at 3000 rpm puts h = 3 on the mode and is excluded from the amplitude fit
        assert np.any(np.isclose(crossing.excluded_speed_rad_s, 3000.0 * RAD_S_PER_RPM))


def test_fit_without_mode_exclusion_is_biased_at_the_crossing(waterfall) -> None:  # type: ignore[no-untyped-def]
    speeds, freq, psd, _ = waterfall
    result = fit_harmonic_model(speeds, freq, psd[:, 0, :], df_hz=FS / SEGMENT, component="Fx", unit="N")
    i = int(np.argmin(np.abs(result.table.h - 3.0)))
    assert result.table.coefficient[i] > 1.2 * 1.5e-7  # the resonance inflates C when not excluded


def test_imbalance_from_1n_lines_of_the_waterfall(waterfall) -> None:  # type: ignore[no-untyped-def]
    speeds, freq, psd, _ = waterfall
    df = FS / SEGMENT
    # 1N amplitudes from the band power at f = Ω/2π of every run
    f1 = speeds / (2 * math.pi)
    force = np.sqrt(2 * line_band_power(freq, psd[:, 0, :], f1, df_hz=df))
    torque = np.sqrt(2 * line_band_power(freq, psd[:, 3, :], f1, df_hz=df))
    result = imbalance_from_1n_lines(speeds, force_amplitude_n=force, torque_amplitude_n_m=torque)
    assert result.static_kg_m == pytest.approx(5e-6, rel=0.02)
    assert result.dynamic_kg_m2 == pytest.approx(8e-7, rel=0.02)
    assert result.static_g_cm == pytest.approx(result.static_kg_m * KG_M_TO_G_CM)  # type: ignore[operator]
    assert result.dynamic_g_cm2 == pytest.approx(0.8e-6 * KG_M2_TO_G_CM2, rel=0.02)  # 8 g cm²


def test_imbalance_least_squares_through_origin_hand_case() -> None:
    speeds = np.array([100.0, 200.0, 300.0])
    amplitude = 2e-6 * speeds**2 + np.array([1e-4, -1e-4, 0.0])
    result = imbalance_from_1n_lines(speeds, force_amplitude_n=amplitude)
    expected = float(np.sum(amplitude * speeds**2) / np.sum(speeds**4))
    assert result.static_kg_m == pytest.approx(expected, rel=1e-12)
    assert result.dynamic_kg_m2 is None
    with pytest.raises(ValueError, match="force_amplitude_n"):
        imbalance_from_1n_lines(speeds, force_amplitude_n=amplitude[:2])


def test_fit_validates_shapes() -> None:
    with pytest.raises(ValueError, match="psd has shape"):
        fit_harmonic_model(
            [100.0, 200.0], np.arange(16.0), np.ones((3, 16)), df_hz=1.0, component="Fx", unit="N"
        )


# ------------------------------------------------------------------------------------------------
# App. V analytical model
# ------------------------------------------------------------------------------------------------

WHEEL = WheelStructure(
    rotor_mass_kg=4.0,
    radial_stiffness_n_m=4.0 * (2 * math.pi * 400.0) ** 2,
    radial_damping_n_s_m=2 * 0.02 * 4.0 * 2 * math.pi * 400.0,
    i_rr_kg_m2=0.01,
    i_zz_kg_m2=0.018,
    rocking_stiffness_n_m_rad=0.01 * (2 * math.pi * 100.0) ** 2,
    rocking_damping_n_m_s_rad=2 * 0.03 * 0.01 * 2 * math.pi * 100.0,
)


@settings(max_examples=40, deadline=None)
@given(speed=st.floats(min_value=0.0, max_value=1000.0))
def test_whirl_identities(speed: float) -> None:
    whirl = whirl_frequencies(WHEEL, [speed])
    assert whirl.forward_rad_s[0] * whirl.backward_rad_s[0] == pytest.approx(
        WHEEL.rocking_stiffness_n_m_rad / WHEEL.i_rr_kg_m2, rel=1e-12
    )
    assert whirl.forward_rad_s[0] - whirl.backward_rad_s[0] == pytest.approx(
        speed * WHEEL.i_zz_kg_m2 / WHEEL.i_rr_kg_m2, rel=1e-9, abs=1e-9
    )


def test_whirl_frequencies_are_the_roots_of_the_characteristic_equation() -> None:
    # eq. V-8: (s² I_rr − jsΩI_zz + k)(s² I_rr + jsΩI_zz + k) = 0 with s = jω
    speeds = np.array([0.0, 100.0, 400.0, 800.0])
    whirl = whirl_frequencies(WHEEL, speeds)
    for omega, wf, wb in zip(speeds, whirl.forward_rad_s, whirl.backward_rad_s, strict=True):
        for w, sign in ((wf, -1.0), (wb, +1.0)):
            s = 1j * w
            factor = (
                s * s * WHEEL.i_rr_kg_m2
                + sign * 1j * s * omega * WHEEL.i_zz_kg_m2
                + WHEEL.rocking_stiffness_n_m_rad
            )
            assert abs(factor) < 1e-9 * WHEEL.rocking_stiffness_n_m_rad


def test_campbell_crossings_closed_form_against_numerical() -> None:
    speeds = np.linspace(1.0, 1200.0, 400)
    harmonics = [0.4, 1.0, 2.0, 3.0, 5.2]
    diagram = campbell_diagram(WHEEL, speeds, harmonics)
    ratio = WHEEL.i_zz_kg_m2 / WHEEL.i_rr_kg_m2  # 1.8
    w0 = WHEEL.rocking_freq_rad_s
    branches = {(c.h, c.branch): c for c in diagram.crossings}
    for h in harmonics:
        back = branches[(h, "backward")]
        assert back.speed_closed_form_rad_s == pytest.approx(w0 / math.sqrt(h * (h + ratio)), rel=1e-14)
        if h > ratio:
            fwd = branches[(h, "forward")]
            assert fwd.speed_closed_form_rad_s == pytest.approx(w0 / math.sqrt(h * (h - ratio)), rel=1e-14)
        else:
            assert (h, "forward") not in branches
        radial = branches[(h, "radial")]
        assert radial.speed_closed_form_rad_s == pytest.approx(WHEEL.radial_freq_rad_s / h, rel=1e-14)
    for crossing in diagram.crossings:
        inside = speeds[0] < crossing.speed_closed_form_rad_s < speeds[-1]
        if inside:
            assert crossing.speed_numerical_rad_s == pytest.approx(crossing.speed_closed_form_rad_s, rel=1e-9)
        else:
            assert math.isnan(crossing.speed_numerical_rad_s)
    # the backward crossing is where the ray meets the backward whirl branch
    back = branches[(2.0, "backward")]
    whirl = whirl_frequencies(WHEEL, [back.speed_closed_form_rad_s])
    assert 2.0 * back.speed_closed_form_rad_s == pytest.approx(whirl.backward_rad_s[0], rel=1e-12)
    np.testing.assert_allclose(diagram.rays_hz[1], speeds / (2 * math.pi))


def _steady_rocking_response(speed: float, freq_hz: float, tx: tuple[float, float], ty: tuple[float, float]):  # type: ignore[no-untyped-def]
    """Integrate eq. V-5 and return the phasors of the transmitted torques k_θ·θ + c_θ·θ̇ (x and y).

    tx, ty = (cos, sin) amplitudes of the applied torques."""
    w = 2 * math.pi * freq_hz
    i_rr, i_zz = WHEEL.i_rr_kg_m2, WHEEL.i_zz_kg_m2
    k, c = WHEEL.rocking_stiffness_n_m_rad, WHEEL.rocking_damping_n_m_s_rad

    def rhs(t: float, y: np.ndarray) -> np.ndarray:  # type: ignore[type-arg]
        th, ph, dth, dph = y
        t_x = tx[0] * math.cos(w * t) + tx[1] * math.sin(w * t)
        t_y = ty[0] * math.cos(w * t) + ty[1] * math.sin(w * t)
        ddth = (t_x - c * dth - speed * i_zz * dph - k * th) / i_rr
        ddph = (t_y - c * dph + speed * i_zz * dth - k * ph) / i_rr
        return np.array([dth, dph, ddth, ddph])

    decay = 2 * i_rr / c
    t_end = 25 * decay
    t_eval = np.linspace(t_end - 10 / freq_hz, t_end, 2001)
    sol = integrate.solve_ivp(
        rhs, (0.0, t_end), np.zeros(4), method="DOP853", rtol=1e-10, atol=1e-14, t_eval=t_eval
    )
    th, ph, dth, dph = sol.y
    out = []
    for series in (k * th + c * dth, k * ph + c * dph):
        basis = np.column_stack([np.cos(w * t_eval), np.sin(w * t_eval)])
        (a, b), *_ = np.linalg.lstsq(basis, series, rcond=None)
        out.append(complex(a, -b))  # a cos + b sin = Re((a − jb) e^{jωt})
    return out


@pytest.mark.parametrize("sense", ["forward", "backward"])
def test_rocking_gain_against_time_integration_of_eq_V5(sense: str) -> None:
    speed, freq = 300.0, 85.0  # between the whirl branches at this speed
    sign = 1.0 if sense == "forward" else -1.0
    # forward: T = (cos ωt, sin ωt); backward: (cos ωt, −sin ωt)
    x, y = _steady_rocking_response(speed, freq, (1.0, 0.0), (0.0, sign))
    gain = complex(rocking_gain(WHEEL, freq, speed, sense=sense))  # type: ignore[arg-type]
    assert x == pytest.approx(gain * 1.0, rel=1e-6)
    assert y == pytest.approx(gain * (-1j * sign), rel=1e-6)


def test_planar_rocking_transfer_against_time_integration() -> None:
    speed, freq = 300.0, 120.0
    x, y = _steady_rocking_response(speed, freq, (1.0, 0.0), (0.0, 0.0))
    amp = harmonic_amplification(WHEEL, freq * 2 * math.pi / speed, speed)
    assert x == pytest.approx(complex(amp.planar_direct_gain), rel=1e-6)
    assert y == pytest.approx(complex(amp.planar_cross_gain), rel=1e-6)
    assert abs(complex(amp.planar_cross_gain)) > 0.01  # gyroscopic coupling moves torque to the other axis


def test_rocking_gain_peaks_at_the_whirl_frequency() -> None:
    speed = 400.0
    whirl = whirl_frequencies(WHEEL, [speed])
    freq = np.linspace(20.0, 300.0, 200001)
    for sense, expected in (("forward", whirl.forward_hz[0]), ("backward", whirl.backward_hz[0])):
        gain = np.abs(rocking_gain(WHEEL, freq, speed, sense=sense))  # type: ignore[arg-type]
        assert freq[int(np.argmax(gain))] == pytest.approx(expected, rel=2e-3)


def test_radial_gain_is_the_isolator_transmissibility() -> None:
    freq = np.linspace(1.0, 2000.0, 500)
    zeta = WHEEL.radial_damping_n_s_m / (2 * math.sqrt(WHEEL.radial_stiffness_n_m * WHEEL.rotor_mass_kg))
    expected = transmissibility(
        freq, natural_freq_hz=WHEEL.radial_freq_rad_s / (2 * math.pi), damping_ratio=zeta
    )
    np.testing.assert_allclose(np.abs(radial_gain(WHEEL, freq)), expected, rtol=1e-12)
    spring_only = radial_gain(WHEEL, freq, transmitted="spring_only")  # eq. V-17: F = k x
    r = freq / (WHEEL.radial_freq_rad_s / (2 * math.pi))
    np.testing.assert_allclose(
        np.abs(spring_only), 1 / np.sqrt((1 - r**2) ** 2 + (2 * zeta * r) ** 2), rtol=1e-12
    )


def test_transmitted_lines_of_rotating_and_planar_excitation() -> None:
    table = HarmonicTable(
        "Mx",
        "N m",
        h=np.array([1.0, 2.0]),
        coefficient=np.array([8e-7, 5e-8]),
        phase_rad=np.array([0.0, 1.0]),
    )
    speed = 250.0
    lines = transmitted_lines(WHEEL, table, speed, mode="rocking", sense="forward")
    gain = rocking_gain(WHEEL, table.h * speed / (2 * math.pi), speed, sense="forward")
    np.testing.assert_allclose(lines.x_amplitude, table.amplitude(speed) * np.abs(gain), rtol=1e-12)
    np.testing.assert_allclose(lines.y_amplitude, lines.x_amplitude, rtol=1e-12)  # still circular
    np.testing.assert_allclose(
        np.mod(lines.x_phase_rad - lines.y_phase_rad, 2 * math.pi), math.pi / 2, rtol=1e-12
    )  # y lags x by 90°: forward
    planar = transmitted_lines(WHEEL, table, speed, mode="rocking", sense="planar")
    amp = harmonic_amplification(WHEEL, table.h, speed)
    np.testing.assert_allclose(
        planar.y_amplitude, table.amplitude(speed) * np.abs(amp.planar_cross_gain), rtol=1e-12
    )
    radial = transmitted_lines(WHEEL, table, speed, mode="radial", sense="planar")
    np.testing.assert_allclose(radial.y_amplitude, 0.0, atol=0.0)


# ------------------------------------------------------------------------------------------------
# loss torque from tach pulses, zero crossing
# ------------------------------------------------------------------------------------------------


def _tach_pulses(
    omega0: float,
    d_omega: float,
    f_var: float,
    pulses_per_rev: int,
    duration: float,
    spacing_error: np.ndarray | None = None,
) -> np.ndarray:  # type: ignore[type-arg]
    """Times at which θ(t) = ω0 t − Δω/(2πf)(cos 2πft − 1) passes the pulse angles 2πk/P (+ errors)."""
    n = int(omega0 * duration / (2 * math.pi) * pulses_per_rev)
    angles = 2 * math.pi * np.arange(1, n) / pulses_per_rev
    if spacing_error is not None:
        angles = angles + spacing_error[np.arange(1, n) % pulses_per_rev]
    a = d_omega / (2 * math.pi * f_var)
    t = angles / omega0
    for _ in range(6):  # Newton on θ(t) − angle
        theta = omega0 * t - a * (np.cos(2 * math.pi * f_var * t) - 1.0)
        omega = omega0 + d_omega * np.sin(2 * math.pi * f_var * t)
        t = t - (theta - angles) / omega
    return t


@pytest.mark.parametrize("with_encoder_error", [False, True])
def test_loss_torque_from_tach_recovers_sinusoidal_speed_variation(with_encoder_error: bool) -> None:
    omega0, d_omega, f_var, p, i_zz = 3000 * RAD_S_PER_RPM, 0.02, 1.0, 64, 0.05
    error = np.random.default_rng(3).normal(0.0, 2e-3, p) if with_encoder_error else None
    pulses = _tach_pulses(omega0, d_omega, f_var, p, 60.0, error)
    # the 0.2 Hz band edge rings for ~2 of its periods: trim 12 s at each end of the 60 s record
    result = loss_torque_from_tach(
        pulses, pulses_per_rev=p, i_zz_kg_m2=i_zz, band_hz=(0.2, 10.0), edge_trim_s=12.0
    )
    t_rev = 2 * math.pi / omega0
    # ΔT = I_zz·dω/dt = I_zz·Δω·2πf·cos(2πft), attenuated by the one-revolution average sinc(f·T_rev)
    # (0.07 %) and the central difference at 50 Hz sampling (0.26 %)
    amplitude = i_zz * d_omega * 2 * math.pi * f_var * np.sinc(f_var * t_rev)
    assert result.max_minus_min_n_m == pytest.approx(2 * amplitude, rel=1e-2)
    expected = amplitude * np.cos(2 * math.pi * f_var * result.time_s)
    assert np.max(np.abs(result.torque_n_m - expected)) < 1e-2 * amplitude
    k = int(np.argmax(result.amplitude_n_m))
    assert result.freq_hz[k] == pytest.approx(f_var, abs=result.freq_hz[1])
    assert 0.84 * amplitude < result.amplitude_n_m[k] <= 1.01 * amplitude  # Hann scalloping ≤ 15 %
    assert result.mean_speed_rad_s == pytest.approx(omega0, rel=1e-6)
    assert result.fs_hz == pytest.approx(omega0 / (2 * math.pi), rel=1e-6)  # once per revolution


def test_loss_torque_validates_band() -> None:
    pulses = _tach_pulses(100.0, 0.0, 1.0, 8, 5.0)
    with pytest.raises(ValueError, match="band_hz"):
        loss_torque_from_tach(pulses, pulses_per_rev=8, i_zz_kg_m2=0.01, band_hz=(0.1, 100.0))


def test_zero_crossing_step_and_ripple() -> None:
    fs = 1000.0
    t = np.arange(10000) / fs
    speed = -5.0 + 1.0 * t  # through zero at t = 5 s
    t_motor, t_friction, ripple = 0.01, 2e-3, 5e-4
    rng = np.random.default_rng(0)
    torque = (
        t_motor
        - t_friction * np.sign(speed)
        + ripple * np.sin(2 * math.pi * 20.0 * t)
        + rng.normal(0, 1e-6, t.size)
    )
    result = zero_crossing_torque(torque, speed, fs, window_rad_s=2.0)
    assert result.crossing_time_s == pytest.approx(5.0, abs=1.5 / fs)
    assert result.step_n_m == pytest.approx(-2 * t_friction, rel=2e-3)
    assert result.ripple_before_p_p_n_m == pytest.approx(2 * ripple, rel=2e-2)
    assert result.ripple_after_p_p_n_m == pytest.approx(2 * ripple, rel=2e-2)
    assert result.max_minus_min_n_m == pytest.approx(2 * ripple + 2 * t_friction, rel=1e-2)
    filtered = zero_crossing_torque(torque, speed, fs, window_rad_s=2.0, exclude_rad_s=0.5, lowpass_hz=5.0)
    assert filtered.ripple_after_p_p_n_m < 0.1 * result.ripple_after_p_p_n_m  # 20 Hz ripple removed
    assert filtered.step_n_m == pytest.approx(-2 * t_friction, rel=2e-3)
    with pytest.raises(ValueError, match="never crosses zero"):
        zero_crossing_torque(torque, np.abs(speed) + 1.0, fs, window_rad_s=2.0)
