"""Responses of the ETG: the exact models integrated in time and Craig's linear closed form
(TM-568 eqs. 2.24-2.26).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from dmhub.science.dynamics.gyro._helpers import _sample_times, _spin, _theta_t
from dmhub.science.dynamics.gyro.equations import (
    CraigLinearSystem,
    HingeState,
    case_frame_angles,
    craig_linear_system,
    equations_of_motion,
    initial_state,
)
from dmhub.science.dynamics.gyro.parameters import (
    CaseAngleConvention,
    CaseVibration,
    EtgParameters,
    FloatArray,
    Model,
    OdeMethod,
    StartName,
    solve_ivp,
    sp_linalg,
)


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
