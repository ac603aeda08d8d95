"""Rigorous Lagrangian model of the single-gimbal elastically supported gyro (beyond NAL TM-568).

The memo's "exact" equations (TM-568 eqs. 2.14-2.22) take the rotor's equation about its own axis
``x_r`` and replace the gimbal's reaction by ``-T_x1 cos(theta_y)``.  The gimbal, however, can push on
the rotor with any torque perpendicular to the rotor hinge ``y_1``, i.e. also about ``z_1``: that is the
path of the torque with which the spin motor keeps the rotor turning.  Writing the rotor's torque as
``-T_x1 i_1 + tau_z k_1 - K_y1 theta_y j_1`` and eliminating the unknown ``tau_z`` gives the correct
``theta_x`` equation ``Hdot_rotor . i_1 + Hdot_gimbal . i_1 + K_x1 theta_x = 0`` with
``Hdot_rotor . i_1 = cos(theta_y) [Hdot_rotor]_xr + sin(theta_y) [Hdot_rotor]_zr``; the memo's equation
is this one with ``tau_z = 0`` (see :func:`dmhub.science.dynamics.gyro.memo_accelerations`).  The
``theta_y`` equations coincide, and so do the ``theta_x`` equations when ``theta_y = 0``.

The omission is not small.  The single gimbal is a Cardan joint: a rotor tilted by ``theta`` from the
shaft turns at a non-uniform rate (between ``N cos theta`` and ``N / cos theta``), and the torque that
enforces it, ``tau_z ~ C N² theta²``, reaches the ``theta_x`` equation multiplied by ``sin theta_y``.
With table 1 ``C N² = 89 N m/rad`` against ``K_x1 = 0.079 N m/rad``, so this third-order term
outweighs the springs at a few degrees of tilt.  The memo's equations are therefore not those of any
conservative system: with the case at rest their Jacobi integral drifts by tens of per cent of the
hinge motion's share within 0.1 s (42 % from theta = (0.3, -0.2) rad), where this model, integrated at
rtol 1e-10, holds it to 4e-10 of that share and 3e-11 of ``h`` (see the tests).

Here the equations follow from Lagrange's equations for the two generalised coordinates
``q = (theta_x, theta_y)`` (gimbal about the shaft, rotor about the gimbal).  The shaft's motion relative
to inertial space -- the case motion plus the prescribed spin relative to the case -- enters only
through the shaft angular velocity ``w(t)`` (shaft-frame components, TM-568 eq. 2.3) and its rate, so
the spin-drive torque does no virtual work and never appears.

Generic rigid-body structure.  For each body ``b`` (gimbal, rotor) the body-frame angular velocity is
affine in the rates, ``omega_b = J_b(q) qdot + c_b(q, w)`` (TM-568 eqs. 2.4, 2.5).  With the principal
inertia ``I_b`` the kinetic energy is ``T = sum_b 1/2 omega_b^T I_b omega_b`` and ``V = 1/2 K_x1
theta_x^2 + 1/2 K_y1 theta_y^2``.  Differentiating exactly,

* momenta ``p = dL/dqdot = sum_b J_b^T I_b omega_b``;
* mass matrix ``M(q) = sum_b J_b^T I_b J_b``;
* ``d/dt p = M qddot + sum_b [J_b^T I_b (Jdot_b qdot + cdot_b) + Jdot_b^T I_b omega_b]`` with
  ``Jdot_b = sum_k dJ_b/dq_k qdot_k`` and ``cdot_b = sum_k dc_b/dq_k qdot_k + dc_b/dw wdot``;
* ``dL/dq_k = sum_b (dJ_b/dq_k qdot + dc_b/dq_k)^T I_b omega_b - K_k q_k``;

and Lagrange's equations ``d/dt p - dL/dq = Q`` are solved for ``qddot``.  The derivatives of the
rotation matrices (eqs. 1.1, 1.2) are written out by hand below; the test suite checks them against
finite differences of the Lagrangian and checks the result against the Newton-Euler form
``sum_b J_b^T (I_b omegadot_b + omega_b x I_b omega_b)``.

With the case at rest and a constant spin, ``w`` is constant, the Lagrangian is time-invariant and the
Jacobi integral ``h = qdot . p - L`` is conserved (:meth:`GimbalRotorLagrangian.jacobi_integral`).

Generalised forces (all zero in TM-568 table 1): hinge and rotor-case damping ``-D qdot`` on each
coordinate, and the drag torque ``T_D k`` on the rotor (``k`` the shaft spin axis ``z``, TM-568
eq. 2.11), whose generalised components are ``T_D k . i_1 = 0`` and ``T_D k . j_1 = T_D sin(theta_x)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

Vec3 = tuple[float, float, float]
Vec2 = tuple[float, float]
_ZERO3: Vec3 = (0.0, 0.0, 0.0)


def _dot(a: Vec3, b: Vec3) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _scaled(inertia: Vec3, v: Vec3) -> Vec3:
    return (inertia[0] * v[0], inertia[1] * v[1], inertia[2] * v[2])


def _mul(alpha: float, v: Vec3) -> Vec3:
    return (alpha * v[0], alpha * v[1], alpha * v[2])


def _add(a: Vec3, b: Vec3) -> Vec3:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def _axpy(alpha: float, x: Vec3, y: Vec3) -> Vec3:
    return (alpha * x[0] + y[0], alpha * x[1] + y[1], alpha * x[2] + y[2])


def _cross(a: Vec3, b: Vec3) -> Vec3:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _rot1(c: float, s: float, v: Vec3) -> Vec3:
    """``[lambda]_1 v`` (TM-568 eq. 1.1) with ``c, s = cos, sin lambda``."""
    return (v[0], c * v[1] + s * v[2], -s * v[1] + c * v[2])


def _rot1_prime(c: float, s: float, v: Vec3) -> Vec3:
    """``d[lambda]_1/dlambda v``."""
    return (0.0, -s * v[1] + c * v[2], -c * v[1] - s * v[2])


def _rot2(c: float, s: float, v: Vec3) -> Vec3:
    """``[lambda]_2 v`` (TM-568 eq. 1.2)."""
    return (c * v[0] - s * v[2], v[1], s * v[0] + c * v[2])


def _rot2_prime(c: float, s: float, v: Vec3) -> Vec3:
    """``d[lambda]_2/dlambda v``."""
    return (-s * v[0] - c * v[2], 0.0, c * v[0] - s * v[2])


class BodyKinematics(NamedTuple):
    """Affine angular-velocity map of one body, ``omega = J qdot + c`` (body-frame components).

    Attributes
    ----------
    jacobian_columns : ``(dω/dθ̇_x, dω/dθ̇_y)``, the partial angular velocities.
    jacobian_derivatives : ``((dJ/dθ_x columns), (dJ/dθ_y columns))``.
    drift_rad_s : ``c(q, w)``, the angular velocity with the hinges locked [rad/s].
    drift_derivatives : ``(dc/dθ_x, dc/dθ_y)`` [rad/s per rad].
    drift_rate_rad_s2 : ``dc/dw · wdot`` [rad/s²].
    inertia_nms2 : principal moments of inertia about the body axes [N m s²].
    """

    jacobian_columns: tuple[Vec3, Vec3]
    jacobian_derivatives: tuple[tuple[Vec3, Vec3], tuple[Vec3, Vec3]]
    drift_rad_s: Vec3
    drift_derivatives: tuple[Vec3, Vec3]
    drift_rate_rad_s2: Vec3
    inertia_nms2: Vec3

    def angular_velocity(self, qdot: Vec2) -> Vec3:
        """``omega = J qdot + c`` [rad/s]."""
        j0, j1 = self.jacobian_columns
        return _axpy(qdot[0], j0, _axpy(qdot[1], j1, self.drift_rad_s))


@dataclass(frozen=True)
class GimbalRotorLagrangian:
    """Lagrangian model of a rotor on a single gimbal with hinge springs (shaft motion prescribed).

    Parameters
    ----------
    rotor_inertia_nms2 : ``(A, B, C)`` about the rotor axes ``x_r, y_r, z_r`` [N m s²].
    gimbal_inertia_nms2 : ``(A1, B1, C1)`` about the gimbal axes ``x_1, y_1, z_1`` [N m s²].
    stiffness_nm_per_rad : ``(K_x1, K_y1)`` hinge torsional stiffness [N m/rad].
    damping_nms : generalised viscous damping on ``(theta_x, theta_y)`` [N m s] (hinge plus rotor-case).
    drag_torque_nm : drag torque ``T_D`` along the spin axis ``k`` (negative opposes the spin) [N m].
    """

    rotor_inertia_nms2: Vec3
    gimbal_inertia_nms2: Vec3
    stiffness_nm_per_rad: Vec2
    damping_nms: Vec2 = (0.0, 0.0)
    drag_torque_nm: float = 0.0

    def __post_init__(self) -> None:
        for name in ("rotor_inertia_nms2", "gimbal_inertia_nms2"):
            values = getattr(self, name)
            if len(values) != 3 or not all(math.isfinite(v) and v > 0.0 for v in values):
                raise ValueError(f"{name}={values!r} must be three positive finite moments of inertia")
        for name in ("stiffness_nm_per_rad", "damping_nms"):
            values = getattr(self, name)
            if len(values) != 2 or not all(math.isfinite(v) and v >= 0.0 for v in values):
                raise ValueError(f"{name}={values!r} must be two non-negative finite values")
        if not math.isfinite(self.drag_torque_nm):
            raise ValueError(f"drag_torque_nm={self.drag_torque_nm!r} must be finite")

    # -- kinematics (TM-568 eqs. 2.4, 2.5) ------------------------------------------------------------

    def body_kinematics(self, q: Vec2, w: Vec3, wdot: Vec3) -> tuple[BodyKinematics, BodyKinematics]:
        """Angular-velocity maps of (gimbal, rotor) and their exact derivatives.

        Parameters
        ----------
        q : hinge angles ``(theta_x, theta_y)`` [rad].
        w : shaft angular velocity relative to inertial space, shaft-frame components [rad/s] (eq. 2.3).
        wdot : time derivative of ``w``'s components [rad/s²].
        """
        cx, sx = math.cos(q[0]), math.sin(q[0])
        cy, sy = math.cos(q[1]), math.sin(q[1])
        # Gimbal: omega_1 = [theta_x]_1 w + (theta_x_dot, 0, 0)  (eq. 2.5).
        gimbal_drift = _rot1(cx, sx, w)
        gimbal_drift_dx = _rot1_prime(cx, sx, w)
        gimbal = BodyKinematics(
            jacobian_columns=((1.0, 0.0, 0.0), _ZERO3),
            jacobian_derivatives=((_ZERO3, _ZERO3), (_ZERO3, _ZERO3)),
            drift_rad_s=gimbal_drift,
            drift_derivatives=(gimbal_drift_dx, _ZERO3),
            drift_rate_rad_s2=_rot1(cx, sx, wdot),
            inertia_nms2=self.gimbal_inertia_nms2,
        )
        # Rotor: omega_r = [theta_y]_2 ([theta_x]_1 w + (theta_x_dot, theta_y_dot, 0))  (eq. 2.4).
        rotor = BodyKinematics(
            jacobian_columns=((cy, 0.0, sy), (0.0, 1.0, 0.0)),
            jacobian_derivatives=((_ZERO3, _ZERO3), ((-sy, 0.0, cy), _ZERO3)),
            drift_rad_s=_rot2(cy, sy, gimbal_drift),
            drift_derivatives=(_rot2(cy, sy, gimbal_drift_dx), _rot2_prime(cy, sy, gimbal_drift)),
            drift_rate_rad_s2=_rot2(cy, sy, _rot1(cx, sx, wdot)),
            inertia_nms2=self.rotor_inertia_nms2,
        )
        return gimbal, rotor

    def angular_velocities(self, q: Vec2, qdot: Vec2, w: Vec3) -> tuple[Vec3, Vec3]:
        """Body-frame angular velocities ``(omega_1, omega_r)`` of gimbal and rotor [rad/s]."""
        gimbal, rotor = self.body_kinematics(q, w, _ZERO3)
        return gimbal.angular_velocity(qdot), rotor.angular_velocity(qdot)

    # -- energies -------------------------------------------------------------------------------------

    def kinetic_energy(self, q: Vec2, qdot: Vec2, w: Vec3) -> float:
        """``T = sum_b 1/2 omega_b^T I_b omega_b`` [J]."""
        total = 0.0
        for body in self.body_kinematics(q, w, _ZERO3):
            omega = body.angular_velocity(qdot)
            total += 0.5 * _dot(omega, _scaled(body.inertia_nms2, omega))
        return total

    def potential_energy(self, q: Vec2) -> float:
        """Hinge spring energy ``1/2 K_x1 theta_x^2 + 1/2 K_y1 theta_y^2`` [J]."""
        kx, ky = self.stiffness_nm_per_rad
        return 0.5 * kx * q[0] * q[0] + 0.5 * ky * q[1] * q[1]

    def lagrangian(self, q: Vec2, qdot: Vec2, w: Vec3) -> float:
        """``L = T - V`` [J]."""
        return self.kinetic_energy(q, qdot, w) - self.potential_energy(q)

    def momenta(self, q: Vec2, qdot: Vec2, w: Vec3) -> Vec2:
        """Generalised momenta ``p = dL/dqdot = sum_b J_b^T I_b omega_b`` [N m s]."""
        px = py = 0.0
        for body in self.body_kinematics(q, w, _ZERO3):
            h = _scaled(body.inertia_nms2, body.angular_velocity(qdot))
            px += _dot(body.jacobian_columns[0], h)
            py += _dot(body.jacobian_columns[1], h)
        return px, py

    def jacobi_integral(self, q: Vec2, qdot: Vec2, w: Vec3) -> float:
        """Jacobi (energy-like) integral ``h = qdot . p - L`` [J]; conserved when ``w`` is constant."""
        px, py = self.momenta(q, qdot, w)
        return qdot[0] * px + qdot[1] * py - self.lagrangian(q, qdot, w)

    def mass_matrix(self, q: Vec2) -> tuple[Vec2, Vec2]:
        """``M(q) = sum_b J_b^T I_b J_b`` (rows) [N m s²]."""
        return _mass_matrix(self.body_kinematics(q, _ZERO3, _ZERO3))

    # -- equations of motion ---------------------------------------------------------------------------

    def velocity_forces(self, q: Vec2, qdot: Vec2, w: Vec3, wdot: Vec3) -> Vec2:
        """``d/dt p - dL/dq`` with ``qddot = 0``, i.e. all inertial terms except ``M qddot`` [N m].

        Excludes the spring (it is added in :meth:`accelerations`).
        """
        return _velocity_forces(self.body_kinematics(q, w, wdot), qdot)

    def generalized_forces(self, q: Vec2, qdot: Vec2) -> Vec2:
        """Spring, damping and drag generalised forces ``Q - dV/dq`` [N m]."""
        kx, ky = self.stiffness_nm_per_rad
        dx, dy = self.damping_nms
        return (
            -kx * q[0] - dx * qdot[0],
            -ky * q[1] - dy * qdot[1] + self.drag_torque_nm * math.sin(q[0]),
        )

    def accelerations(self, q: Vec2, qdot: Vec2, w: Vec3, wdot: Vec3) -> Vec2:
        """Solve Lagrange's equations ``M qddot = Q - dV/dq - (d/dt p - dL/dq)|_{qddot=0}`` [rad/s²]."""
        bodies = self.body_kinematics(q, w, wdot)
        (m00, m01), (_, m11) = _mass_matrix(bodies)
        vx, vy = _velocity_forces(bodies, qdot)
        fx, fy = self.generalized_forces(q, qdot)
        rx, ry = fx - vx, fy - vy
        det = m00 * m11 - m01 * m01
        return (m11 * rx - m01 * ry) / det, (m00 * ry - m01 * rx) / det

    def momentum_rates(self, q: Vec2, qdot: Vec2, qddot: Vec2, w: Vec3, wdot: Vec3) -> tuple[Vec3, Vec3]:
        """Inertial angular-momentum rates ``I omegadot + omega x I omega`` of (gimbal, rotor).

        Body-frame components [N m] (Euler's equations, TM-568 eqs. 2.9, 2.12, 2.13).  Used to check
        the Lagrangian equations against the Newton-Euler form and to express the memo's equations.
        """
        rates: list[Vec3] = []
        for body in self.body_kinematics(q, w, wdot):
            inertia = body.inertia_nms2
            omega = body.angular_velocity(qdot)
            (dj0_dx, dj1_dx), (dj0_dy, dj1_dy) = body.jacobian_derivatives
            j0, j1 = body.jacobian_columns
            dc_dx, dc_dy = body.drift_derivatives
            jdot0 = _axpy(qdot[0], dj0_dx, _mul(qdot[1], dj0_dy))
            jdot1 = _axpy(qdot[0], dj1_dx, _mul(qdot[1], dj1_dy))
            omega_dot = _axpy(qddot[0], j0, _axpy(qddot[1], j1, body.drift_rate_rad_s2))
            omega_dot = _axpy(qdot[0], jdot0, _axpy(qdot[1], jdot1, omega_dot))
            omega_dot = _axpy(qdot[0], dc_dx, _axpy(qdot[1], dc_dy, omega_dot))
            rates.append(_add(_scaled(inertia, omega_dot), _cross(omega, _scaled(inertia, omega))))
        return rates[0], rates[1]


