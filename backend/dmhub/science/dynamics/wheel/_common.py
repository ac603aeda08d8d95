"""Names and checks shared by the wheel modules (§10.1, App. V): components, units, literals, lazy scipy."""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_module

ndimage = lazy_module("scipy.ndimage")
optimize = lazy_module("scipy.optimize")
signal = lazy_module("scipy.signal")

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

COMPONENTS: tuple[str, ...] = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
COMPONENT_UNITS: dict[str, str] = {"Fx": "N", "Fy": "N", "Fz": "N", "Mx": "N m", "My": "N m", "Mz": "N m"}
KG_M_TO_G_CM = 1.0e5
KG_M2_TO_G_CM2 = 1.0e7

RotatingRing = Literal["inner", "outer"]
SpeedUnit = Literal["rad/s", "Hz"]
Transmitted = Literal["spring_and_damper", "spring_only"]
WhirlSense = Literal["forward", "backward"]
ExcitationSense = Literal["forward", "backward", "planar"]
ModeModel = Literal["auto", "fit", "exclude"]
MODE_MODELS: tuple[str, ...] = ("auto", "fit", "exclude")
BearingLineKind = Literal["cage", "ball_spin", "ball_defect", "outer_race", "inner_race"]
BEARING_LINE_KINDS: tuple[str, ...] = ("cage", "ball_spin", "ball_defect", "outer_race", "inner_race")


def _float_1d(name: str, values: ArrayLike, *, min_size: int = 1) -> FloatArray:
    array = np.asarray(values, dtype=np.float64)
    if array.ndim == 0:
        array = array.reshape(1)
    if array.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {array.shape}")
    if array.size < min_size:
        raise ValueError(f"{name} needs at least {min_size} values, got {array.size}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} contains non-finite values")
    return array


def _fit_through_origin(x: FloatArray, y: FloatArray) -> tuple[float, float, float]:
    """Least squares y ≈ b·x through the origin; returns (b, standard error of b, residual rms)."""
    solution, _, _, _ = np.linalg.lstsq(x[:, np.newaxis], y, rcond=None)
    coefficient = float(solution[0])
    residual = y - coefficient * x
    n = x.size
    rss = float(residual @ residual)
    sxx = float(x @ x)
    stderr = math.sqrt(rss / (n - 1) / sxx) if n > 1 and sxx > 0.0 else math.nan
    return coefficient, stderr, math.sqrt(rss / n)
