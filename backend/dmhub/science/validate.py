"""The input checks of the science layer, defined once.

Every check names the offending parameter and value in its ``ValueError`` (architecture convention 1:
"validate first; raise ``ValueError`` with the offending value") and returns the value in the type the
numerics use (a Python ``float``, a float64 array, a tuple of floats). A number is an ``int``, ``float`` or
numpy integer/floating scalar (or a 0-d numeric array), never a ``bool``; strings are refused.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def as_number(value: object) -> float | None:
    """``float(value)`` for a real number (not bool, not a string), else ``None``."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        return float(value)
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        return None
    return float(value)


def is_integer(value: object) -> bool:
    """Whether ``value`` is an integer (Python or numpy), not a bool."""
    return isinstance(value, (int, np.integer)) and not isinstance(value, bool)


def check_name(name: str, value: object) -> str:
    """A non-empty string (an axis, a unit, a label)."""
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"{name}={value!r} must be a non-empty string")
    return value


def check_finite(name: str, value: object) -> float:
    """A finite real number."""
    out = as_number(value)
    if out is None or not math.isfinite(out):
        raise ValueError(f"{name}={value!r} must be a finite number")
    return out


def check_positive(name: str, value: object) -> float:
    """A finite number > 0."""
    out = check_finite(name, value)
    if out <= 0.0:
        raise ValueError(f"{name}={value!r} must be > 0")
    return out


def check_non_negative(name: str, value: object) -> float:
    """A finite number >= 0."""
    out = check_finite(name, value)
    if out < 0.0:
        raise ValueError(f"{name}={value!r} must be >= 0")
    return out


def check_optional_positive(name: str, value: object) -> float | None:
    """``None``, or a finite number > 0."""
    return None if value is None else check_positive(name, value)


def check_fs(fs: object, name: str = "fs") -> float:
    """A sampling frequency: a finite number > 0 [Hz]."""
    value = as_number(fs)
    if value is None or not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name}={fs!r} must be a positive finite sampling frequency [Hz]")
    return value


def check_choice(name: str, value: object, allowed: Sequence[str]) -> str:
    """One of ``allowed``."""
    if value not in allowed:
        raise ValueError(f"{name}={value!r} is not one of {', '.join(map(repr, allowed))}")
    return str(value)


def check_integer(name: str, value: object, *, minimum: int) -> int:
    """An integer >= ``minimum``."""
    if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or int(value) < minimum:
        raise ValueError(f"{name}={value!r} must be an integer >= {minimum}")
    return int(value)


def as_signal(x: ArrayLike, name: str = "x") -> FloatArray:
    """Samples along the last axis (leading axes are channels) as float64: real, numeric, non-empty and
    finite."""
    array = np.asarray(x)
    if np.iscomplexobj(array):
        raise ValueError(f"{name} must be real-valued (got dtype {array.dtype})")
    if array.dtype.kind not in "biuf":
        raise ValueError(f"{name} must be a numeric array (got dtype {array.dtype})")
    array = np.asarray(array, dtype=np.float64)
    if array.ndim == 0:
        raise ValueError(f"{name} must have at least one axis of samples (got a scalar)")
    if array.shape[-1] == 0 or array.size == 0:
        raise ValueError(f"{name} is empty (shape {array.shape}); the last axis holds the samples")
    if not np.all(np.isfinite(array)):
        n_bad = int(np.count_nonzero(~np.isfinite(array)))
        raise ValueError(f"{name} contains {n_bad} non-finite value(s) (NaN or inf)")
    return array


def float_tuple(
    name: str,
    values: object,
    *,
    min_size: int = 0,
    positive: bool = False,
    non_negative: bool = False,
    increasing: bool = False,
) -> tuple[float, ...]:
    """A 1-D sequence of finite numbers as a tuple of Python floats (what a stored model holds)."""
    arr = np.asarray(values, dtype=np.float64)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {arr.shape}")
    if arr.size < min_size:
        raise ValueError(f"{name} must hold at least {min_size} values, got {arr.size}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (NaN/inf cannot be stored)")
    if positive and np.any(arr <= 0.0):
        raise ValueError(f"{name} must be > 0, got min {float(arr.min())!r}")
    if non_negative and np.any(arr < 0.0):
        raise ValueError(f"{name} must be >= 0, got min {float(arr.min())!r}")
    if increasing and np.any(np.diff(arr) <= 0.0):
        raise ValueError(f"{name} must be strictly increasing")
    return tuple(float(v) for v in arr)


def optional_float_tuple(name: str, values: object, size: int) -> tuple[float, ...] | None:
    """``None``, or :func:`float_tuple` of ``size`` values (one per frequency)."""
    if values is None:
        return None
    out = float_tuple(name, values)
    if len(out) != size:
        raise ValueError(f"{name} has {len(out)} values but there are {size} frequencies")
    return out


__all__ = [
    "as_number",
    "as_signal",
    "check_choice",
    "check_finite",
    "check_fs",
    "check_integer",
    "check_name",
    "check_non_negative",
    "check_optional_positive",
    "check_positive",
    "float_tuple",
    "is_integer",
    "optional_float_tuple",
]
