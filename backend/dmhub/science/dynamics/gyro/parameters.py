"""ETG parameters and the case vibration input (TM-568 §2.1, eqs. 1.1-1.3, 2.1-2.3, 3.1)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from dmhub.science._lazy import lazy_callable, lazy_module
from dmhub.science.dynamics.gyro_lagrange import GimbalRotorLagrangian, Vec3

sp_linalg = lazy_module("scipy.linalg")
solve_ivp = lazy_callable("scipy.integrate", "solve_ivp")

FloatArray = npt.NDArray[np.float64]

ExactModel = Literal["memo", "lagrange"]
Model = Literal["memo", "lagrange", "craig"]
StartName = Literal["at_rest", "inertially_fixed"]
CaseAngleConvention = Literal["eq_2_23", "projection", "tilt_vector"]
OdeMethod = Literal["DOP853", "Radau"]
ProgressCallback = Callable[[float, str], None]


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
