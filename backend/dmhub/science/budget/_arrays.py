"""Array checks shared by the budget modules: shapes, finiteness and frequency grids.

Each names the parameter and the offending shape or value in its ``ValueError`` (the science layer's
convention, as :mod:`dmhub.science.validate` for scalars).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


def real_array(name: str, value: ArrayLike, *, ndim: int | None = None) -> FloatArray:
    """A finite real float64 array (of ``ndim`` axes when given)."""
    array = np.asarray(value)
    if np.iscomplexobj(array):
        raise ValueError(f"{name} must be real-valued (got dtype {array.dtype})")
    if array.dtype.kind not in "biuf":
        raise ValueError(f"{name} must be a numeric array (got dtype {array.dtype})")
    out = np.asarray(array, dtype=np.float64)
    if ndim is not None and out.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} axes, got shape {out.shape}")
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{name} contains non-finite values (NaN or inf)")
    return out


def complex_array(name: str, value: ArrayLike, *, ndim: int | None = None) -> ComplexArray:
    """A finite complex128 array (of ``ndim`` axes when given); real input is accepted."""
    array = np.asarray(value)
    if array.dtype.kind not in "biufc":
        raise ValueError(f"{name} must be a numeric array (got dtype {array.dtype})")
    out = np.asarray(array, dtype=np.complex128)
    if ndim is not None and out.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} axes, got shape {out.shape}")
    if not np.all(np.isfinite(out)):
        raise ValueError(f"{name} contains non-finite values (NaN or inf)")
    return out


def frequency_grid(name: str, value: ArrayLike, *, min_size: int = 1) -> FloatArray:
    """A 1-D, finite, non-negative, strictly increasing frequency grid [Hz]."""
    f = real_array(name, value, ndim=1)
    if f.size < min_size:
        raise ValueError(f"{name} must hold at least {min_size} frequencies, got {f.size}")
    if np.any(f < 0.0):
        raise ValueError(f"{name} must be >= 0 Hz, got min {float(f.min())!r}")
    if np.any(np.diff(f) <= 0.0):
        raise ValueError(f"{name} must be strictly increasing")
    return f


def check_shape(name: str, array: NDArray[np.generic], shape: tuple[int | None, ...]) -> None:
    """``array.shape`` matches ``shape`` (``None`` = any length on that axis)."""
    ok = array.ndim == len(shape) and all(
        want is None or have == want for have, want in zip(array.shape, shape, strict=True)
    )
    if not ok:
        wanted = "(" + ", ".join("*" if s is None else str(s) for s in shape) + ")"
        raise ValueError(f"{name} must have shape {wanted}, got {array.shape}")
