"""Small checks and conversions shared by the ETG modules (TM-568): spin, sample times, start state, scales."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from dmhub.science.dynamics.gyro.parameters import EtgParameters, FloatArray, tuning_speed_rad_s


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


def _theta_t(theta_x: FloatArray, theta_y: FloatArray, beta: float) -> FloatArray:
    return np.asarray(theta_x * math.cos(beta) + theta_y * math.sin(beta))


def _grid_axis(name: str, values: Sequence[float]) -> FloatArray:
    array = np.asarray(values, dtype=np.float64).ravel()
    if array.size == 0 or not np.all(np.isfinite(array)):
        raise ValueError(f"{name}={list(values)!r} must be a non-empty sequence of finite numbers")
    return array
