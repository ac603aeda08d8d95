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

One idea a module: ``parameters`` (ETG parameters, case vibration), ``equations`` (the memo's
nonlinear equations, Craig's linear system, starting states, equations of motion, case-frame angles),
``responses`` (simulated and Craig responses), ``validity`` (the Craig error and its map).
"""

from __future__ import annotations

from dmhub.science.dynamics.gyro.equations import (
    CraigLinearSystem,
    HingeState,
    RightHandSide,
    case_frame_angles,
    craig_linear_system,
    equations_of_motion,
    initial_state,
    memo_accelerations,
)
from dmhub.science.dynamics.gyro.parameters import (
    CaseAngleConvention,
    CaseVibration,
    EtgParameters,
    ExactModel,
    FloatArray,
    Model,
    OdeMethod,
    ProgressCallback,
    StartName,
    drift_free_speed_rad_s,
    shaft_angular_velocity,
    tuning_speed_rad_s,
)
from dmhub.science.dynamics.gyro.responses import EtgResponse, craig_response, simulate_etg
from dmhub.science.dynamics.gyro.validity import CraigError, ValidityMap, craig_error, validity_map

__all__ = [
    "CaseAngleConvention",
    "CaseVibration",
    "CraigError",
    "CraigLinearSystem",
    "EtgParameters",
    "EtgResponse",
    "ExactModel",
    "FloatArray",
    "HingeState",
    "Model",
    "OdeMethod",
    "ProgressCallback",
    "RightHandSide",
    "StartName",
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
