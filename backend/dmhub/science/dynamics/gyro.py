"""Elastically supported two-degree-of-freedom gyro (ETG) versus Craig's tuned-dry-gyro solution.

Source: H. Shingu, *On the Motion Equation of an Elastically Supported Two Degree of Freedom Gyro*,
NAL TM-568 (1987), cited below as "TM-568 eq. x.y"; DOMAIN.md §8.

Frames and angles (TM-568 §2.1, eqs. 1.1-1.3, 2.1-2.3).  ``XYZ`` is fixed to the case, ``xyz`` to the
shaft, which spins about ``Z = z`` at ``N'`` relative to the case (shaft angle ``N't`` from ``X``);
the gimbal turns about ``x_1 = x`` by ``theta_x`` (hinge to the shaft) and the rotor about ``y_1`` by
``theta_y`` (hinge to the gimbal): ``[i_r, j_r, k_r]^T = [theta_y]_2 [theta_x]_1 [i, j, k]^T``.  The OCR
prints the hinge angles ``theta_x, theta_y`` (about ``x_1, y_1``) and the case-frame angles
``theta_X, theta_Y`` (about ``X, Y``) with the same letters; here they are ``theta_x1_rad`` /
``theta_y1_rad`` and ``theta_case_x_rad`` / ``theta_case_y_rad``.  The case turns relative to inertial
space with angular velocity ``phidot`` (case components); TM-568 eq. 3.1 is a rotation about the fixed
axis ``I_phi = (cos beta, sin beta, 0)``, ``phi(t) = phi_0 sin(2 pi f t + varphi)``, so that
``phidot_XY = phidot (cos beta, sin beta)`` exactly and ``phidot_Z = 0`` (``N = N'``).

Models (``model=``):

``"memo"``
    TM-568 eqs. 2.18-2.22, transcribed in :func:`memo_accelerations`, solved with
    :func:`scipy.integrate.solve_ivp`.
``"lagrange"``
    The rigorous Lagrangian model of :mod:`dmhub.science.dynamics.gyro_lagrange`, which keeps the torque
    the spin drive passes through the gimbal about ``z_1`` (the memo drops it).
``"craig"``
    Craig's linear solution (TM-568 eqs. 2.25, 2.26), :func:`craig_linear_system`, evaluated in closed
    form (the linear equations have constant coefficients in the shaft frame; in the case frame they
    carry the single gimbal's twice-spin-frequency terms).

The Craig accuracy measure is TM-568 eqs. 3.2-3.5 (:func:`craig_error`) and its map over amplitude and
frequency is :func:`validity_map`.

What table 1 gives (T = 2 s at 1 ms, rtol 1e-10; the tests pin these numbers):

* Tuning: ``N = 916.66 rad/s`` (145.9 Hz) from :func:`tuning_speed_rad_s`, where the averaged
  case-frame stiffness vanishes; with the single gimbal's twice-spin-frequency terms the rotor is
  drift-free 0.28 % faster (:func:`drift_free_speed_rad_s`).  All simulations run at the former.
* Memo model, inertially fixed start: E_s = 7.5e-5 % at 0.5°/0.5 Hz; ∝ phi_0² at small amplitude;
  0.17 % at 20°/5 Hz and 0.75 % at 10°/20 Hz (the memo's 1 % limits hold); beta = 0° and 90° agree
  and beta = 45° is higher -- but only through the conversion error of eq. 2.23 (with
  ``case_angles="tilt_vector"`` all three agree).  Started at rest relative to the case, E_s at 20°
  rises from 0.7 % at 5 Hz to 6.3 % at 10 Hz and 17 % at 20 Hz.
* Lagrangian model: E_s = 7e-3 % at 0.5°/0.5 Hz, but 1.5 % at 4°/5 Hz and hundreds of % at 20°/5 Hz:
  the torque the memo drops is of order ``C N² theta²`` and dominates the hinge springs' ``K theta``
  long before sin theta departs from theta.
* Cost: a 2 s memo-model point takes about 0.6-0.9 s (0.75-1.05e5 right-hand-side evaluations); a
  Lagrangian one 1.3-4 s.  Craig's solution is closed-form (milliseconds).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt

from dmhub.science._lazy import lazy_callable, lazy_module
from dmhub.science.dynamics.gyro_lagrange import GimbalRotorLagrangian, Vec2, Vec3

sp_linalg = lazy_module("scipy.linalg")
solve_ivp = lazy_callable("scipy.integrate", "solve_ivp")

FloatArray = npt.NDArray[np.float64]

ExactModel = Literal["memo", "lagrange"]
Model = Literal["memo", "lagrange", "craig"]
StartName = Literal["at_rest", "inertially_fixed"]
CaseAngleConvention = Literal["eq_2_23", "projection", "tilt_vector"]
OdeMethod = Literal["DOP853", "Radau"]
ProgressCallback = Callable[[float, str], None]

__all__ = [
    "CaseVibration",
    "CraigError",
    "CraigLinearSystem",
    "EtgParameters",
    "EtgResponse",
    "HingeState",
    "ValidityMap",
    "case_frame_angles",
    "craig_error",
    "craig_linear_system",
    "craig_response",
    "drift_free_speed_rad_s",
    "equations_of_motion",
    "initial_state",
    "memo_accelerations",
    "shaft_angular_velocity",
    "simulate_etg",
    "tuning_speed_rad_s",
    "validity_map",
]


# ---------------------------------------------------------------------------------------------------
# Parameters and inputs
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class EtgParameters:
    """Physical constants of a single-gimbal ETG (TM-568 symbol list and table 1).

    Attributes
    ----------
    rotor_a_nms2, rotor_b_nms2, rotor_c_nms2 : rotor moments of inertia ``A, B, C`` about
        ``x_r, y_r, z_r`` [N m s²].
    gimbal_a1_nms2, gimbal_b1_nms2, gimbal_c1_nms2 : gimbal moments ``A1, B1, C1`` about
        ``x_1, y_1, z_1`` [N m s²].
    stiffness_x1_nm_per_rad, stiffness_y1_nm_per_rad : hinge torsional stiffness ``K_x1, K_y1``
        [N m/rad].
    damping_x1_nms, damping_y1_nms : hinge damping ``D_x1, D_y1`` [N m s].
    damping_rotor_case_nms : rotor-case damping ``D_R`` [N m s].
    drag_torque_nm : rotor-case drag torque ``T_D`` along the spin axis (``T_D < 0``: opposing the spin)
        [N m] (table 1 prints the unit as N m/rad; it is a torque, eq. 2.11).
    gimbal_count : ``n``; only the single gimbal (``n = 1``) is modelled.
    """

    rotor_a_nms2: float
    rotor_b_nms2: float
    rotor_c_nms2: float
    gimbal_a1_nms2: float
    gimbal_b1_nms2: float
    gimbal_c1_nms2: float
    stiffness_x1_nm_per_rad: float
    stiffness_y1_nm_per_rad: float
    damping_x1_nms: float = 0.0
    damping_y1_nms: float = 0.0
    damping_rotor_case_nms: float = 0.0
    drag_torque_nm: float = 0.0
    gimbal_count: int = 1

    def __post_init__(self) -> None:
        positive = (
            "rotor_a_nms2",
            "rotor_b_nms2",
            "rotor_c_nms2",
            "gimbal_a1_nms2",
            "gimbal_b1_nms2",
            "gimbal_c1_nms2",
            "stiffness_x1_nm_per_rad",
            "stiffness_y1_nm_per_rad",
        )
        for name in positive:
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"{name}={value!r} must be positive and finite")
        for name in ("damping_x1_nms", "damping_y1_nms", "damping_rotor_case_nms"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f"{name}={value!r} must be non-negative and finite")
        if not math.isfinite(self.drag_torque_nm):
            raise ValueError(f"drag_torque_nm={self.drag_torque_nm!r} must be finite")
        if self.gimbal_count != 1:
            raise ValueError(
                f"gimbal_count={self.gimbal_count!r}: only the single-gimbal ETG (n = 1) is modelled"
            )

    @classmethod
    def table1(cls) -> EtgParameters:
        """TM-568 table 1 (the Japanese TDG prototype): no damping, no drag, ``n = 1``."""
        return cls(
            rotor_a_nms2=5.71933e-5,
            rotor_b_nms2=5.71933e-5,
            rotor_c_nms2=10.60356e-5,
            gimbal_a1_nms2=3.898967e-7,
            gimbal_b1_nms2=3.898967e-7,
            gimbal_c1_nms2=5.906e-7,
            stiffness_x1_nm_per_rad=7.94867e-2,
            stiffness_y1_nm_per_rad=7.94867e-2,
        )

    def tuning_speed_rad_s(self) -> float:
        """Tuning speed ``N = sqrt((K_x1 + K_y1) / (A1 + B1 - C1))`` [rad/s] (:func:`tuning_speed_rad_s`)."""
        return tuning_speed_rad_s(self)

    def lagrangian(self) -> GimbalRotorLagrangian:
        """The rigorous Lagrangian model with these constants (generalised damping ``D + D_R``)."""
        return GimbalRotorLagrangian(
            rotor_inertia_nms2=(self.rotor_a_nms2, self.rotor_b_nms2, self.rotor_c_nms2),
            gimbal_inertia_nms2=(self.gimbal_a1_nms2, self.gimbal_b1_nms2, self.gimbal_c1_nms2),
            stiffness_nm_per_rad=(self.stiffness_x1_nm_per_rad, self.stiffness_y1_nm_per_rad),
            damping_nms=(
                self.damping_x1_nms + self.damping_rotor_case_nms,
                self.damping_y1_nms + self.damping_rotor_case_nms,
            ),
            drag_torque_nm=self.drag_torque_nm,
        )


def tuning_speed_rad_s(params: EtgParameters) -> float:
    """Tuning speed of the single-gimbal gyro [rad/s].

    Derivation.  Linearising TM-568 eqs. 2.20-2.21 (assumptions 2.25) gives, in the shaft frame, the
    constant-coefficient system of :func:`craig_linear_system` with stiffness
    ``diag(K_x1 + (C - B + C1 - B1) N², K_y1 + (C - A) N²)``.  Substituting ``theta = P(t)^T Theta``,
    ``P`` the rotation by ``N t`` of eq. 2.24, and averaging the case-frame stiffness over a spin period
    (``P X P^T`` averages to ``tr(X)/2`` times the identity plus a rotation part) leaves

        ``K_avg = [K_x1 + K_y1 - (A1 + B1 - C1) N²] / 2``

    (the rotor's own terms cancel for any ``A, B, C``; the gimbal's "dynamic spring" is negative when
    ``A1 + B1 > C1``).  ``K_avg = 0`` gives ``N² = (K_x1 + K_y1) / (A1 + B1 - C1)``; at this speed the
    rotor is a free gyro apart from the twice-spin-frequency terms of the single gimbal.
    :meth:`CraigLinearSystem.case_frame_matrices` gives the matrices this average is taken of; the tests
    verify numerically that it vanishes here.

    Raises
    ------
    ValueError
        If ``A1 + B1 <= C1``: the gimbal then stiffens instead of softening and no speed tunes it.
    """
    softening = params.gimbal_a1_nms2 + params.gimbal_b1_nms2 - params.gimbal_c1_nms2
    if softening <= 0.0:
        raise ValueError(
            f"A1 + B1 - C1 = {softening!r} N m s² must be positive for a tuning speed to exist "
            f"(gimbal_a1_nms2={params.gimbal_a1_nms2!r}, gimbal_b1_nms2={params.gimbal_b1_nms2!r}, "
            f"gimbal_c1_nms2={params.gimbal_c1_nms2!r})"
        )
    return math.sqrt((params.stiffness_x1_nm_per_rad + params.stiffness_y1_nm_per_rad) / softening)


def drift_free_speed_rad_s(params: EtgParameters) -> float:
    """Spin at which the linear single-gimbal gyro, twice-spin-frequency terms included, does not drift.

    :func:`tuning_speed_rad_s` makes the *averaged* case-frame stiffness vanish.  The single gimbal's
    twice-spin-frequency terms couple the drift mode with the nutation and shift it: a free rotor
    tilted relative to the case is a drift-free (periodic) solution of the linear case-frame equations
    exactly when the shaft-frame system of :class:`CraigLinearSystem` (undamped, no drag) has the
    eigenvalue ``s = jN``, i.e. when ``det(K - N² M + jN G) = 0``:

        ``(K_x1 + (H - g) u)(K_y1 + H u) = H² u²``,  ``u = N²``, ``H = C - A - B``, ``g = A1 + B1 - C1``,

    i.e. ``H g u² - [H (K_x1 + K_y1) - g K_y1] u - K_x1 K_y1 = 0``.  The root nearest the averaged
    ``u_0 = (K_x1 + K_y1)/g`` is returned; for ``K_x1 = K_y1 = K`` it is ``u_0 - K/(2H + g)`` to first
    order, 0.29 % faster than :func:`tuning_speed_rad_s` for table 1 (919.27 against 916.66 rad/s).
    The shift grows without bound as ``C -> A + B`` (nutation at twice the spin).  Damping and drag are
    ignored here.

    Raises
    ------
    ValueError
        If the quadratic has no positive real root (see also :func:`tuning_speed_rad_s`).
    """
    u0 = tuning_speed_rad_s(params) ** 2
    h = params.rotor_c_nms2 - params.rotor_a_nms2 - params.rotor_b_nms2
    g = params.gimbal_a1_nms2 + params.gimbal_b1_nms2 - params.gimbal_c1_nms2
    kx, ky = params.stiffness_x1_nm_per_rad, params.stiffness_y1_nm_per_rad
    linear_coeff = h * (kx + ky) - g * ky
    if h == 0.0:  # the quadratic degenerates to g K_y1 u = K_x1 K_y1 (g > 0 is checked above)
        candidates = [kx / g]
    else:
        disc = linear_coeff * linear_coeff + 4.0 * h * g * kx * ky
        roots = [(linear_coeff + sign * math.sqrt(disc)) / (2.0 * h * g) for sign in (1.0, -1.0)]
        candidates = roots if disc >= 0.0 else []
    positive = [u for u in candidates if u > 0.0]
    if not positive:
        raise ValueError(f"no drift-free spin speed exists for these parameters (H = C - A - B = {h!r})")
    return math.sqrt(min(positive, key=lambda u: abs(u - u0)))


@dataclass(frozen=True)
class CaseVibration:
    """Case angular vibration about the fixed axis ``I_phi`` in the case XY plane (TM-568 eq. 3.1).

    ``phi_XY(t) = phi_0 e^{j beta} sin(2 pi f t + varphi)``.

    Attributes
    ----------
    amplitude_rad : ``phi_0`` [rad] (zero is allowed: the case at rest).
    frequency_hz : ``f`` [Hz].
    axis_angle_rad : ``beta``, angle of ``I_phi`` from ``X`` about ``Z`` [rad].
    phase_rad : initial phase ``varphi`` [rad].
    """

    amplitude_rad: float
    frequency_hz: float
    axis_angle_rad: float = 0.0
    phase_rad: float = 0.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.amplitude_rad) and 0.0 <= self.amplitude_rad < math.pi / 2):
            raise ValueError(f"amplitude_rad={self.amplitude_rad!r} must be in [0, pi/2)")
        if not (math.isfinite(self.frequency_hz) and self.frequency_hz > 0.0):
            raise ValueError(f"frequency_hz={self.frequency_hz!r} must be positive and finite")
        for name in ("axis_angle_rad", "phase_rad"):
            value = getattr(self, name)
            if not math.isfinite(value):
                raise ValueError(f"{name}={value!r} must be finite")

    def angle_rad(self, t: FloatArray | float) -> FloatArray:
        """``phi(t)`` about ``I_phi`` [rad]."""
        omega = 2.0 * math.pi * self.frequency_hz
        return np.asarray(self.amplitude_rad * np.sin(omega * np.asarray(t, dtype=float) + self.phase_rad))

    def case_rate_xy(self, t: float) -> tuple[float, float, float, float]:
        """``(phidot_X, phidot_Y, phiddot_X, phiddot_Y)`` at time ``t`` [rad/s, rad/s²]."""
        omega = 2.0 * math.pi * self.frequency_hz
        arg = omega * t + self.phase_rad
        rate = self.amplitude_rad * omega * math.cos(arg)
        accel = -self.amplitude_rad * omega * omega * math.sin(arg)
        cb, sb = math.cos(self.axis_angle_rad), math.sin(self.axis_angle_rad)
        return rate * cb, rate * sb, accel * cb, accel * sb


def shaft_angular_velocity(vibration: CaseVibration, spin_rad_s: float, t: float) -> tuple[Vec3, Vec3]:
    """Shaft angular velocity relative to inertial space and its rate, shaft components (TM-568 eq. 2.3).

    ``w = [N't]_3 phidot + (0, 0, N')``; the rate follows by differentiating the components.

    Returns
    -------
    (w, wdot) : [rad/s], [rad/s²].
    """
    rate_x, rate_y, accel_x, accel_y = vibration.case_rate_xy(t)
    c, s = math.cos(spin_rad_s * t), math.sin(spin_rad_s * t)
    wx = rate_x * c + rate_y * s
    wy = -rate_x * s + rate_y * c
    wdx = accel_x * c + accel_y * s + spin_rad_s * wy
    wdy = -accel_x * s + accel_y * c - spin_rad_s * wx
    return (wx, wy, spin_rad_s), (wdx, wdy, 0.0)


# ---------------------------------------------------------------------------------------------------
# The memo's nonlinear equations (TM-568 eqs. 2.15-2.22)
# ---------------------------------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------------------------------
# Craig's linear solution (TM-568 eqs. 2.24-2.26)
# ---------------------------------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------------------------------
# Starting states, equations of motion, case-frame angles
# ---------------------------------------------------------------------------------------------------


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


# ---------------------------------------------------------------------------------------------------
# Responses
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class EtgResponse:
    """Rotor response to a case vibration.

    Attributes
    ----------
    time_s : sample times ``k Δt``, ``k = 0 … n`` [s].
    theta_x1_rad, theta_y1_rad : hinge angles about ``x_1, y_1`` [rad].
    theta_x1_rate_rad_s, theta_y1_rate_rad_s : hinge rates [rad/s].
    theta_case_x_rad, theta_case_y_rad : rotor tilt relative to the case about ``X, Y`` [rad]
        (eq. 2.23 family for the nonlinear models, eq. 2.24 for Craig's).
    theta_t_rad : ``theta_t = theta_X cos beta + theta_Y sin beta`` (eq. 3.2) [rad].
    case_angle_rad : the input ``phi(t)`` (eq. 3.1) [rad].
    model, start, case_angles, spin_rad_s, vibration, parameters, method, rtol, atol_rad : what was
        computed and how (``atol_rad`` on the angles; rates use ``atol_rad · N``; ``method``, ``rtol``
        and ``atol_rad`` are empty/NaN for the closed-form Craig solution).
    rhs_evaluations : right-hand-side evaluations used by ``solve_ivp`` (0 for the closed form).
    """

    time_s: FloatArray
    theta_x1_rad: FloatArray
    theta_y1_rad: FloatArray
    theta_x1_rate_rad_s: FloatArray
    theta_y1_rate_rad_s: FloatArray
    theta_case_x_rad: FloatArray
    theta_case_y_rad: FloatArray
    theta_t_rad: FloatArray
    case_angle_rad: FloatArray
    model: Model
    start: StartName | HingeState
    case_angles: CaseAngleConvention | Literal["eq_2_24"]
    spin_rad_s: float
    vibration: CaseVibration
    parameters: EtgParameters
    method: OdeMethod | Literal[""]
    rtol: float
    atol_rad: float
    rhs_evaluations: int


def simulate_etg(
    params: EtgParameters,
    vibration: CaseVibration,
    *,
    model: Model = "memo",
    start: StartName | HingeState = "inertially_fixed",
    spin_rad_s: float | None = None,
    duration_s: float = 2.0,
    sample_interval_s: float = 1e-3,
    case_angles: CaseAngleConvention = "eq_2_23",
    method: OdeMethod = "DOP853",
    rtol: float = 1e-10,
    atol_rad: float | None = None,
) -> EtgResponse:
    """Rotor response to the case vibration of TM-568 eq. 3.1.

    The nonlinear models are integrated with :func:`scipy.integrate.solve_ivp` (dense output sampled
    at ``t = k Δt``); ``model="craig"`` is delegated to :func:`craig_response` (closed form).

    Parameters
    ----------
    params : gyro constants (:meth:`EtgParameters.table1` for the memo's).
    vibration : case vibration ``phi_0, f, beta, varphi``.
    model : ``"memo"`` (eqs. 2.22), ``"lagrange"`` (rigorous) or ``"craig"`` (eqs. 2.25, 2.26).
    start : ``"at_rest"``, ``"inertially_fixed"`` (see :func:`initial_state`) or an explicit state.
    spin_rad_s : shaft spin relative to the case ``N'`` [rad/s]; default the tuning speed.
    duration_s : ``T`` [s] (the memo: 2 s).
    sample_interval_s : output interval [s] (the memo: 1 ms); must divide ``duration_s``.
    case_angles : conversion of hinge to case angles, see :func:`case_frame_angles`.
    method : ``"DOP853"`` (explicit, default; the undamped gyro is oscillatory, not stiff) or ``"Radau"``.
    rtol : relative tolerance of ``solve_ivp``.
    atol_rad : absolute tolerance on the angles [rad] (rates: ``atol_rad · N``); default
        ``1e-3 · rtol`` times the motion's scale (``phi_0`` or the starting state).

    Raises
    ------
    ValueError
        On a non-positive duration or interval, an interval that does not divide the duration, a
        tolerance outside (0, 1e-3], an unknown option, or a failed integration.
    """
    n = _spin(params, spin_rad_s)
    if model == "craig":
        return craig_response(
            params,
            vibration,
            start=start,
            spin_rad_s=n,
            duration_s=duration_s,
            sample_interval_s=sample_interval_s,
        )
    if model not in ("memo", "lagrange"):
        raise ValueError(f"model={model!r} must be 'memo', 'lagrange' or 'craig'")
    if method not in ("DOP853", "Radau"):
        raise ValueError(f"method={method!r} must be 'DOP853' or 'Radau'")
    if case_angles not in ("eq_2_23", "projection", "tilt_vector"):
        raise ValueError(f"case_angles={case_angles!r} must be 'eq_2_23', 'projection' or 'tilt_vector'")
    if not (math.isfinite(rtol) and 0.0 < rtol <= 1e-3):
        raise ValueError(f"rtol={rtol!r} must be in (0, 1e-3]")
    times = _sample_times(duration_s, sample_interval_s)
    state0 = _resolve_start(params, vibration, start, n)
    if atol_rad is None:
        atol_rad = 1e-3 * rtol * _motion_scale(vibration, state0, n)
    if not (math.isfinite(atol_rad) and atol_rad > 0.0):
        raise ValueError(f"atol_rad={atol_rad!r} must be positive and finite")
    rhs = equations_of_motion(params, vibration, model=model, spin_rad_s=n)
    atol = np.array([atol_rad, atol_rad, atol_rad * n, atol_rad * n])
    solution = solve_ivp(
        rhs,
        (0.0, float(times[-1])),
        state0.as_array(),
        method=method,
        t_eval=times,
        rtol=rtol,
        atol=atol,
    )
    if solution.status != 0:
        raise ValueError(f"solve_ivp failed for model={model!r}: {solution.message}")
    y = np.asarray(solution.y, dtype=np.float64)
    theta_case_x, theta_case_y = case_frame_angles(y[0], y[1], n * times, convention=case_angles)
    return EtgResponse(
        time_s=times,
        theta_x1_rad=y[0],
        theta_y1_rad=y[1],
        theta_x1_rate_rad_s=y[2],
        theta_y1_rate_rad_s=y[3],
        theta_case_x_rad=theta_case_x,
        theta_case_y_rad=theta_case_y,
        theta_t_rad=_theta_t(theta_case_x, theta_case_y, vibration.axis_angle_rad),
        case_angle_rad=vibration.angle_rad(times),
        model=model,
        start=start,
        case_angles=case_angles,
        spin_rad_s=n,
        vibration=vibration,
        parameters=params,
        method=method,
        rtol=rtol,
        atol_rad=atol_rad,
        rhs_evaluations=int(solution.nfev),
    )


def craig_response(
    params: EtgParameters,
    vibration: CaseVibration,
    *,
    start: StartName | HingeState = "inertially_fixed",
    spin_rad_s: float | None = None,
    duration_s: float = 2.0,
    sample_interval_s: float = 1e-3,
) -> EtgResponse:
    """Craig's linear solution (TM-568 eqs. 2.24-2.26) in closed form.

    In the shaft frame the linear equations (:class:`CraigLinearSystem`) have constant coefficients and
    the input ``w_x + j w_y = phidot e^{j beta} e^{-jNt}`` is a sum of two complex exponentials at
    ``nu = +-2 pi f - N``.  With ``x = (theta, theta')``, ``x' = A_s x + b(t)``, the exact solution is
    ``x(t) = x_p(t) + exp(A_s t) (x(0) - x_p(0))`` with the particular solution
    ``x_p = Re sum_k (j nu_k - A_s)^{-1} B_k e^{j nu_k t}``; ``exp(A_s t)`` comes from the eigenvectors of
    ``A_s`` (``scipy.linalg.expm`` if they are ill-conditioned).  The case-frame angles are eq. 2.24.
    A named ``start`` is expressed with the linearised kinematics (:func:`initial_state`,
    ``kinematics="linear"``); an explicit :class:`HingeState` is used as given.

    Raises
    ------
    ValueError
        If an input frequency ``|nu_k|`` coincides with a free mode of the undamped linear system
        (resonance: no bounded particular solution).  In the shaft frame the table-1 gyro has modes at
        ``≈ N`` (the case-frame drift) and ``≈ 0.854 N`` (nutation, ``≈ 1.854 N`` in the case frame), so
        a case vibration at ``f ≈ 0.146 N / 2pi`` (21.2 Hz at the tuning speed) drives the nutation
        through the twice-spin-frequency term.
    """
    n = _spin(params, spin_rad_s)
    times = _sample_times(duration_s, sample_interval_s)
    state0 = _resolve_start(params, vibration, start, n, "linear")
    linear = craig_linear_system(params, spin_rad_s=n)
    states = _craig_closed_form(linear, vibration, state0.as_array(), times)
    tx, ty = states[0], states[1]
    lam = n * times
    theta_case_x = tx * np.cos(lam) - ty * np.sin(lam)
    theta_case_y = tx * np.sin(lam) + ty * np.cos(lam)
    return EtgResponse(
        time_s=times,
        theta_x1_rad=tx,
        theta_y1_rad=ty,
        theta_x1_rate_rad_s=states[2],
        theta_y1_rate_rad_s=states[3],
        theta_case_x_rad=theta_case_x,
        theta_case_y_rad=theta_case_y,
        theta_t_rad=_theta_t(theta_case_x, theta_case_y, vibration.axis_angle_rad),
        case_angle_rad=vibration.angle_rad(times),
        model="craig",
        start=start,
        case_angles="eq_2_24",
        spin_rad_s=n,
        vibration=vibration,
        parameters=params,
        method="",
        rtol=math.nan,
        atol_rad=math.nan,
        rhs_evaluations=0,
    )


def _craig_closed_form(
    linear: CraigLinearSystem, vibration: CaseVibration, state0: FloatArray, times: FloatArray
) -> FloatArray:
    n = linear.spin_rad_s
    a_s = linear.state_matrix()
    m_inv = np.linalg.inv(linear.mass_nms2)
    omega_f = 2.0 * math.pi * vibration.frequency_hz
    half = 0.5 * vibration.amplitude_rad * omega_f
    beta, varphi = vibration.axis_angle_rad, vibration.phase_rad
    # w_x + j w_y = sum_k a_k e^{j nu_k t}; as real vectors (w_x, w_y) = Re[a_k (1, -j) e^{j nu_k t}].
    terms = (
        (half * np.exp(1j * (beta + varphi)), omega_f - n),
        (half * np.exp(1j * (beta - varphi)), -(omega_f + n)),
    )
    eigvals = np.linalg.eigvals(a_s)
    particular = np.zeros((4, times.size), dtype=np.complex128)
    particular0 = np.zeros(4, dtype=np.complex128)
    for amplitude, nu in terms:
        if amplitude == 0.0:
            continue
        gap = float(np.min(np.abs(1j * nu - eigvals)))
        if gap < 1e-9 * n:
            raise ValueError(
                f"frequency_hz={vibration.frequency_hz!r} is resonant with a free mode of the linear gyro "
                f"(input at {abs(nu) / (2 * math.pi):.6g} Hz in the shaft frame, gap {gap:.3g} rad/s)"
            )
        u_rate = amplitude * np.array([1.0, -1j])
        forcing = -(m_inv @ (linear.input_accel_nms2 @ (1j * nu * u_rate) + linear.input_rate_nms @ u_rate))
        rhs = np.concatenate([np.zeros(2, dtype=np.complex128), forcing])
        x_k = np.linalg.solve(1j * nu * np.eye(4) - a_s, rhs)
        particular += np.outer(x_k, np.exp(1j * nu * times))
        particular0 += x_k
    offset = state0.astype(np.complex128) - particular0
    lam, vecs = np.linalg.eig(a_s)
    if np.linalg.cond(vecs) < 1e8:
        coeff = np.linalg.solve(vecs, offset)
        homogeneous = vecs @ (coeff[:, None] * np.exp(np.outer(lam, times)))
    else:
        propagators = sp_linalg.expm(a_s[None, :, :] * times[:, None, None])
        homogeneous = np.einsum("tij,j->it", propagators, offset)
    return np.asarray((particular + homogeneous).real, dtype=np.float64)


# ---------------------------------------------------------------------------------------------------
# Craig error (TM-568 eqs. 3.2-3.5) and its map
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CraigError:
    """Accuracy of Craig's solution against a nonlinear model (TM-568 eqs. 3.2-3.5).

    Attributes
    ----------
    time_s : sample times ``k Δt``, ``k = 1 … T/Δt`` (the memo's 2000 samples for 2 s at 1 ms) [s].
    theta_t_exact_rad : ``theta_t0`` from the nonlinear model (eqs. 2.22/2.23 and 3.2) [rad].
    theta_t_craig_rad : ``theta_tc`` from Craig's solution (eq. 3.2) [rad].
    error_rad : ``E_crg = theta_tc - theta_t0`` (eq. 3.3) [rad].
    error_rms_rad : ``E_crms`` (eq. 3.4) [rad].
    error_percent : ``E_s = sqrt(2)/phi_0 · E_crms · 100`` (eq. 3.5) [%].
    reference, start, case_angles, vibration, parameters, spin_rad_s, rtol, atol_rad : the settings.
    rhs_evaluations : ``solve_ivp`` right-hand-side evaluations of the nonlinear model.
    """

    time_s: FloatArray
    theta_t_exact_rad: FloatArray
    theta_t_craig_rad: FloatArray
    error_rad: FloatArray
    error_rms_rad: float
    error_percent: float
    reference: ExactModel
    start: StartName | HingeState
    case_angles: CaseAngleConvention
    vibration: CaseVibration
    parameters: EtgParameters
    spin_rad_s: float
    rtol: float
    atol_rad: float
    rhs_evaluations: int


def craig_error(
    params: EtgParameters,
    vibration: CaseVibration,
    *,
    reference: ExactModel = "memo",
    start: StartName | HingeState = "inertially_fixed",
    spin_rad_s: float | None = None,
    duration_s: float = 2.0,
    sample_interval_s: float = 1e-3,
    case_angles: CaseAngleConvention = "eq_2_23",
    method: OdeMethod = "DOP853",
    rtol: float = 1e-10,
    atol_rad: float | None = None,
) -> CraigError:
    """Relative accuracy ``E_s`` of Craig's solution (TM-568 eqs. 3.2-3.5).

    ``theta_t = theta_X cos beta + theta_Y sin beta`` (3.2) from the nonlinear ``reference`` model
    (``theta_t0``) and from Craig's closed-form solution (``theta_tc``), both from the same physical
    starting state (each in its own kinematics, see :func:`initial_state`);
    ``E_crg = theta_tc - theta_t0`` (3.3); ``E_crms = sqrt(mean(E_crg²))`` over the samples
    ``t = Δt, 2Δt, …, T`` (3.4, the memo's 2000 samples); ``E_s = sqrt(2) E_crms / phi_0 · 100 %``
    (3.5), i.e. the RMS error relative to the RMS input.  See :func:`simulate_etg` for the options.

    Raises
    ------
    ValueError
        If ``vibration.amplitude_rad`` is zero (``E_s`` is undefined) or an option is invalid.
    """
    if vibration.amplitude_rad <= 0.0:
        raise ValueError(f"amplitude_rad={vibration.amplitude_rad!r} must be positive for E_s (eq. 3.5)")
    n = _spin(params, spin_rad_s)
    exact = simulate_etg(
        params,
        vibration,
        model=reference,
        start=start,
        spin_rad_s=n,
        duration_s=duration_s,
        sample_interval_s=sample_interval_s,
        case_angles=case_angles,
        method=method,
        rtol=rtol,
        atol_rad=atol_rad,
    )
    craig = craig_response(
        params,
        vibration,
        start=start,
        spin_rad_s=n,
        duration_s=duration_s,
        sample_interval_s=sample_interval_s,
    )
    theta_t0 = exact.theta_t_rad[1:]
    theta_tc = craig.theta_t_rad[1:]
    error = theta_tc - theta_t0
    rms = float(np.sqrt(np.mean(error * error)))
    return CraigError(
        time_s=exact.time_s[1:],
        theta_t_exact_rad=theta_t0,
        theta_t_craig_rad=theta_tc,
        error_rad=error,
        error_rms_rad=rms,
        error_percent=math.sqrt(2.0) / vibration.amplitude_rad * rms * 100.0,
        reference=reference,
        start=start,
        case_angles=case_angles,
        vibration=vibration,
        parameters=params,
        spin_rad_s=n,
        rtol=rtol,
        atol_rad=exact.atol_rad,
        rhs_evaluations=exact.rhs_evaluations,
    )


@dataclass(frozen=True)
class ValidityMap:
    """``E_s`` of Craig's solution over a grid of ``beta × phi_0 × f`` (TM-568 figs. 3-8).

    Attributes
    ----------
    error_percent : ``E_s`` [%], shape ``(len(axis_angle_rad), len(amplitude_rad), len(frequency_hz))``.
    axis_angle_rad, amplitude_rad, frequency_hz : the grid axes ``beta`` [rad], ``phi_0`` [rad], ``f`` [Hz].
    reference, start, case_angles, phase_rad, spin_rad_s, duration_s, sample_interval_s, rtol,
    parameters : the settings every point was computed with.
    rhs_evaluations : total ``solve_ivp`` right-hand-side evaluations.
    """

    error_percent: FloatArray
    axis_angle_rad: FloatArray
    amplitude_rad: FloatArray
    frequency_hz: FloatArray
    reference: ExactModel
    start: StartName
    case_angles: CaseAngleConvention
    phase_rad: float
    spin_rad_s: float
    duration_s: float
    sample_interval_s: float
    rtol: float
    parameters: EtgParameters
    rhs_evaluations: int = field(default=0)

    def valid(self, *, limit_percent: float = 1.0) -> npt.NDArray[np.bool_]:
        """Where Craig's solution is within ``limit_percent`` (the memo uses 1 %)."""
        return np.asarray(self.error_percent < limit_percent)


def validity_map(
    params: EtgParameters,
    *,
    amplitudes_rad: Sequence[float],
    frequencies_hz: Sequence[float],
    axis_angles_rad: Sequence[float] = (0.0, math.pi / 4, math.pi / 2),
    reference: ExactModel = "memo",
    start: StartName = "inertially_fixed",
    phase_rad: float = 0.0,
    spin_rad_s: float | None = None,
    duration_s: float = 2.0,
    sample_interval_s: float = 1e-3,
    case_angles: CaseAngleConvention = "eq_2_23",
    method: OdeMethod = "DOP853",
    rtol: float = 1e-10,
    progress: ProgressCallback | None = None,
) -> ValidityMap:
    """Map ``E_s`` (TM-568 eq. 3.5) over ``beta``, ``phi_0`` and ``f``.

    Each grid point is one :func:`craig_error`; ``progress(fraction, message)`` is called after each
    (``fraction`` = points done / points in total, in (0, 1]); an exception it raises stops the map
    (a job runner can cancel this way).  With table 1 a 2 s point takes of the order of a second
    (about 1e5 right-hand-side evaluations; more for the Lagrangian model).

    Raises
    ------
    ValueError
        On an empty or non-finite grid axis, or any invalid option.
    """
    amplitudes = _grid_axis("amplitudes_rad", amplitudes_rad)
    frequencies = _grid_axis("frequencies_hz", frequencies_hz)
    betas = _grid_axis("axis_angles_rad", axis_angles_rad)
    if np.any(amplitudes <= 0.0) or np.any(amplitudes >= math.pi / 2):
        raise ValueError(f"amplitudes_rad={amplitudes.tolist()!r} must lie in (0, pi/2)")
    if np.any(frequencies <= 0.0):
        raise ValueError(f"frequencies_hz={frequencies.tolist()!r} must be positive")
    n = _spin(params, spin_rad_s)
    _sample_times(duration_s, sample_interval_s)
    errors = np.empty((betas.size, amplitudes.size, frequencies.size))
    total = errors.size
    done = 0
    evaluations = 0
    for i, beta in enumerate(betas):
        for j, amplitude in enumerate(amplitudes):
            for k, frequency in enumerate(frequencies):
                vibration = CaseVibration(float(amplitude), float(frequency), float(beta), phase_rad)
                result = craig_error(
                    params,
                    vibration,
                    reference=reference,
                    start=start,
                    spin_rad_s=n,
                    duration_s=duration_s,
                    sample_interval_s=sample_interval_s,
                    case_angles=case_angles,
                    method=method,
                    rtol=rtol,
                )
                errors[i, j, k] = result.error_percent
                evaluations += result.rhs_evaluations
                done += 1
                if progress is not None:
                    progress(
                        done / total,
                        f"beta={math.degrees(beta):g}° phi0={math.degrees(amplitude):g}° "
                        f"f={frequency:g} Hz: E_s={result.error_percent:.4g} %",
                    )
    return ValidityMap(
        error_percent=errors,
        axis_angle_rad=betas,
        amplitude_rad=amplitudes,
        frequency_hz=frequencies,
        reference=reference,
        start=start,
        case_angles=case_angles,
        phase_rad=phase_rad,
        spin_rad_s=n,
        duration_s=duration_s,
        sample_interval_s=sample_interval_s,
        rtol=rtol,
        parameters=params,
        rhs_evaluations=evaluations,
    )


# ---------------------------------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------------------------------


def _spin(params: EtgParameters, spin_rad_s: float | None) -> float:
    if spin_rad_s is None:
        return tuning_speed_rad_s(params)
    if not (math.isfinite(spin_rad_s) and spin_rad_s > 0.0):
        raise ValueError(f"spin_rad_s={spin_rad_s!r} must be positive and finite")
    return float(spin_rad_s)


def _sample_times(duration_s: float, sample_interval_s: float) -> FloatArray:
    if not (math.isfinite(duration_s) and duration_s > 0.0):
        raise ValueError(f"duration_s={duration_s!r} must be positive and finite")
    if not (math.isfinite(sample_interval_s) and 0.0 < sample_interval_s <= duration_s):
        raise ValueError(f"sample_interval_s={sample_interval_s!r} must be in (0, duration_s={duration_s!r}]")
    count = round(duration_s / sample_interval_s)
    if abs(count * sample_interval_s - duration_s) > 1e-9 * duration_s:
        raise ValueError(
            f"sample_interval_s={sample_interval_s!r} does not divide duration_s={duration_s!r} "
            "into whole samples"
        )
    return np.arange(count + 1, dtype=np.float64) * sample_interval_s


def _resolve_start(
    params: EtgParameters,
    vibration: CaseVibration,
    start: StartName | HingeState,
    spin: float,
    kinematics: Literal["exact", "linear"] = "exact",
) -> HingeState:
    if isinstance(start, HingeState):
        return start
    return initial_state(params, vibration, start, spin_rad_s=spin, kinematics=kinematics)


def _motion_scale(vibration: CaseVibration, state0: HingeState, spin: float) -> float:
    return max(
        vibration.amplitude_rad,
        abs(state0.theta_x1_rad),
        abs(state0.theta_y1_rad),
        abs(state0.theta_x1_rate_rad_s) / spin,
        abs(state0.theta_y1_rate_rad_s) / spin,
        1e-9,
    )


def _theta_t(theta_x: FloatArray, theta_y: FloatArray, beta: float) -> FloatArray:
    return np.asarray(theta_x * math.cos(beta) + theta_y * math.sin(beta))


def _grid_axis(name: str, values: Sequence[float]) -> FloatArray:
    array = np.asarray(values, dtype=np.float64).ravel()
    if array.size == 0 or not np.all(np.isfinite(array)):
        raise ValueError(f"{name}={list(values)!r} must be a non-empty sequence of finite numbers")
    return array