def _mass_matrix(bodies: tuple[BodyKinematics, BodyKinematics]) -> tuple[Vec2, Vec2]:
    m00 = m01 = m11 = 0.0
    for body in bodies:
        j0, j1 = body.jacobian_columns
        ij0 = _scaled(body.inertia_nms2, j0)
        m00 += _dot(j0, ij0)
        m01 += _dot(j1, ij0)
        m11 += _dot(j1, _scaled(body.inertia_nms2, j1))
    return (m00, m01), (m01, m11)


def _velocity_forces(bodies: tuple[BodyKinematics, BodyKinematics], qdot: Vec2) -> Vec2:
    out = [0.0, 0.0]
    for body in bodies:
        inertia = body.inertia_nms2
        omega = body.angular_velocity(qdot)
        h = _scaled(inertia, omega)
        (dj0_dx, dj1_dx), (dj0_dy, dj1_dy) = body.jacobian_derivatives
        jdot0 = _axpy(qdot[0], dj0_dx, _mul(qdot[1], dj0_dy))
        jdot1 = _axpy(qdot[0], dj1_dx, _mul(qdot[1], dj1_dy))
        dc_dx, dc_dy = body.drift_derivatives
        cdot = _axpy(qdot[0], dc_dx, _axpy(qdot[1], dc_dy, body.drift_rate_rad_s2))
        # omega_dot - J qddot
        accel_rest = _add(_axpy(qdot[0], jdot0, _mul(qdot[1], jdot1)), cdot)
        i_accel = _scaled(inertia, accel_rest)
        j0, j1 = body.jacobian_columns
        domega_dx = _axpy(qdot[0], dj0_dx, _axpy(qdot[1], dj1_dx, dc_dx))
        domega_dy = _axpy(qdot[0], dj0_dy, _axpy(qdot[1], dj1_dy, dc_dy))
        out[0] += _dot(j0, i_accel) + _dot(jdot0, h) - _dot(domega_dx, h)
        out[1] += _dot(j1, i_accel) + _dot(jdot1, h) - _dot(domega_dy, h)
    return out[0], out[1]
