"""The ETG's equations: the memo's nonlinear equations (TM-568 eqs. 2.15-2.22), Craig's linear solution
(TM-568 eqs. 2.24-2.26), starting states, the equations of motion and the case-frame angles.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from dmhub.science.dynamics.gyro._helpers import _spin
from dmhub.science.dynamics.gyro.parameters import (
    CaseAngleConvention,
    CaseVibration,
    EtgParameters,
    FloatArray,
    Model,
    StartName,
    shaft_angular_velocity,
)
from dmhub.science.dynamics.gyro_lagrange import Vec2, Vec3


def memo_accelerations(params: EtgParameters, q: Vec2, qdot: Vec2, w: Vec3, wdot: Vec3) -> Vec2:
    """Hinge accelerations of the memo's nonlinear ETG equations (TM-568 eqs. 2.18-2.22).

    ``theta_x'' = (M_Rx - F1) / ((A + A1) cos theta_y)`` and ``theta_y'' = (M_Ry - F2) / B`` with the
    torquer torques ``M_R = 0`` (open loop, as in the memo's simulation).  With ``W = w_y cos theta_x +
    w_z sin theta_x`` (the rotor's ``y_r`` rate less ``theta_y'``) and ``V = -w_y sin theta_x + w_z cos
    theta_x`` (the gimbal's ``z_1`` rate), eq. 2.20 reads

    ``F1 = {[(C-B-A) theta_y' + (C-B+A) W] sin theta_y + (D_R + D_x1) cos theta_y} theta_x'
    + (C-B-A)(w_x sin theta_y + V cos theta_y) theta_y' + K_x1 theta_x cos theta_y
    + T_D cos theta_x sin theta_y + (A+A1) cos theta_y w_x' + A (w_y' sin theta_x - w_z' cos theta_x)
    sin theta_y + (C-B) W w_x sin theta_y + (C-B+C1-B1) W V cos theta_y``

    and eq. 2.21 (second line of the OCR corrected, see below)

    ``F2 = -(C-A) theta_x'^2 cos theta_y sin theta_y + [-(C-A) w_x sin 2theta_y + (B - (C-A) cos
    2theta_y) V] theta_x' + (D_R + D_y1) theta_y' + K_y1 theta_y - T_D sin theta_x + B (w_y' cos theta_x
    + w_z' sin theta_x) - (C-A)(w_x cos theta_y - V sin theta_y)(w_x sin theta_y + V cos theta_y)``.

    OCR corrections, re-derived from eqs. 2.4, 2.5, 2.10-2.14:

    * eq. 2.16: the ``theta_y'`` term's coefficient is printed ``(C-B+A)``; differentiating eq. 2.4 gives
      ``A omega_xr' = ... - A theta_y' omega_zr`` which, with ``(C-B) omega_yr omega_zr``, makes it
      ``(C-B-A)``, as eq. 2.20 prints it.
    * eq. 2.21: the printed ``{... + D_R + D_x1} theta_x'`` puts the damping on the wrong rate: eq. 2.14
      has ``-D_R theta_y' - D_y1 theta_y'``, so the term is ``(D_R + D_y1) theta_y'``.  (All damping is
      zero in table 1, so the memo's numbers are not affected.)
    * Angles: hinge angles and case angles share a letter in the OCR (see the module docstring).

    The transcription is checked in the tests against Euler's equations evaluated generically from the
    body angular velocities (:meth:`GimbalRotorLagrangian.momentum_rates`):
    ``[Hdot_r]_xr + cos theta_y ([Hdot_1]_x1 + K_x1 theta_x + D_x1 theta_x') + D_R theta_x' cos theta_y +
    T_D cos theta_x sin theta_y = 0`` and ``[Hdot_r]_yr + K_y1 theta_y + (D_y1 + D_R) theta_y' - T_D sin
    theta_x = 0``.

    Parameters
    ----------
    params : the gyro constants.
    q, qdot : hinge angles ``(theta_x, theta_y)`` [rad] and rates [rad/s].
    w, wdot : shaft angular velocity (eq. 2.3) [rad/s] and its rate [rad/s²], shaft components.

    Returns
    -------
    (theta_x'', theta_y'') [rad/s²].
    """
    a, b, c = params.rotor_a_nms2, params.rotor_b_nms2, params.rotor_c_nms2
    a1, b1, c1 = params.gimbal_a1_nms2, params.gimbal_b1_nms2, params.gimbal_c1_nms2
    d_r, t_d = params.damping_rotor_case_nms, params.drag_torque_nm
    tx, ty = q
    dx, dy = qdot
    wx, wy, wz = w
    wdx, wdy, wdz = wdot
    cx, sx = math.cos(tx), math.sin(tx)
    cy, sy = math.cos(ty), math.sin(ty)
    big_w = wy * cx + wz * sx
    big_v = -wy * sx + wz * cx
    f1 = (
        (((c - b - a) * dy + (c - b + a) * big_w) * sy + (d_r + params.damping_x1_nms) * cy) * dx
        + (c - b - a) * (wx * sy + big_v * cy) * dy
        + params.stiffness_x1_nm_per_rad * tx * cy
        + t_d * cx * sy
        + (a + a1) * cy * wdx
        + a * (wdy * sx - wdz * cx) * sy
        + (c - b) * big_w * wx * sy
        + (c - b + c1 - b1) * big_w * big_v * cy
    )
    f2 = (
        -(c - a) * dx * dx * cy * sy
        + (-(c - a) * wx * 2.0 * sy * cy + (b - (c - a) * (cy * cy - sy * sy)) * big_v) * dx
        + (d_r + params.damping_y1_nms) * dy
        + params.stiffness_y1_nm_per_rad * ty
        - t_d * sx
        + b * (wdy * cx + wdz * sx)
        - (c - a) * (wx * cy - big_v * sy) * (wx * sy + big_v * cy)
    )
    return -f1 / ((a + a1) * cy), -f2 / b


@dataclass(frozen=True)
class CraigLinearSystem:
    """Linearised ETG in the shaft frame: ``M theta'' + G theta' + K theta = -(P w' + Q w)``.

    Obtained from TM-568 eqs. 2.20, 2.21 with the assumptions 2.25 (``sin theta ~ theta``, ``cos theta ~
    1``, products of small quantities dropped, ``theta', phidot << N``; ``w = (w_x, w_y)`` the case rate
    in shaft components, ``w_z = N``):

    * ``M = diag(A + A1, B)``
    * ``G = [[D_R + D_x1, (C-B-A) N], [(A+B-C) N, D_R + D_y1]]``
    * ``K = [[K_x1 + (C-B+C1-B1) N², T_D], [-T_D, K_y1 + (C-A) N²]]``
    * ``P = diag(A + A1, B)``, ``Q = [[0, (C-B+C1-B1) N], [-(C-A) N, 0]]``.

    In the case frame, ``Theta = R(N t) theta`` (eq. 2.24), the coefficients become periodic with period
    ``pi / N`` (:meth:`case_frame_matrices`).  For ``A = B``, ``K_x1 = K_y1 = K``, no damping or drag,
    and the complex angles ``Theta_XY = Theta_X + j Theta_Y``, ``Omega = phidot_XY`` (eq. 2.26) they read

    ``(A + A1/2) Theta'' - j N (C + A1) Theta' + [K - (A1+B1-C1) N²/2] Theta
    + (A + A1/2) Omega' - j N [C + (A1 + C1 - B1)/2] Omega
    + e^{2jNt}/2 [A1 (conj(Theta)'' + 2jN conj(Theta)' - N² conj(Theta) + conj(Omega)' + jN conj(Omega))
    + (C1-B1) N (N conj(Theta) + j conj(Omega))] = 0``

    -- Craig's single-gimbal equation; the last line is the twice-spin-frequency term, which is kept.

    Attributes
    ----------
    spin_rad_s : ``N`` [rad/s].
    mass_nms2, gyroscopic_nms, stiffness_nm_per_rad, input_accel_nms2, input_rate_nms : ``M, G, K, P,
        Q`` (2×2).
    """

    spin_rad_s: float
    mass_nms2: FloatArray
    gyroscopic_nms: FloatArray
    stiffness_nm_per_rad: FloatArray
    input_accel_nms2: FloatArray
    input_rate_nms: FloatArray

    def state_matrix(self) -> FloatArray:
        """``A_s`` of ``x' = A_s x + ...`` for ``x = (theta_x, theta_y, theta_x', theta_y')``."""
        m_inv = np.linalg.inv(self.mass_nms2)
        top = np.hstack([np.zeros((2, 2)), np.eye(2)])
        bottom = np.hstack([-m_inv @ self.stiffness_nm_per_rad, -m_inv @ self.gyroscopic_nms])
        return np.asarray(np.vstack([top, bottom]), dtype=np.float64)

    def case_frame_matrices(
        self, t: float
    ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
        """Case-frame coefficients ``(M_c, G_c, K_c, P_c, Q_c)`` at time ``t``.

        ``M_c Theta'' + G_c Theta' + K_c Theta = -(P_c Omega' + Q_c Omega)`` with ``Theta`` the case-frame
        angles (eq. 2.24) and ``Omega`` the case rate in case components.  With ``theta = R^T Theta``
        (``R`` of eq. 2.24) and ``w = R^T Omega``, premultiplying by ``R``:
        ``M_c = R M R^T``, ``G_c = R (2 M R^T' + G R^T)``, ``K_c = R (M R^T'' + G R^T' + K R^T)``,
        ``P_c = R P R^T``, ``Q_c = R (P R^T' + Q R^T)``.
        """
        n = self.spin_rad_s
        c, s = math.cos(n * t), math.sin(n * t)
        rot = np.array([[c, -s], [s, c]])
        rot_t = rot.T
        rot_t_dot = n * np.array([[-s, c], [-c, -s]])
        rot_t_ddot = -n * n * rot_t
        m, g, k = self.mass_nms2, self.gyroscopic_nms, self.stiffness_nm_per_rad
        p, qq = self.input_accel_nms2, self.input_rate_nms
        return (
            rot @ m @ rot_t,
            rot @ (2.0 * m @ rot_t_dot + g @ rot_t),
            rot @ (m @ rot_t_ddot + g @ rot_t_dot + k @ rot_t),
            rot @ p @ rot_t,
            rot @ (p @ rot_t_dot + qq @ rot_t),
        )


def craig_linear_system(params: EtgParameters, *, spin_rad_s: float | None = None) -> CraigLinearSystem:
    """Linearise the ETG equations (TM-568 eqs. 2.25, 2.26); see :class:`CraigLinearSystem`.

    Parameters
    ----------
    params : the gyro constants.
    spin_rad_s : ``N`` [rad/s]; default the tuning speed :func:`tuning_speed_rad_s`.
    """
    n = _spin(params, spin_rad_s)
    a, b, c = params.rotor_a_nms2, params.rotor_b_nms2, params.rotor_c_nms2
    a1, b1, c1 = params.gimbal_a1_nms2, params.gimbal_b1_nms2, params.gimbal_c1_nms2
    d_r = params.damping_rotor_case_nms
    t_d = params.drag_torque_nm
    mass = np.diag([a + a1, b])
    gyro = np.array(
        [
            [d_r + params.damping_x1_nms, (c - b - a) * n],
            [(a + b - c) * n, d_r + params.damping_y1_nms],
        ]
    )
    stiff = np.array(
        [
            [params.stiffness_x1_nm_per_rad + (c - b + c1 - b1) * n * n, t_d],
            [-t_d, params.stiffness_y1_nm_per_rad + (c - a) * n * n],
        ]
    )
    rate = np.array([[0.0, (c - b + c1 - b1) * n], [-(c - a) * n, 0.0]])
    return CraigLinearSystem(
        spin_rad_s=n,
        mass_nms2=mass,
        gyroscopic_nms=gyro,
        stiffness_nm_per_rad=stiff,
        input_accel_nms2=mass.copy(),
        input_rate_nms=rate,
    )


@dataclass(frozen=True)
class HingeState:
    """State of the hinges: angles ``(theta_x, theta_y)`` [rad] and rates [rad/s] about ``x_1, y_1``."""

    theta_x1_rad: float
    theta_y1_rad: float
    theta_x1_rate_rad_s: float
    theta_y1_rate_rad_s: float

    def __post_init__(self) -> None:
        for name in ("theta_x1_rad", "theta_y1_rad", "theta_x1_rate_rad_s", "theta_y1_rate_rad_s"):
            value = getattr(self, name)
            if not math.isfinite(value):
                raise ValueError(f"{name}={value!r} must be finite")
        if abs(self.theta_y1_rad) >= math.pi / 2:
            raise ValueError(f"theta_y1_rad={self.theta_y1_rad!r} must be within (-pi/2, pi/2)")

    def as_array(self) -> FloatArray:
        """``(theta_x, theta_y, theta_x', theta_y')`` as the ``solve_ivp`` state vector."""
        return np.array(
            [self.theta_x1_rad, self.theta_y1_rad, self.theta_x1_rate_rad_s, self.theta_y1_rate_rad_s]
        )


def initial_state(
    params: EtgParameters,
    vibration: CaseVibration,
    start: StartName,
    *,
    spin_rad_s: float | None = None,
    kinematics: Literal["exact", "linear"] = "exact",
) -> HingeState:
    """Rotor starting state at ``t = 0`` (shaft angle zero), which TM-568 does not state.

    ``"at_rest"``
        The rotor at rest relative to the case: ``theta = theta' = 0``; it shares the case's rate.
    ``"inertially_fixed"``
        The spin axis fixed in inertial space along the case's mean ``Z`` (where ``Z`` points when
        ``phi = 0``): relative to the case it is turned by ``alpha = -phi(0)`` about ``I_phi``, and the
        rotor has no transverse inertial rate, ``omega_xr = omega_yr = 0``.

        ``kinematics="exact"`` (for the nonlinear models): ``k_r = (sin beta sin alpha, -cos beta
        sin alpha, cos alpha)`` in case (= shaft, at ``t = 0``) components, and ``k_r`` in shaft
        components is ``(sin theta_y, -cos theta_y sin theta_x, cos theta_y cos theta_x)``, hence
        ``theta_y = asin(k_X)``, ``theta_x = atan2(-k_Y, k_Z)``; eq. 2.4 is linear in the hinge rates,
        so ``omega_xr = omega_yr = 0`` gives ``theta_y' = -(w_y cos theta_x + w_z sin theta_x)``,
        ``theta_x' = V tan theta_y - w_x``.

        ``kinematics="linear"`` (for Craig's solution): the same conditions with the linearised
        kinematics of eq. 2.25, ``theta = alpha (cos beta, sin beta)``, ``theta_x' = N theta_y - w_x``,
        ``theta_y' = -N theta_x - w_y``.  Feeding the exact rates into the linear model would give it a
        spurious transverse rate ``N (alpha - sin alpha) ≈ N alpha³/6`` (6.5 rad/s at 20°) and so an
        offset of its mean axis: a starting artefact, not a property of the solutions.

        With ``varphi = 0`` (the memo's case) ``phi(0) = 0`` and both are the same state.
    """
    n = _spin(params, spin_rad_s)
    if start == "at_rest":
        return HingeState(0.0, 0.0, 0.0, 0.0)
    if start != "inertially_fixed":
        raise ValueError(f"start={start!r} must be 'at_rest' or 'inertially_fixed'")
    if kinematics not in ("exact", "linear"):
        raise ValueError(f"kinematics={kinematics!r} must be 'exact' or 'linear'")
    alpha = -float(vibration.angle_rad(0.0))
    beta = vibration.axis_angle_rad
    if kinematics == "linear":
        (wx0, wy0, _), _ = shaft_angular_velocity(vibration, n, 0.0)
        tx0, ty0 = alpha * math.cos(beta), alpha * math.sin(beta)
        return HingeState(tx0, ty0, n * ty0 - wx0, -n * tx0 - wy0)
    kx = math.sin(beta) * math.sin(alpha)
    ky = -math.cos(beta) * math.sin(alpha)
    kz = math.cos(alpha)
    theta_y = math.asin(kx)
    theta_x = math.atan2(-ky, kz)
    (wx, wy, wz), _ = shaft_angular_velocity(vibration, n, 0.0)
    cx, sx = math.cos(theta_x), math.sin(theta_x)
    rate_y = -(wy * cx + wz * sx)
    rate_x = (-wy * sx + wz * cx) * math.tan(theta_y) - wx
    return HingeState(theta_x, theta_y, rate_x, rate_y)


RightHandSide = Callable[[float, FloatArray], list[float]]


def equations_of_motion(
    params: EtgParameters,
    vibration: CaseVibration,
    *,
    model: Model,
    spin_rad_s: float | None = None,
) -> RightHandSide:
    """First-order right-hand side ``f(t, (theta_x, theta_y, theta_x', theta_y'))`` for ``solve_ivp``.

    ``model="memo"``: TM-568 eqs. 2.22 (:func:`memo_accelerations`); ``"lagrange"``: the rigorous model
    (:meth:`GimbalRotorLagrangian.accelerations`); ``"craig"``: the linear shaft-frame equations of
    :func:`craig_linear_system` (for checking the closed form of :func:`craig_response`).
    """
    n = _spin(params, spin_rad_s)
    if model == "memo":

        def memo_rhs(t: float, y: FloatArray) -> list[float]:
            tx, ty, dx, dy = y.tolist()
            w, wdot = shaft_angular_velocity(vibration, n, t)
            ax, ay = memo_accelerations(params, (tx, ty), (dx, dy), w, wdot)
            return [dx, dy, ax, ay]

        return memo_rhs
    if model == "lagrange":
        system = params.lagrangian()

        def lagrange_rhs(t: float, y: FloatArray) -> list[float]:
            tx, ty, dx, dy = y.tolist()
            w, wdot = shaft_angular_velocity(vibration, n, t)
            ax, ay = system.accelerations((tx, ty), (dx, dy), w, wdot)
            return [dx, dy, ax, ay]

        return lagrange_rhs
    if model == "craig":
        linear = craig_linear_system(params, spin_rad_s=n)
        a_s = linear.state_matrix()
        m_inv = np.linalg.inv(linear.mass_nms2)
        forcing_accel = m_inv @ linear.input_accel_nms2
        forcing_rate = m_inv @ linear.input_rate_nms

        def craig_rhs(t: float, y: FloatArray) -> list[float]:
            (wx, wy, _), (wdx, wdy, _) = shaft_angular_velocity(vibration, n, t)
            out = a_s @ y
            out[2:] -= forcing_accel @ np.array([wdx, wdy]) + forcing_rate @ np.array([wx, wy])
            return [float(v) for v in out]

        return craig_rhs
    raise ValueError(f"model={model!r} must be 'memo', 'lagrange' or 'craig'")


def case_frame_angles(
    theta_x1_rad: FloatArray,
    theta_y1_rad: FloatArray,
    shaft_angle_rad: FloatArray,
    *,
    convention: CaseAngleConvention = "eq_2_23",
) -> tuple[FloatArray, FloatArray]:
    """Rotor tilt relative to the case about ``X`` and ``Y`` from the hinge angles (TM-568 eq. 2.23).

    ``"eq_2_23"``
        The memo's formula ``theta_X = atan(cos Nt tan theta_x) - atan(sin Nt cos theta_x tan
        theta_y)``, ``theta_Y = atan(sin Nt tan theta_x) + atan(cos Nt cos theta_x tan theta_y)``.  The
        appendix derives each term for one hinge angle alone and adds them; that is exact when either
        hinge angle is zero, and it gives the exact angle of a tilt about ``X`` (``theta_X``) or about
        ``Y`` (``theta_Y``), but not otherwise.  At ``beta = 45°`` a pure 20° tilt about ``I_phi`` is
        read as ``theta_t`` = 20° - 0.20° … + 0.41° depending on the spin angle (RMS error 0.24°): a
        third-order error as large as the Craig error it is meant to measure, which raises E_s at
        20°/5 Hz from 0.17 % to 1.0 %.
    ``"projection"``
        Exact projection angles of the spin axis ``k_r = (k_X, k_Y, k_Z)`` (case components):
        ``theta_X = atan2(-k_Y, k_Z)``, ``theta_Y = atan2(k_X, k_Z)``.  Exact for tilts about ``X`` or
        ``Y``; for a tilt ``alpha`` about ``I_phi`` at ``beta = 45°`` it gives ``theta_t =
        sqrt(2) atan(tan(alpha)/sqrt(2)) = alpha + alpha³/6 + ...``, a third-order error, the same
        order as the Craig error being measured.
    ``"tilt_vector"``
        The rotation vector of the smallest rotation taking ``Z`` to ``k_r``: magnitude
        ``acos(k_Z)`` along ``Z x k_r``.  Exact for a tilt about any axis in the XY plane, so a rotor
        turned by ``alpha`` about ``I_phi`` gives ``theta_t = alpha`` for every ``beta``.

    All three agree to first order with eq. 2.24.  ``shaft_angle_rad`` is ``N't``.
    """
    tx = np.asarray(theta_x1_rad, dtype=float)
    ty = np.asarray(theta_y1_rad, dtype=float)
    lam = np.asarray(shaft_angle_rad, dtype=float)
    cl, sl = np.cos(lam), np.sin(lam)
    if convention == "eq_2_23":
        theta_x = np.arctan(cl * np.tan(tx)) - np.arctan(sl * np.cos(tx) * np.tan(ty))
        theta_y = np.arctan(sl * np.tan(tx)) + np.arctan(cl * np.cos(tx) * np.tan(ty))
        return np.asarray(theta_x), np.asarray(theta_y)
    k_shaft_x = np.sin(ty)
    k_shaft_y = -np.cos(ty) * np.sin(tx)
    k_z = np.cos(ty) * np.cos(tx)
    k_x = cl * k_shaft_x - sl * k_shaft_y
    k_y = sl * k_shaft_x + cl * k_shaft_y
    if convention == "projection":
        return np.asarray(np.arctan2(-k_y, k_z)), np.asarray(np.arctan2(k_x, k_z))
    if convention == "tilt_vector":
        sin_tilt = np.hypot(k_x, k_y)
        tilt = np.arctan2(sin_tilt, k_z)
        safe = np.where(sin_tilt > 1e-300, sin_tilt, 1.0)
        ratio = np.where(sin_tilt > 1e-300, tilt / safe, 1.0)
        return np.asarray(-k_y * ratio), np.asarray(k_x * ratio)
    raise ValueError(f"convention={convention!r} must be 'eq_2_23', 'projection' or 'tilt_vector'")
