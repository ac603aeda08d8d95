"""Tests of dmhub.science.sensors against hand-computed cases and closed forms (DOMAIN.md §4)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from dmhub.science.mass import inertia_tensor, static_mass_matrix
from dmhub.science.sensors import (
    air_bearing_blocked_force,
    apply_jig_correction,
    combine_kistler,
    combine_sensors,
    excitation_geometry_matrix,
    jig_correction_matrix,
    kistler_plane_shift,
    kistler_sensor_positions,
    shift_reference,
    spring_table_blocked_force,
    voltage_to_force,
    voltage_to_torque,
)

# ---------------------------------------------------------------------------------------------------
# volts → newtons


def test_voltage_sensor_sensitivity_and_gain():
    # 10 mV/N, gain 2 → 20 mV/N; 0.5 V → 25 N
    out = voltage_to_force(np.array([0.5, -0.2]), sensitivity_mv_per_n=10.0, gain=2.0)
    np.testing.assert_allclose(out.values_si, [25.0, -10.0], rtol=1e-15)
    assert out.method == "voltage"
    np.testing.assert_allclose(out.volts_per_unit, [0.02])


def test_charge_sensor_with_charge_amplifier():
    # Kistler-like: -7.8 pC/N, amplifier 10 mV/pC → -78 mV/N; 0.78 V → -10 N
    out = voltage_to_force(np.array([0.78]), sensitivity_pc_per_n=-7.8, charge_gain_mv_per_pc=10.0)
    np.testing.assert_allclose(out.values_si, [-10.0], rtol=1e-14)
    assert out.method == "charge"


def test_per_channel_sensitivities_broadcast_over_rows():
    v = np.array([[1.0, 2.0], [1.0, 2.0], [1.0, 2.0]])
    out = voltage_to_force(v, sensitivity_mv_per_n=[1.0, 2.0, 4.0])
    np.testing.assert_allclose(out.values_si, [[1000, 2000], [500, 1000], [250, 500]])
    torque = voltage_to_torque(np.array([0.3]), sensitivity_mv_per_nm=150.0)
    np.testing.assert_allclose(torque.values_si, [2.0])


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({}, "exactly one"),
        ({"sensitivity_mv_per_n": 1.0, "sensitivity_pc_per_n": 1.0}, "exactly one"),
        ({"sensitivity_pc_per_n": 7.8}, "charge_gain_mv_per_pc"),
        ({"sensitivity_mv_per_n": 0.0}, "must not be zero"),
        ({"sensitivity_mv_per_n": [1.0, 2.0]}, "2 values for 3 channels"),
    ],
)
def test_voltage_conversion_rejects_bad_parameters(kwargs, message):
    with pytest.raises(ValueError, match=message):
        voltage_to_force(np.ones((3, 4)), **kwargs)


# ---------------------------------------------------------------------------------------------------
# eq. 7.2.1.1-1 / -2 / -3

A, B, H, D = 0.1, 0.05, 0.02, 0.01
# sensor forces (Fx, Fy, Fz) of sensors 1…4 [N]
SENSORS = np.array([[1.0, 2.0, 10.0], [0.0, 1.0, 20.0], [-1.0, 0.0, 30.0], [3.0, -3.0, 40.0]])


def test_kistler_combination_hand_computed():
    # Fx = 1+0-1+3 = 3, Fy = 2+1+0-3 = 0, Fz = 100
    # Tx = b(10+20-30-40) - (h+d)Fy = 0.05·(-40) - 0 = -2
    # Ty = a(-10+20+30-40) + (h+d)Fx = 0 + 0.03·3 = 0.09
    # Tz = b(-1-0+(-1)+3) + a(2-1-0-(-3)·(-1)) = 0.05·1 + 0.1·(2-1-0-3) = 0.05 - 0.2 = -0.15
    out = combine_kistler(SENSORS, a_m=A, b_m=B, h_m=H, d_m=D)
    np.testing.assert_allclose(out.force_n, [3.0, 0.0, 100.0], atol=1e-14)
    np.testing.assert_allclose(out.torque_nm, [-2.0, 0.09, -0.15], atol=1e-14)
    assert out.method == "eq. 7.2.1.1-1"
    np.testing.assert_allclose(out.stacked(), [3.0, 0.0, 100.0, -2.0, 0.09, -0.15], atol=1e-14)


def test_kistler_formula_equals_cross_product_sum_with_z_into_the_table():
    rng = np.random.default_rng(1)
    f = rng.normal(size=(4, 3, 500))
    explicit = combine_kistler(f, a_m=A, b_m=B, h_m=H, d_m=D)
    general = combine_sensors(f, kistler_sensor_positions(a_m=A, b_m=B, z_m=H + D))
    np.testing.assert_allclose(explicit.force_n, general.force_n, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(explicit.torque_nm, general.torque_nm, rtol=1e-13, atol=1e-13)


def test_plane_shift_matches_eq_7_2_1_1_3():
    rng = np.random.default_rng(2)
    f = rng.normal(size=(4, 3, 300))
    # eq. 7.2.1.1-2: the charge amplifier output refers to the sensor plane (no (h+d) terms)
    sensor_plane = combine_kistler(f, a_m=A, b_m=B, h_m=0.0, d_m=0.0)
    shifted = kistler_plane_shift(sensor_plane.force_n, sensor_plane.torque_nm, h_m=H, d_m=D)
    interface = combine_kistler(f, a_m=A, b_m=B, h_m=H, d_m=D)
    np.testing.assert_allclose(shifted.torque_nm, interface.torque_nm, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(shifted.force_n, interface.force_n)
    # the equation itself: Tx = Txp - (h+d)Fyp, Ty = Typ + (h+d)Fxp, Tz unchanged
    F, T = sensor_plane.force_n, sensor_plane.torque_nm
    np.testing.assert_allclose(shifted.torque_nm[0], T[0] - (H + D) * F[1], rtol=1e-15)
    np.testing.assert_allclose(shifted.torque_nm[1], T[1] + (H + D) * F[0], rtol=1e-15)
    np.testing.assert_array_equal(shifted.torque_nm[2], T[2])
    # and it is the general reference shift to the interface at z = -(h+d)
    general = shift_reference(F, T, new_origin_m=(0.0, 0.0, -(H + D)))
    np.testing.assert_allclose(general.torque_nm, shifted.torque_nm, rtol=1e-13, atol=1e-15)


def test_three_sensor_layout_against_hand_cross_products():
    # cryocooler plate with 3 force links, arbitrary positions
    r = np.array([[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.12, -0.03, 0.05]])
    f = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [4.0, -2.0, 7.0]])
    # r1×f1 = (0, 0, 1); r2×f2 = (2, 0, 0);
    # r3×f3 = (-0.03·7 - 0.05·(-2), 0.05·4 - 0.12·7, 0.12·(-2) - (-0.03)·4) = (-0.11, -0.64, -0.12)
    expected_t = np.array([0.0, 0.0, 1.0]) + np.array([2.0, 0.0, 0.0]) + np.array([-0.11, -0.64, -0.12])
    out = combine_sensors(f, r)
    np.testing.assert_allclose(out.force_n, [4.0, -1.0, 8.0], rtol=1e-15)
    np.testing.assert_allclose(out.torque_nm, expected_t, rtol=1e-14, atol=1e-15)
    # vectorised on a time series: scaling every sensor force by s(t) scales F and T by s(t)
    s = np.sin(2 * np.pi * 5.0 * np.arange(1000) / 1000.0)
    series = combine_sensors(f[:, :, None] * s, r)
    np.testing.assert_allclose(series.torque_nm, expected_t[:, None] * s, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(
        series.force_n, np.array([4.0, -1.0, 8.0])[:, None] * s, rtol=1e-12, atol=1e-15
    )


def test_six_force_links_of_a_paddle_rig():
    # 6 links: any wrench is reproduced for links carrying a consistent share
    rng = np.random.default_rng(3)
    r = rng.uniform(-0.2, 0.2, size=(6, 3))
    f = rng.normal(size=(6, 3, 64))
    out = combine_sensors(f, r)
    manual = sum(np.cross(r[i][:, None], f[i], axis=0) for i in range(6))
    np.testing.assert_allclose(out.torque_nm, manual, rtol=1e-12, atol=1e-14)


vec3 = arrays(np.float64, 3, elements=st.floats(-1.0, 1.0))


@settings(max_examples=40, deadline=None)
@given(
    f=arrays(np.float64, (3, 3, 4), elements=st.floats(-100.0, 100.0)),
    r=arrays(np.float64, (3, 3), elements=st.floats(-1.0, 1.0)),
    p=vec3,
)
def test_reference_point_of_the_sum_is_the_shift_of_the_sum(f, r, p):
    about_p = combine_sensors(f, r, reference_m=p)
    about_o = combine_sensors(f, r)
    shifted = shift_reference(about_o.force_n, about_o.torque_nm, new_origin_m=p)
    np.testing.assert_allclose(about_p.torque_nm, shifted.torque_nm, rtol=1e-9, atol=1e-9)


def test_combination_rejects_bad_shapes():
    with pytest.raises(ValueError, match=r"positions_m must have shape \(3, 3\)"):
        combine_sensors(np.zeros((3, 3, 5)), np.zeros((4, 3)))
    with pytest.raises(ValueError, match="expected 4"):
        combine_kistler(np.zeros((3, 3, 5)), a_m=A, b_m=B, h_m=H, d_m=D)
    with pytest.raises(ValueError, match=r"a_m=-0\.1"):
        combine_kistler(np.zeros((4, 3, 5)), a_m=-0.1, b_m=B, h_m=H, d_m=D)
    with pytest.raises(ValueError, match="NaN"):
        combine_sensors(np.full((1, 3, 2), np.nan), np.zeros((1, 3)))


# ---------------------------------------------------------------------------------------------------
# static mass (eq. II.1-38) and indirect methods


def test_static_mass_matrix_layout_of_eq_II_1_38():
    m, (X, Y, Z) = 2.0, (0.1, -0.2, 0.3)
    inertia = inertia_tensor(ixx=1.0, iyy=2.0, izz=3.0, ixy=0.1, ixz=0.2, iyz=0.3)
    M = static_mass_matrix(m, (X, Y, Z), inertia, inertia_about="reference_point").matrix
    expected = np.array(
        [
            [m, 0, 0, 0, m * Z, -m * Y],
            [0, m, 0, -m * Z, 0, m * X],
            [0, 0, m, m * Y, -m * X, 0],
            [0, -m * Z, m * Y, 1.0, -0.1, -0.2],
            [m * Z, 0, -m * X, -0.1, 2.0, -0.3],
            [-m * Y, m * X, 0, -0.2, -0.3, 3.0],
        ]
    )
    np.testing.assert_allclose(M, expected, rtol=1e-15, atol=1e-15)
    np.testing.assert_array_equal(M, M.T)


def test_static_mass_matrix_equals_point_mass_dynamics():
    # rigid body of point masses; for a = A + α×r (no rotation rate), F = Σ m a, T = Σ r × m a
    rng = np.random.default_rng(4)
    masses = rng.uniform(0.5, 2.0, size=7)
    points = rng.uniform(-0.3, 0.3, size=(7, 3))
    m = masses.sum()
    cg = (masses[:, None] * points).sum(axis=0) / m
    inertia_p = sum(
        mi * (ri @ ri * np.eye(3) - np.outer(ri, ri)) for mi, ri in zip(masses, points, strict=True)
    )
    inertia_cg = inertia_p - m * (cg @ cg * np.eye(3) - np.outer(cg, cg))
    A_lin, alpha = rng.normal(size=3), rng.normal(size=3)
    acc = A_lin + np.cross(alpha, points)
    F = (masses[:, None] * acc).sum(axis=0)
    T = np.cross(points, masses[:, None] * acc).sum(axis=0)
    for inertia, about in ((inertia_p, "reference_point"), (inertia_cg, "centre_of_mass")):
        M = static_mass_matrix(m, cg, inertia, inertia_about=about).matrix
        np.testing.assert_allclose(M @ np.concatenate([A_lin, alpha]), np.concatenate([F, T]), rtol=1e-12)


def test_spring_table_static_masses_closed_form():
    # table: 10 kg point-like mass at the reference; source: 2 kg with CG 0.1 m above along z
    table = static_mass_matrix(
        10.0, (0.0, 0.0, 0.0), np.diag([0.5, 0.5, 0.8]), inertia_about="reference_point"
    )
    source = static_mass_matrix(
        2.0, (0.0, 0.0, 0.1), np.diag([0.01, 0.01, 0.02]), inertia_about="centre_of_mass"
    )
    t = np.arange(200) / 200.0
    accel = np.zeros((6, t.size))
    accel[0] = 0.01 * np.sin(2 * np.pi * 3 * t)  # A_x
    accel[4] = 0.02 * np.cos(2 * np.pi * 3 * t)  # α_y
    out = spring_table_blocked_force(accel, table_mass=table.matrix, source_mass=source.matrix)
    # Fx = (m_T + m_D) A_x + m_D Z α_y
    # Ty = m_D Z A_x + (I_yy,T + I_yy,D(P)) α_y with I_yy,D(P) = 0.01 + 2·0.1²
    np.testing.assert_allclose(out.force_n[0], 12.0 * accel[0] + 2.0 * 0.1 * accel[4], rtol=1e-13)
    np.testing.assert_allclose(
        out.torque_nm[1], 2.0 * 0.1 * accel[0] + (0.5 + 0.01 + 0.02) * accel[4], rtol=1e-13
    )
    np.testing.assert_allclose(out.force_n[1:], 0.0, atol=1e-16)
    assert "7.2.2.1-2" in out.method


def test_spring_table_dynamic_masses_per_frequency():
    rng = np.random.default_rng(5)
    n = 16
    Mt = rng.normal(size=(n, 6, 6)) + 1j * rng.normal(size=(n, 6, 6))
    Md = rng.normal(size=(n, 6, 6))
    Acc = rng.normal(size=(6, n)) + 1j * rng.normal(size=(6, n))
    out = spring_table_blocked_force(Acc, table_mass=Mt, source_mass=Md)
    for k in range(n):
        np.testing.assert_allclose(out.wrench[:, k], (Mt[k] + Md[k]) @ Acc[:, k], rtol=1e-12)


def test_air_bearing_matches_closed_forms():
    f = np.linspace(0.1, 10.0, 50)
    w = 2 * np.pi * f
    rng = np.random.default_rng(6)
    X = (rng.normal(size=f.size) + 1j * rng.normal(size=f.size)) * 1e-6
    Md, Ma, C, K = 5.0, 20.0, 0.3, 4.0
    out = air_bearing_blocked_force(X, f, source_mass=Md, slider_mass=Ma, damping=C, stiffness=K)
    np.testing.assert_allclose(out.blocked_force[0], (-(w**2) * (Md + Ma) + 1j * w * C + K) * X, rtol=1e-13)
    # eq. 7.2.2.2-4
    np.testing.assert_allclose(
        out.magnitude[0], np.abs(X) * np.sqrt((K - w**2 * (Md + Ma)) ** 2 + w**2 * C**2), rtol=1e-12
    )
    # without spring and damper eq. 7.2.2.2-1: X = -W / (ω² (DM + AM))
    free = air_bearing_blocked_force(X, f, source_mass=Md, slider_mass=Ma)
    np.testing.assert_allclose(X, -free.blocked_force[0] / (w**2 * (Md + Ma)), rtol=1e-13)


def test_air_bearing_per_axis_equals_diagonal_matrix():
    f = np.linspace(0.5, 5.0, 10)
    rng = np.random.default_rng(7)
    X = rng.normal(size=(3, f.size)) + 1j * rng.normal(size=(3, f.size))
    per_axis = air_bearing_blocked_force(
        X, f, source_mass=[1.0, 2.0, 3.0], slider_mass=1.0, damping=[0.1, 0.2, 0.3], stiffness=[1.0, 1.5, 2.0]
    )
    matrix = air_bearing_blocked_force(
        X,
        f,
        source_mass=np.diag([1.0, 2.0, 3.0]),
        slider_mass=np.eye(3),
        damping=np.diag([0.1, 0.2, 0.3]),
        stiffness=np.diag([1.0, 1.5, 2.0]),
    )
    np.testing.assert_allclose(per_axis.blocked_force, matrix.blocked_force, rtol=1e-14)


# ---------------------------------------------------------------------------------------------------
# jig correction Q = S·R#

POINTS = np.array([[0.1, 0.0, 0.0], [-0.05, 0.08, 0.0], [-0.05, -0.08, 0.0], [0.0, 0.0, 0.04]])


def test_geometry_matrix_is_the_resultant_of_point_forces():
    rng = np.random.default_rng(8)
    S = excitation_geometry_matrix(POINTS)
    fh = rng.normal(size=(4, 3))
    resultant = combine_sensors(fh, POINTS).stacked()
    np.testing.assert_allclose(S @ fh.ravel(), resultant, rtol=1e-13, atol=1e-15)


def test_q_is_identity_when_r_equals_s():
    S = excitation_geometry_matrix(POINTS[:3])
    f = np.linspace(10, 500, 8)
    R = np.broadcast_to(S.astype(complex), (f.size, 6, 9)).copy()
    jc = jig_correction_matrix(R, S, f)
    np.testing.assert_allclose(jc.q, np.broadcast_to(np.eye(6), (f.size, 6, 6)), atol=1e-12)
    assert np.all(jc.rank == 6)
    # why (RᵀR)⁻¹Rᵀ cannot be used: RᵀR is 9 × 9 of rank 6
    assert np.linalg.matrix_rank(S.T @ S) == 6


def test_q_recovers_a_known_wrench_in_an_over_determined_case():
    rng = np.random.default_rng(9)
    S = excitation_geometry_matrix(POINTS)  # 6 × 12: over-determined (3N = 12 > 6)
    n = 20
    f = np.linspace(50, 2000, n)
    # a dynamometer that distorts the wrench: F1 = Q0⁻¹ W, so R = Q0⁻¹ S
    Q0 = np.eye(6) + 0.3 * (rng.normal(size=(n, 6, 6)) + 1j * rng.normal(size=(n, 6, 6)))
    R = np.linalg.solve(Q0, np.broadcast_to(S, (n, 6, 12)).astype(complex))
    W = rng.normal(size=(6, n)) + 1j * rng.normal(size=(6, n))
    F1 = np.einsum("fij,jf->if", np.linalg.inv(Q0), W)
    jc = jig_correction_matrix(R, S, f)
    np.testing.assert_allclose(jc.q, Q0, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(apply_jig_correction(jc.q, F1), W, rtol=1e-9, atol=1e-9)
    # (RᵀR)⁻¹Rᵀ is not available: RᴴR is 12 × 12 of rank 6
    assert np.linalg.matrix_rank(R[0].conj().T @ R[0]) == 6


def test_per_axis_gain_correction():
    n = 5
    gains = np.tile(np.array([1.0, 2.0, 0.5, 1.0, 1.0, 3.0]), (n, 1))
    X = np.ones((6, n))
    np.testing.assert_allclose(apply_jig_correction(gains, X), gains.T)


def test_jig_rejects_bad_shapes():
    S = excitation_geometry_matrix(POINTS[:3])
    with pytest.raises(ValueError, match=r"frf must have shape \(n_freq, 6, 9\)"):
        jig_correction_matrix(np.zeros((4, 6, 6)), S, np.arange(4.0))
    with pytest.raises(ValueError, match="freq_hz"):
        jig_correction_matrix(np.zeros((4, 6, 9)), S, np.arange(3.0))
