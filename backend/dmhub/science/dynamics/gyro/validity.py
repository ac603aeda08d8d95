"""The Craig error (TM-568 eqs. 3.2-3.5) and its map over frequency and amplitude."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from dmhub.science.dynamics.gyro._helpers import _grid_axis, _sample_times, _spin
from dmhub.science.dynamics.gyro.equations import HingeState
from dmhub.science.dynamics.gyro.parameters import (
    CaseAngleConvention,
    CaseVibration,
    EtgParameters,
    ExactModel,
    FloatArray,
    OdeMethod,
    ProgressCallback,
    StartName,
)
from dmhub.science.dynamics.gyro.responses import craig_response, simulate_etg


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
