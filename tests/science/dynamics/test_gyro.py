"""ETG (NAL TM-568) nonlinear equations, Craig's linear solution, E_s and the Lagrangian model.

The fast tests check the equations themselves (transcription against Euler's equations, the
Lagrangian against finite differences, the closed-form Craig solution against ``solve_ivp``, the
tuning speed, the angle conversions, conservation of the Jacobi integral).  The ``slow`` tests
reproduce the memo's findings with 2 s simulations (about a second each) and record where they do not
reproduce.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Literal

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from dmhub.science.dynamics.gyro import (
    CaseVibration,
    EtgParameters,
    HingeState,
    case_frame_angles,
    craig_error,
    craig_linear_system,
    craig_response,
    drift_free_speed_rad_s,
    equations_of_motion,
    initial_state,
    memo_accelerations,
    shaft_angular_velocity,
    simulate_etg,
    tuning_speed_rad_s,
    validity_map,
)

TABLE1 = EtgParameters.table1()
N_TUNED = tuning_speed_rad_s(TABLE1)
DEG = math.pi / 180.0
AT_REST = CaseVibration(0.0, 1.0)

# A deliberately asymmetric, damped and dragged gyro for the algebraic identities.
ASYMMETRIC = EtgParameters(
    rotor_a_nms2=5.0e-5,
    rotor_b_nms2=6.0e-5,
    rotor_c_nms2=9.5e-5,
    gimbal_a1_nms2=4.0e-7,
    gimbal_b1_nms2=3.5e-7,
    gimbal_c1_nms2=5.5e-7,
    stiffness_x1_nm_per_rad=0.07,
    stiffness_y1_nm_per_rad=0.09,
    damping_x1_nms=1e-6,
    damping_y1_nms=2e-6,
    damping_rotor_case_nms=5e-7,
    drag_torque_nm=-3e-5,
)
ASYMMETRIC_NO_DRAG = dataclasses.replace(ASYMMETRIC, drag_torque_nm=0.0)


@functools.cache
def es_percent(
    amplitude_deg: float,
    frequency_hz: float,
    beta_deg: float = 0.0,
    *,
    start: str = "inertially_fixed",
    reference: str = "memo",
    phase_rad: float = 0.0,
    case_angles: str = "eq_2_23",
) -> float:
    vibration = CaseVibration(amplitude_deg * DEG, frequency_hz, beta_deg * DEG, phase_rad)
    result = craig_error(
        TABLE1,
        vibration,
        start=start,  # type: ignore[arg-type]
        reference=reference,  # type: ignore[arg-type]
        case_angles=case_angles,  # type: ignore[arg-type]
    )
    return result.error_percent


def _loglog_slope(amplitudes_deg: list[float], values: list[float]) -> float:
    return float(np.polyfit(np.log(amplitudes_deg), np.log(values), 1)[0])


# ---------------------------------------------------------------------------------------------------
# parameters and validation
# ---------------------------------------------------------------------------------------------------


def test_table1_constants() -> None:
    p = TABLE1
    assert (p.rotor_a_nms2, p.rotor_b_nms2, p.rotor_c_nms2) == (5.71933e-5, 5.71933e-5, 10.60356e-5)
    assert (p.gimbal_a1_nms2, p.gimbal_b1_nms2, p.gimbal_c1_nms2) == (3.898967e-7, 3.898967e-7, 5.906e-7)
    assert p.stiffness_x1_nm_per_rad == p.stiffness_y1_nm_per_rad == 7.94867e-2
    assert p.damping_x1_nms == p.damping_y1_nms == p.damping_rotor_case_nms == p.drag_torque_nm == 0.0
    assert p.gimbal_count == 1
    with pytest.raises(AttributeError):
        p.rotor_a_nms2 = 1.0  # type: ignore[misc]


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("rotor_c_nms2", -1.0),
        ("stiffness_x1_nm_per_rad", 0.0),
        ("damping_x1_nms", -1e-9),
        ("gimbal_count", 2),
    ],
)
def test_parameters_reject_bad_values(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=field):
        dataclasses.replace(TABLE1, **{field: value})  # type: ignore[arg-type]


def test_vibration_and_simulation_validation() -> None:
    with pytest.raises(ValueError, match="frequency_hz"):
        CaseVibration(0.1, 0.0)
    with pytest.raises(ValueError, match="amplitude_rad"):
        CaseVibration(-0.1, 1.0)
    vib = CaseVibration(0.01, 1.0)
    with pytest.raises(ValueError, match="sample_interval_s"):
        simulate_etg(TABLE1, vib, duration_s=0.01, sample_interval_s=0.003)
    with pytest.raises(ValueError, match="rtol"):
        simulate_etg(TABLE1, vib, duration_s=0.01, rtol=0.1)
    with pytest.raises(ValueError, match="model"):
        simulate_etg(TABLE1, vib, duration_s=0.01, model="euler")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="spin_rad_s"):
        simulate_etg(TABLE1, vib, duration_s=0.01, spin_rad_s=-1.0)
    with pytest.raises(ValueError, match="amplitude_rad"):
        craig_error(TABLE1, AT_REST, duration_s=0.01)


# ---------------------------------------------------------------------------------------------------
# tuning speed
# ---------------------------------------------------------------------------------------------------


def test_tuning_speed_table1_value() -> None:
    # (K_x1 + K_y1) / (A1 + B1 - C1) = 0.1589734 / 1.891934e-7 by hand.
    assert math.isclose(N_TUNED**2, 0.1589734 / 1.891934e-7, rel_tol=1e-14)
    assert math.isclose(N_TUNED, 916.662026, rel_tol=1e-8)
    assert N_TUNED / (2 * math.pi) == pytest.approx(145.8913, rel=1e-6)
    assert TABLE1.tuning_speed_rad_s() == N_TUNED


def test_tuning_speed_requires_a_softening_gimbal() -> None:
    stiff_gimbal = dataclasses.replace(TABLE1, gimbal_c1_nms2=8e-7)
    with pytest.raises(ValueError, match="A1 \\+ B1 - C1"):
        tuning_speed_rad_s(stiff_gimbal)


def _averaged_case_frame_stiffness(params: EtgParameters, spin: float) -> np.ndarray:
    """Mean over one spin period of K_c(t); 64 equispaced samples average trig terms up to 4N exactly."""
    system = craig_linear_system(params, spin_rad_s=spin)
    times = np.arange(64) * (2 * math.pi / spin) / 64
    return np.asarray(np.mean([system.case_frame_matrices(float(t))[2] for t in times], axis=0))


@pytest.mark.parametrize("params", [TABLE1, ASYMMETRIC_NO_DRAG])
def test_averaged_case_frame_stiffness_vanishes_only_at_tuning_speed(params: EtgParameters) -> None:
    """Derivation check: the rotor terms cancel for any A, B, C; what is left is K_avg of the docstring."""
    n_t = tuning_speed_rad_s(params)
    k_scale = params.stiffness_x1_nm_per_rad
    assert np.max(np.abs(_averaged_case_frame_stiffness(params, n_t)[[0, 1], [0, 1]])) < 1e-11 * k_scale
    softening = params.gimbal_a1_nms2 + params.gimbal_b1_nms2 - params.gimbal_c1_nms2
    for spin in (0.9 * n_t, 1.05 * n_t):
        k_avg = _averaged_case_frame_stiffness(params, spin)
        expected = 0.5 * (
            params.stiffness_x1_nm_per_rad + params.stiffness_y1_nm_per_rad - softening * spin**2
        )
        np.testing.assert_allclose(np.diag(k_avg), [expected, expected], rtol=1e-9)
    root = brentq(lambda s: _averaged_case_frame_stiffness(params, s)[0, 0], 0.5 * n_t, 2.0 * n_t, xtol=1e-12)
    assert root == pytest.approx(n_t, rel=1e-10)


def _precession_rate(spin: float, tilt_rad: float = 1.0 * DEG) -> float:
    """Mean rate of arg(Theta_X + j Theta_Y) of a rotor started inertially fixed, tilted about X."""
    start = HingeState(tilt_rad, 0.0, 0.0, -spin * tilt_rad)  # linear kinematics: omega_xr = omega_yr = 0
    response = craig_response(TABLE1, AT_REST, start=start, spin_rad_s=spin, duration_s=2.0)
    phase = np.unwrap(np.angle(response.theta_case_x_rad + 1j * response.theta_case_y_rad))
    return float(np.polyfit(response.time_s, phase, 1)[0])


def test_drift_under_constant_tilt_vanishes_at_drift_free_speed_near_tuning() -> None:
    """With the twice-spin-frequency terms kept, the drift-free speed is 0.285 % above the averaged one.

    Off tuning, the drift rate changes as the averaged theory says (-K_avg / ((C + A1) N)); at the
    formula speed a residual drift of -4.6e-3 rad/s is left by the single gimbal's 2N terms, and it
    vanishes at :func:`drift_free_speed_rad_s`, where the shaft-frame system has the eigenvalue jN.
    """
    n_star = drift_free_speed_rad_s(TABLE1)
    assert n_star / N_TUNED - 1.0 == pytest.approx(0.002844, abs=2e-5)
    eigvals = np.linalg.eigvals(craig_linear_system(TABLE1, spin_rad_s=n_star).state_matrix())
    assert np.min(np.abs(np.abs(eigvals.imag) - n_star)) < 1e-9 * n_star
    rate_star = _precession_rate(n_star)
    rate_tuned = _precession_rate(N_TUNED)
    gimbal_offset = np.min(
        np.abs(np.abs(np.linalg.eigvals(craig_linear_system(TABLE1).state_matrix()).imag) - N_TUNED)
    )
    assert abs(rate_tuned) == pytest.approx(gimbal_offset, rel=0.01)
    softening = TABLE1.gimbal_a1_nms2 + TABLE1.gimbal_b1_nms2 - TABLE1.gimbal_c1_nms2
    for factor in (0.98, 1.02):
        spin = factor * N_TUNED
        k_avg = 0.5 * (2 * TABLE1.stiffness_x1_nm_per_rad - softening * spin**2)
        predicted = -k_avg / ((TABLE1.rotor_c_nms2 + TABLE1.gimbal_a1_nms2) * spin)
        rate = _precession_rate(spin)
        assert rate - rate_tuned == pytest.approx(predicted, rel=0.02)
        assert abs(rate_star) < 1e-3 * abs(rate)


# ---------------------------------------------------------------------------------------------------
# equations: transcription, Lagrangian, linearisation
# ---------------------------------------------------------------------------------------------------

angles = st.floats(-0.6, 0.6)
rates = st.floats(-400.0, 400.0)
small = st.floats(-50.0, 50.0)


@settings(max_examples=40, deadline=None)
@given(angles, angles, rates, rates, small, small, small, small, st.floats(0.0, 2 * math.pi))
def test_memo_transcription_satisfies_eulers_equations(
    tx: float, ty: float, dx: float, dy: float, wx: float, wy: float, ax: float, ay: float, lam: float
) -> None:
    """Eqs. 2.20/2.21 (OCR corrected) against eq. 2.14 evaluated from the body angular velocities."""
    p = ASYMMETRIC
    n = tuning_speed_rad_s(p)
    w = (wx, wy, n)
    wdot = (ax + n * wy, ay - n * wx, 0.0)
    ddx, ddy = memo_accelerations(p, (tx, ty), (dx, dy), w, wdot)
    h_gimbal, h_rotor = p.lagrangian().momentum_rates((tx, ty), (dx, dy), (ddx, ddy), w, wdot)
    x_eq = (
        h_rotor[0]
        + math.cos(ty) * (h_gimbal[0] + p.stiffness_x1_nm_per_rad * tx + p.damping_x1_nms * dx)
        + p.damping_rotor_case_nms * dx * math.cos(ty)
        + p.drag_torque_nm * math.cos(tx) * math.sin(ty)
    )
    y_eq = (
        h_rotor[1]
        + p.stiffness_y1_nm_per_rad * ty
        + (p.damping_y1_nms + p.damping_rotor_case_nms) * dy
        - p.drag_torque_nm * math.sin(tx)
    )
    scale = p.rotor_c_nms2 * n * (abs(dx) + abs(dy) + abs(wx) + abs(wy) + n * (abs(tx) + abs(ty)) + 1.0)
    assert abs(x_eq) < 1e-12 * scale
    assert abs(y_eq) < 1e-12 * scale


def _rotation(axis: int, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    if axis == 1:
        return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])
    if axis == 2:
        return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])
    return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])


def test_body_angular_velocities_match_rotation_matrix_derivatives() -> None:
    """Eqs. 2.4/2.5 against omega~ = -Cdot C^T of the direction-cosine matrices (eqs. 1.1-1.3, 2.1)."""
    lag = TABLE1.lagrangian()
    q0, qd, qdd = np.array([0.3, -0.2]), np.array([50.0, -30.0]), np.array([1e3, 2e3])

    def q_at(t: float) -> np.ndarray:
        return q0 + qd * t + 0.5 * qdd * t * t

    def dcm(body: int, t: float) -> np.ndarray:
        q = q_at(t)
        gimbal = _rotation(1, q[0]) @ _rotation(3, N_TUNED * t)
        return np.asarray(_rotation(2, q[1]) @ gimbal) if body == 1 else gimbal

    t, h = 1e-3, 1e-7
    omegas = lag.angular_velocities(tuple(q_at(t)), tuple(qd + qdd * t), (0.0, 0.0, N_TUNED))
    for body in (0, 1):
        c_dot = (dcm(body, t + h) - dcm(body, t - h)) / (2 * h)
        skew = -c_dot @ dcm(body, t).T
        np.testing.assert_allclose([skew[2, 1], skew[0, 2], skew[1, 0]], omegas[body], rtol=1e-8)


@settings(max_examples=30, deadline=None)
@given(angles, angles, rates, rates, small, small, small, small)
def test_lagrange_equations_against_finite_differences_and_newton_euler(
    tx: float, ty: float, dx: float, dy: float, wx: float, wy: float, ax: float, ay: float
) -> None:
    p = ASYMMETRIC_NO_DRAG
    lag = p.lagrangian()
    n = tuning_speed_rad_s(p)
    w, wdot = (wx, wy, n), (ax, ay, 0.0)
    q, qdot = (tx, ty), (dx, dy)
    qddot = lag.accelerations(q, qdot, w, wdot)
    # momenta by central differences of L: L is quadratic in qdot, so a large step is exact
    hv = 1.0
    p_fd = [
        (
            lag.lagrangian(q, (dx + hv * (i == 0), dy + hv * (i == 1)), w)
            - lag.lagrangian(q, (dx - hv * (i == 0), dy - hv * (i == 1)), w)
        )
        / (2 * hv)
        for i in range(2)
    ]
    momentum_scale = p.rotor_c_nms2 * (abs(dx) + abs(dy) + abs(wx) + abs(wy) + n)
    np.testing.assert_allclose(lag.momenta(q, qdot, w), p_fd, rtol=0, atol=1e-12 * momentum_scale)
    h = 1e-6
    dl_dq = [
        (
            lag.lagrangian((tx + h * (i == 0), ty + h * (i == 1)), qdot, w)
            - lag.lagrangian((tx - h * (i == 0), ty - h * (i == 1)), qdot, w)
        )
        / (2 * h)
        for i in range(2)
    ]

    # d/dt p along the motion q(t) = q + qdot t + qddot t²/2, w(t) = w + wdot t, by central differences
    def momenta_at(t: float) -> np.ndarray:
        return np.array(
            lag.momenta(
                (tx + dx * t + 0.5 * qddot[0] * t * t, ty + dy * t + 0.5 * qddot[1] * t * t),
                (dx + qddot[0] * t, dy + qddot[1] * t),
                (wx + ax * t, wy + ay * t, n),
            )
        )

    ht = 1e-7
    p_dot = (momenta_at(ht) - momenta_at(-ht)) / (2 * ht)
    forces = np.array(lag.generalized_forces(q, qdot)) + np.array(
        [p.stiffness_x1_nm_per_rad * tx, p.stiffness_y1_nm_per_rad * ty]
    )  # Q without the spring: dV/dq is inside dL/dq
    residual = p_dot - np.array(dl_dq) - forces
    scale = p.rotor_c_nms2 * n * (abs(dx) + abs(dy) + abs(wx) + abs(wy) + n * (abs(tx) + abs(ty)) + 1.0)
    assert np.max(np.abs(residual)) < 1e-5 * scale
    # Newton-Euler: sum_b J_b^T Hdot_b = Q - dV/dq
    h_gimbal, h_rotor = lag.momentum_rates(q, qdot, qddot, w, wdot)
    cy, sy = math.cos(ty), math.sin(ty)
    x_eq = cy * h_rotor[0] + sy * h_rotor[2] + h_gimbal[0]
    y_eq = h_rotor[1]
    np.testing.assert_allclose([x_eq, y_eq], lag.generalized_forces(q, qdot), rtol=1e-10, atol=1e-12 * scale)


def test_memo_and_lagrange_agree_when_the_rotor_hinge_is_undeflected() -> None:
    """The dropped spin-axis constraint torque enters as sin(theta_y): at theta_y = 0 the models coincide."""
    w, wdot = shaft_angular_velocity(CaseVibration(0.2, 3.0, 0.4, 0.3), N_TUNED, 0.0123)
    for q, qdot in [((0.3, 0.0), (40.0, -20.0)), ((-0.5, 0.0), (-10.0, 300.0))]:
        memo = memo_accelerations(TABLE1, q, qdot, w, wdot)
        lagrange = TABLE1.lagrangian().accelerations(q, qdot, w, wdot)
        np.testing.assert_allclose(memo, lagrange, rtol=1e-12)
    memo = memo_accelerations(TABLE1, (0.3, 0.2), (40.0, -20.0), w, wdot)
    lagrange = TABLE1.lagrangian().accelerations((0.3, 0.2), (40.0, -20.0), w, wdot)
    assert abs(memo[0] - lagrange[0]) > 1e-2 * abs(lagrange[0])


@pytest.mark.parametrize("model", ["memo", "lagrange"])
def test_linearisation_is_craigs_system(model: str) -> None:
    rhs = equations_of_motion(TABLE1, AT_REST, model=model)  # type: ignore[arg-type]
    jac = np.zeros((4, 4))
    for i in range(4):
        step = np.zeros(4)
        step[i] = 1e-7 if i < 2 else 1e-5
        jac[:, i] = (np.array(rhs(0.0, step)) - np.array(rhs(0.0, -step))) / (2 * step[i])
    np.testing.assert_allclose(jac, craig_linear_system(TABLE1).state_matrix(), rtol=1e-6, atol=1e-6)


def test_radau_and_dop853_agree() -> None:
    vib = CaseVibration(10 * DEG, 5.0, 0.3)
    dop = simulate_etg(TABLE1, vib, duration_s=0.02)
    radau = simulate_etg(TABLE1, vib, duration_s=0.02, method="Radau")
    np.testing.assert_allclose(radau.theta_t_rad, dop.theta_t_rad, atol=1e-10)
    assert dop.method == "DOP853" and radau.method == "Radau"


# ---------------------------------------------------------------------------------------------------
# Craig's solution
# ---------------------------------------------------------------------------------------------------


def test_craig_closed_form_matches_solve_ivp_in_shaft_and_case_frames() -> None:
    vib = CaseVibration(5 * DEG, 5.0, 0.3, 0.2)
    closed = craig_response(TABLE1, vib, start="at_rest", duration_s=0.1, sample_interval_s=1e-3)
    rhs = equations_of_motion(TABLE1, vib, model="craig")
    shaft = solve_ivp(
        rhs, (0, 0.1), np.zeros(4), method="DOP853", t_eval=closed.time_s, rtol=1e-12, atol=1e-15
    )
    np.testing.assert_allclose(shaft.y[0], closed.theta_x1_rad, atol=1e-11)
    np.testing.assert_allclose(shaft.y[1], closed.theta_y1_rad, atol=1e-11)
    # the periodic case-frame form with its twice-spin-frequency coefficients
    system = craig_linear_system(TABLE1)

    def case_rhs(t: float, y: np.ndarray) -> np.ndarray:
        m_c, g_c, k_c, p_c, q_c = system.case_frame_matrices(t)
        rate_x, rate_y, acc_x, acc_y = vib.case_rate_xy(t)
        force = -(p_c @ [acc_x, acc_y] + q_c @ [rate_x, rate_y]) - g_c @ y[2:] - k_c @ y[:2]
        return np.concatenate([y[2:], np.linalg.solve(m_c, force)])

    case = solve_ivp(
        case_rhs, (0, 0.1), np.zeros(4), method="DOP853", t_eval=closed.time_s, rtol=1e-12, atol=1e-15
    )
    np.testing.assert_allclose(case.y[0], closed.theta_case_x_rad, atol=1e-11)
    np.testing.assert_allclose(case.y[1], closed.theta_case_y_rad, atol=1e-11)


def test_case_frame_matrices_equal_the_complex_single_gimbal_equation() -> None:
    """The complex case-frame equation of the CraigLinearSystem docstring (2N term included)."""
    p = TABLE1
    n = N_TUNED
    a, a1, b1, c, c1, k = (
        p.rotor_a_nms2,
        p.gimbal_a1_nms2,
        p.gimbal_b1_nms2,
        p.rotor_c_nms2,
        p.gimbal_c1_nms2,
        p.stiffness_x1_nm_per_rad,
    )
    system = craig_linear_system(p)
    rng = np.random.default_rng(568)
    for t in rng.uniform(0.0, 0.05, 5):
        scales = np.array([1e-2, 10.0, 1e4, 1.0, 1e3])[:, None]  # rad, rad/s, rad/s², rad/s, rad/s²
        th, th_d, th_dd, om, om_d = rng.normal(size=(5, 2)) * scales
        m_c, g_c, k_c, p_c, q_c = system.case_frame_matrices(float(t))
        real = m_c @ th_dd + g_c @ th_d + k_c @ th + p_c @ om_d + q_c @ om
        z, zd, zdd = complex(*th), complex(*th_d), complex(*th_dd)
        o, od = complex(*om), complex(*om_d)
        complex_form = (
            (a + a1 / 2) * zdd
            - 1j * n * (c + a1) * zd
            + (k - (a1 + b1 - c1) * n**2 / 2) * z
            + (a + a1 / 2) * od
            - 1j * n * (c + (a1 + c1 - b1) / 2) * o
            + np.exp(2j * n * t)
            / 2
            * (
                a1
                * (
                    zdd.conjugate()
                    + 2j * n * zd.conjugate()
                    - n**2 * z.conjugate()
                    + od.conjugate()
                    + 1j * n * o.conjugate()
                )
                + (c1 - b1) * n * (n * z.conjugate() + 1j * o.conjugate())
            )
        )
        scale = np.abs(m_c @ th_dd).max() + np.abs(k_c @ th).max() + 1e-3
        assert abs(complex(*real) - complex_form) < 1e-9 * scale


def test_craig_response_rejects_a_resonant_input_frequency() -> None:
    eig = np.linalg.eigvals(craig_linear_system(TABLE1).state_matrix())
    nutation = float(np.min(np.abs(eig.imag)))  # ≈ 0.854 N in the shaft frame
    resonant_hz = (N_TUNED - nutation) / (2 * math.pi)
    assert resonant_hz == pytest.approx(21.23, abs=0.01)
    with pytest.raises(ValueError, match="resonant"):
        craig_response(TABLE1, CaseVibration(1 * DEG, resonant_hz), duration_s=0.01)


# ---------------------------------------------------------------------------------------------------
# case-frame angles (eqs. 2.23, 2.24) and starting states
# ---------------------------------------------------------------------------------------------------


def _hinge_angles_of_tilt(alpha: float, beta: float, shaft_angle: float) -> tuple[float, float]:
    k = np.array([math.sin(beta) * math.sin(alpha), -math.cos(beta) * math.sin(alpha), math.cos(alpha)])
    k_shaft = _rotation(3, shaft_angle) @ k
    return math.atan2(-k_shaft[1], k_shaft[2]), math.asin(k_shaft[0])


@settings(max_examples=50, deadline=None)
@given(st.floats(-0.6, 0.6), st.floats(0, 2 * math.pi), st.floats(0, 2 * math.pi))
def test_tilt_vector_is_exact_for_any_axis_and_eq_2_23_for_x_and_y(
    alpha: float, beta: float, lam: float
) -> None:
    tx, ty = _hinge_angles_of_tilt(alpha, beta, lam)
    x, y = case_frame_angles(np.array([tx]), np.array([ty]), np.array([lam]), convention="tilt_vector")
    np.testing.assert_allclose([x[0], y[0]], [alpha * math.cos(beta), alpha * math.sin(beta)], atol=1e-12)
    for convention in ("eq_2_23", "projection"):
        tx0, ty0 = _hinge_angles_of_tilt(alpha, 0.0, lam)
        x0, _ = case_frame_angles(np.array([tx0]), np.array([ty0]), np.array([lam]), convention=convention)
        assert x0[0] == pytest.approx(alpha, abs=1e-12)
        tx90, ty90 = _hinge_angles_of_tilt(alpha, math.pi / 2, lam)
        _, y90 = case_frame_angles(np.array([tx90]), np.array([ty90]), np.array([lam]), convention=convention)
        assert y90[0] == pytest.approx(alpha, abs=1e-12)


@settings(max_examples=50, deadline=None)
@given(st.floats(-1e-3, 1e-3), st.floats(-1e-3, 1e-3), st.floats(0, 2 * math.pi))
def test_all_conventions_reduce_to_eq_2_24_for_small_angles(tx: float, ty: float, lam: float) -> None:
    linear = (tx * math.cos(lam) - ty * math.sin(lam), tx * math.sin(lam) + ty * math.cos(lam))
    for convention in ("eq_2_23", "projection", "tilt_vector"):
        x, y = case_frame_angles(np.array([tx]), np.array([ty]), np.array([lam]), convention=convention)
        np.testing.assert_allclose([x[0], y[0]], linear, atol=2e-9)


def test_eq_2_23_error_at_45_degrees_is_third_order() -> None:
    """A pure 20° tilt about I_phi at beta = 45°: eq. 2.23 and the projection angles misread theta_t."""
    alpha, beta = 20 * DEG, 45 * DEG
    lam = np.linspace(0, 2 * math.pi, 721)
    hinge = np.array([_hinge_angles_of_tilt(alpha, beta, float(v)) for v in lam])
    errors = {}
    for convention in ("eq_2_23", "projection", "tilt_vector"):
        x, y = case_frame_angles(hinge[:, 0], hinge[:, 1], lam, convention=convention)
        errors[convention] = x * math.cos(beta) + y * math.sin(beta) - alpha
    # projection: sqrt(2) atan(tan(alpha)/sqrt(2)) - alpha ≈ alpha³/6, independent of the spin angle
    expected = math.sqrt(2) * math.atan(math.tan(alpha) / math.sqrt(2)) - alpha
    np.testing.assert_allclose(errors["projection"], expected, atol=1e-12)
    assert expected == pytest.approx(alpha**3 / 6, rel=0.03)
    # eq. 2.23: varies with the spin angle between -0.199° and +0.411° (the projection error at 45°
    # and 225°, where the shaft's x axis lies along I_phi), RMS 0.240°
    assert np.min(errors["eq_2_23"]) == pytest.approx(-0.1990 * DEG, abs=1e-3 * DEG)
    assert np.max(errors["eq_2_23"]) == pytest.approx(0.4110 * DEG, abs=1e-3 * DEG)
    assert math.sqrt(np.mean(errors["eq_2_23"] ** 2)) == pytest.approx(0.2404 * DEG, abs=1e-3 * DEG)
    assert np.max(np.abs(errors["tilt_vector"])) < 1e-12


@pytest.mark.parametrize("phase", [0.0, 0.7, math.pi / 2])
def test_inertially_fixed_start_has_no_transverse_rotor_rate(phase: float) -> None:
    vib = CaseVibration(15 * DEG, 5.0, 30 * DEG, phase)
    state = initial_state(TABLE1, vib, "inertially_fixed")
    w, _ = shaft_angular_velocity(vib, N_TUNED, 0.0)
    _, omega_rotor = TABLE1.lagrangian().angular_velocities(
        (state.theta_x1_rad, state.theta_y1_rad), (state.theta_x1_rate_rad_s, state.theta_y1_rate_rad_s), w
    )
    assert abs(omega_rotor[0]) < 1e-12 * N_TUNED and abs(omega_rotor[1]) < 1e-12 * N_TUNED
    x, y = case_frame_angles(
        np.array([state.theta_x1_rad]),
        np.array([state.theta_y1_rad]),
        np.array([0.0]),
        convention="tilt_vector",
    )
    # the spin axis points along the case's mean Z: tilted by -phi(0) about I_phi relative to the case
    np.testing.assert_allclose(
        [x[0], y[0]],
        -vib.angle_rad(0.0) * np.array([math.cos(vib.axis_angle_rad), math.sin(vib.axis_angle_rad)]),
        atol=1e-12,
    )
    linear = initial_state(TABLE1, vib, "inertially_fixed", kinematics="linear")
    if phase == 0.0:
        assert linear == state
    assert linear.theta_x1_rate_rad_s == pytest.approx(
        N_TUNED * linear.theta_y1_rad - w[0], rel=1e-12, abs=1e-12
    )
    assert initial_state(TABLE1, vib, "at_rest") == HingeState(0.0, 0.0, 0.0, 0.0)


# ---------------------------------------------------------------------------------------------------
# Jacobi integral
# ---------------------------------------------------------------------------------------------------


def test_lagrangian_model_conserves_its_jacobi_integral_where_the_memo_drifts() -> None:
    """Case at rest, constant spin: L is time-invariant, so h = qdot . p - L is a constant of motion."""
    lag = TABLE1.lagrangian()
    w = (0.0, 0.0, N_TUNED)
    start = HingeState(0.3, -0.2, 50.0, -30.0)
    h_rest = lag.jacobi_integral((0.0, 0.0), (0.0, 0.0), w)  # -C N²/2 - C1 N²/2: the spin's share
    drift = {}
    models: tuple[Literal["lagrange"], Literal["memo"]] = ("lagrange", "memo")
    for model in models:
        r = simulate_etg(TABLE1, AT_REST, model=model, start=start, duration_s=0.1, sample_interval_s=1e-4)
        h = np.array(
            [
                lag.jacobi_integral((a, b), (c, d), w)
                for a, b, c, d in zip(
                    r.theta_x1_rad, r.theta_y1_rad, r.theta_x1_rate_rad_s, r.theta_y1_rate_rad_s, strict=True
                )
            ]
        )
        drift[model] = (np.max(np.abs(h - h[0])) / abs(h[0]), np.max(np.abs(h - h[0])) / abs(h[0] - h_rest))
    assert drift["lagrange"][0] < 1e-9
    assert drift["lagrange"][1] < 1e-8  # relative to the part of h that the hinge motion carries
    assert drift["memo"][1] > 0.05


# ---------------------------------------------------------------------------------------------------
# E_s (eqs. 3.2-3.5) and the validity map
# ---------------------------------------------------------------------------------------------------


def test_craig_error_follows_eqs_3_2_to_3_5() -> None:
    vib = CaseVibration(2 * DEG, 50.0, 30 * DEG)
    result = craig_error(TABLE1, vib, duration_s=0.04, sample_interval_s=1e-3)
    assert result.time_s.size == 40 and result.time_s[0] == pytest.approx(1e-3)
    exact = simulate_etg(TABLE1, vib, duration_s=0.04)
    craig = craig_response(TABLE1, vib, duration_s=0.04)
    theta_t0 = exact.theta_case_x_rad * math.cos(vib.axis_angle_rad) + exact.theta_case_y_rad * math.sin(
        vib.axis_angle_rad
    )
    np.testing.assert_allclose(result.theta_t_exact_rad, theta_t0[1:], rtol=0, atol=1e-15)
    np.testing.assert_allclose(result.error_rad, craig.theta_t_rad[1:] - exact.theta_t_rad[1:], atol=1e-15)
    rms = math.sqrt(float(np.mean(result.error_rad**2)))
    assert result.error_rms_rad == pytest.approx(rms, rel=1e-14)
    assert result.error_percent == pytest.approx(math.sqrt(2) / vib.amplitude_rad * rms * 100, rel=1e-14)
    assert craig_error(TABLE1, vib, duration_s=2.0, sample_interval_s=1.0).time_s.size == 2


def test_validity_map_is_craig_error_per_point_with_progress() -> None:
    calls: list[tuple[float, str]] = []
    grid = validity_map(
        TABLE1,
        amplitudes_rad=[1 * DEG, 4 * DEG],
        frequencies_hz=[5.0, 20.0],
        axis_angles_rad=[0.0, math.pi / 2],
        duration_s=0.05,
        progress=lambda fraction, message: calls.append((fraction, message)),
    )
    assert grid.error_percent.shape == (2, 2, 2)
    assert [c[0] for c in calls] == pytest.approx([(i + 1) / 8 for i in range(8)])
    assert "phi0=4° f=20 Hz" in calls[-1][1]
    point = craig_error(TABLE1, CaseVibration(4 * DEG, 5.0, math.pi / 2), duration_s=0.05)
    assert grid.error_percent[1, 1, 0] == point.error_percent
    assert grid.valid(limit_percent=1.0).dtype == np.bool_
    assert grid.rhs_evaluations > 0
    with pytest.raises(ValueError, match="amplitudes_rad"):
        validity_map(TABLE1, amplitudes_rad=[], frequencies_hz=[1.0])


# ---------------------------------------------------------------------------------------------------
# The memo's findings (2 s simulations at 1 ms, rtol 1e-10)
# ---------------------------------------------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("start", ["inertially_fixed", "at_rest"])
def test_small_amplitude_solutions_agree(start: str) -> None:
    """phi_0 = 0.5°, f = 0.5 Hz: E_s ≈ 8e-5 % (memo model) and ≈ 7e-3 % (Lagrangian model)."""
    assert es_percent(0.5, 0.5, start=start) < 1e-3
    assert es_percent(0.5, 0.5, start=start, reference="lagrange") < 0.1


@pytest.mark.slow
@pytest.mark.parametrize(("frequency_hz", "amplitudes_deg"), [(0.5, [0.5, 1.0, 2.0]), (5.0, [1.0, 2.0, 5.0])])
def test_es_grows_as_amplitude_squared(frequency_hz: float, amplitudes_deg: list[float]) -> None:
    """The nonlinear terms are odd in the amplitude: E_crg ~ phi_0³, E_s ~ phi_0² (slopes 2.05, 2.01)."""
    slope = _loglog_slope(amplitudes_deg, [es_percent(a, frequency_hz) for a in amplitudes_deg])
    assert slope == pytest.approx(2.0, abs=0.1)


@pytest.mark.slow
def test_es_steepens_above_2_degrees_at_half_a_hertz() -> None:
    """Deviation from 'slope 2 for phi_0 <= 5°, f <= 5 Hz': at 0.5 Hz the local slope climbs to 2.6 by 5°.

    Memo model, inertially fixed start, T = 2 s.  Local log-log slopes at 0.5 Hz between 0.25, 0.5, 1, 2,
    3, 4, 5°: 2.00, 2.02, 2.09, 2.23, 2.42, 2.63 (fit over 0.5-5°: 2.17); at 1 Hz the fit is 2.11, at
    2 Hz 2.05, at 5 Hz 2.01.  The slowly varying tilt lets the amplitude-dependent drift of the nonlinear
    model accumulate over the long half period, so the phi_0⁴ term of E_s shows early at low f.
    """
    assert _loglog_slope([2.0, 4.0], [es_percent(a, 0.5) for a in (2.0, 4.0)]) > 2.25


@pytest.mark.slow
def test_lagrangian_model_es_grows_as_amplitude_squared_only_at_small_amplitude() -> None:
    """Rigorous model at 5 Hz: slope 2 below 1°, steeper above (the error is no longer perturbative)."""
    assert _loglog_slope(
        [0.25, 0.5], [es_percent(a, 5.0, reference="lagrange") for a in (0.25, 0.5)]
    ) == pytest.approx(2.0, abs=0.1)
    assert _loglog_slope([2.0, 4.0], [es_percent(a, 5.0, reference="lagrange") for a in (2.0, 4.0)]) > 2.5


@pytest.mark.slow
@pytest.mark.parametrize(
    ("amplitude_deg", "frequency_hz", "beta_deg", "case_angles", "upper"),
    [
        (20.0, 5.0, 0.0, "eq_2_23", 0.25),  # 0.169 %
        (20.0, 5.0, 90.0, "eq_2_23", 0.25),  # 0.169 %
        (20.0, 5.0, 45.0, "tilt_vector", 0.25),  # 0.165 %; with eq. 2.23 0.996 %, see below
        (10.0, 5.0, 0.0, "eq_2_23", 0.05),  # 0.021 %
        (10.0, 20.0, 0.0, "eq_2_23", 1.0),  # 0.746 %
        (10.0, 20.0, 90.0, "eq_2_23", 1.0),  # 0.749 %
        (10.0, 20.0, 45.0, "eq_2_23", 1.0),  # 0.803 %
    ],
)
def test_memo_validity_limits_with_the_inertially_fixed_start(
    amplitude_deg: float, frequency_hz: float, beta_deg: float, case_angles: str, upper: float
) -> None:
    """Memo: E_s < 1 % at f = 5 Hz for phi_0 <= 20° and at f = 20 Hz for phi_0 <= 10°.

    Reproduced with the memo's model and the inertially fixed start; beta = 45° at 20°/5 Hz read through
    eq. 2.23 gives 0.996 %, right at the limit, and all of its excess over beta = 0° is the conversion
    error of eq. 2.23 (see test_beta_45_excess_is_the_eq_2_23_conversion).
    """
    assert es_percent(amplitude_deg, frequency_hz, beta_deg, case_angles=case_angles) < upper


@pytest.mark.slow
def test_memo_limit_at_20_hz_is_crossed_above_10_degrees() -> None:
    assert es_percent(20.0, 20.0) > 2.0  # 2.86 %


@pytest.mark.slow
def test_es_is_not_monotonic_in_frequency() -> None:
    """Deviation from 'E_s grows with f': at 20° (inertially fixed) E_s is 1.41 % at 0.5 Hz, 0.17 % at
    5 Hz, 2.86 % at 20 Hz and 0.064 % at 50 Hz.

    At low f the amplitude-dependent drift accumulates over the long half period; the peak near 20 Hz
    is the single gimbal's parametric drive of the nutation (2N - 2 pi f equals the case-frame nutation
    frequency 1.854 N at f = 21.2 Hz, see test_craig_response_rejects_a_resonant_input_frequency).
    """
    assert es_percent(20.0, 0.5) > 1.0 > 5 * es_percent(20.0, 5.0)
    assert es_percent(20.0, 50.0) < 0.5 * es_percent(20.0, 5.0)


@pytest.mark.slow
def test_lagrangian_model_is_valid_over_a_much_smaller_range() -> None:
    """Deviation from the memo: with the spin-axis constraint torque kept, E_s reaches 1 % near 3.5° at 5 Hz.

    The memo's 4°/5 Hz: E_s ≈ 3e-3 %; the Lagrangian model's: ≈ 1.5 %.  The torque the shaft must pass
    through the gimbal to keep a tilted rotor at the Cardan joint's non-uniform spin is of order
    C N² theta², which the memo's model omits.
    """
    memo = es_percent(4.0, 5.0)
    rigorous = es_percent(4.0, 5.0, reference="lagrange")
    assert memo < 0.01
    assert 1.0 < rigorous < 3.0


@pytest.mark.slow
def test_initial_phase_changes_es_little_at_20_hz_but_not_nothing() -> None:
    """Memo: E_s does not change with the initial phase.  Partly reproduced (inertially fixed start).

    10°/20 Hz: 0.746, 0.796, 0.841 % for varphi = 0, pi/4, pi/2 -- within 13 %, all below 1 %.
    20°/5 Hz: 0.169 % at varphi = 0 but 0.344 % at pi/2: a started-in-tilt rotor settles about a mean axis
    that the nonlinear and linear models place O(phi_0³) apart, and, undamped, the offset stays.
    """
    values = [es_percent(10.0, 20.0, phase_rad=phase) for phase in (0.0, math.pi / 4, math.pi / 2)]
    assert max(values) / min(values) < 1.2
    assert max(values) < 1.0
    tilted = es_percent(20.0, 5.0, phase_rad=math.pi / 2)
    assert 1.5 < tilted / es_percent(20.0, 5.0) < 2.5
    assert tilted < 1.0


@pytest.mark.slow
def test_at_rest_start_es_rises_sharply_above_5_hz_at_20_degrees() -> None:
    """Memo figs. 6-8: at phi_0 = 20°, E_s rises sharply for f >= 5 Hz (0.50, 0.70, 6.3, 17 % at 2-20 Hz).

    The rise comes with the start at rest relative to the case (the rotor starts with the case's rate
    and nutates); with the inertially fixed start 10 Hz gives only 0.58 %.
    """
    values = {f: es_percent(20.0, f, start="at_rest") for f in (2.0, 5.0, 10.0, 20.0)}
    assert values[2.0] < 1.0 and values[5.0] < 1.0
    assert values[10.0] > 5 * values[5.0]
    assert values[20.0] > 2 * values[10.0]
    assert es_percent(20.0, 10.0) < 0.2 * values[10.0]


@pytest.mark.slow
@pytest.mark.parametrize("frequency_hz", [2.0, 5.0])
def test_beta_0_and_90_are_close_and_below_beta_45(frequency_hz: float) -> None:
    """Memo: at phi_0 = 20°, f <= 5 Hz, E_s at beta = 0° and 90° nearly equal and well below beta = 45°."""
    e0, e45, e90 = (es_percent(20.0, frequency_hz, beta) for beta in (0.0, 45.0, 90.0))
    assert abs(e90 - e0) < 0.05 * e0
    assert e45 > 2.0 * e0


@pytest.mark.slow
def test_beta_45_excess_is_the_eq_2_23_conversion() -> None:
    """Read through the exact tilt vector, beta = 45° is no worse than beta = 0° (20°/5 Hz: 0.165 %).

    Eq. 2.23 adds the single-hinge conversions; at beta = 45° it misreads a pure 20° tilt by -0.20° to
    +0.41° (third order, RMS 0.24°), which is what lifts E_s from 0.17 % to 1.0 %.
    """
    exact_axis = es_percent(20.0, 5.0, 45.0, case_angles="tilt_vector")
    assert exact_axis == pytest.approx(es_percent(20.0, 5.0, 0.0), rel=0.05)
    assert es_percent(20.0, 5.0, 45.0) > 4 * exact_axis
