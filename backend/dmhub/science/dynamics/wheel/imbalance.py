"""Static and dynamic imbalance from the 1N line amplitudes across speeds (eqs. 10.1.2-5 … 10.1.2-8).

Imbalance in kg m and kg m² (the g·cm and g·cm² figures are reported alongside; 1 kg m = 1e5 g cm,
1 kg m² = 1e7 g cm²).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.dynamics.wheel._common import (
    KG_M2_TO_G_CM2,
    KG_M_TO_G_CM,
    FloatArray,
    _fit_through_origin,
    _float_1d,
)


@dataclass(frozen=True)
class ImbalanceResult:
    """Static U_s [kg m] and dynamic U_d [kg m²] imbalance from 1N amplitudes (0-p) across speeds.

    ``None`` where the corresponding amplitudes were not given. Standard errors are those of the
    least-squares slope through the origin against Ω².
    """

    speed_rad_s: FloatArray
    force_amplitude_n: FloatArray | None
    torque_amplitude_n_m: FloatArray | None
    static_kg_m: float | None
    static_g_cm: float | None
    static_standard_error_kg_m: float | None
    dynamic_kg_m2: float | None
    dynamic_g_cm2: float | None
    dynamic_standard_error_kg_m2: float | None
    amplitude_kind: str = "0-p"


def imbalance_from_1n_lines(
    speed_rad_s: ArrayLike,
    *,
    force_amplitude_n: ArrayLike | None = None,
    torque_amplitude_n_m: ArrayLike | None = None,
) -> ImbalanceResult:
    """Static and dynamic imbalance from the 1N line amplitudes by least squares through the origin.

    F = U_s·Ω² (eq. 10.1.2-6) and T = U_d·Ω² (eq. 10.1.2-8), hence U = Σ A_k Ω_k² / Σ Ω_k⁴.

    Parameters
    ----------
    speed_rad_s : array_like, shape (n_speed,)
        Wheel speeds Ω [rad/s], > 0.
    force_amplitude_n : array_like, shape (n_speed,), optional
        0-p amplitude of the 1N line of one radial force component (or the magnitude of the rotating
        radial force) [N].
    torque_amplitude_n_m : array_like, shape (n_speed,), optional
        0-p amplitude of the 1N line of one radial torque component [N m].
    """
    speed = _float_1d("speed_rad_s", speed_rad_s)
    if np.any(speed <= 0.0):
        raise ValueError("speed_rad_s must be positive")
    if force_amplitude_n is None and torque_amplitude_n_m is None:
        raise ValueError("give force_amplitude_n, torque_amplitude_n_m or both")
    omega2 = speed**2

    def fit(name: str, values: ArrayLike | None) -> tuple[FloatArray | None, float | None, float | None]:
        if values is None:
            return None, None, None
        amplitude = _float_1d(name, values)
        if amplitude.shape != speed.shape:
            raise ValueError(f"{name} has {amplitude.size} values but speed_rad_s has {speed.size}")
        if np.any(amplitude < 0.0):
            raise ValueError(f"{name} must be >= 0 (0-p amplitudes)")
        coefficient, stderr, _ = _fit_through_origin(omega2, amplitude)
        return amplitude, coefficient, stderr

    force, u_s, u_s_err = fit("force_amplitude_n", force_amplitude_n)
    torque, u_d, u_d_err = fit("torque_amplitude_n_m", torque_amplitude_n_m)
    return ImbalanceResult(
        speed_rad_s=speed,
        force_amplitude_n=force,
        torque_amplitude_n_m=torque,
        static_kg_m=u_s,
        static_g_cm=None if u_s is None else u_s * KG_M_TO_G_CM,
        static_standard_error_kg_m=u_s_err,
        dynamic_kg_m2=u_d,
        dynamic_g_cm2=None if u_d is None else u_d * KG_M2_TO_G_CM2,
        dynamic_standard_error_kg_m2=u_d_err,
    )
