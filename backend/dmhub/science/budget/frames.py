"""Frames of the installations (DOMAIN.md §9, manual §6.4): a source's wrench at its interface, in the
interface frame, moved to the spacecraft frame about the spacecraft's reference point.

With r the interface point from the reference point and R the rotation interface → spacecraft frame,
F = R·F_if and M = R·M_if + r × (R·F_if): the 6×6 T = [[R, 0], [[r]×·R, R]] on (Fx, Fy, Fz, Mx, My, Mz).
[r]× is the cross-product matrix, [r]×·v = r × v; e.g. a force F along x at r = (0, 1, 0) gives
M = r × F = (0, 0, −F).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.budget._arrays import FloatArray, check_shape, real_array
from dmhub.science.validate import check_finite

#: The Euler orders accepted by :func:`rotation_from_euler_deg` (Tait–Bryan, intrinsic).
EULER_ORDERS = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")


def skew(r: ArrayLike) -> FloatArray:
    """The cross-product matrix [r]× (3, 3) of a vector r (3,): ``skew(r) @ v == np.cross(r, v)``."""
    v = real_array("r", r)
    check_shape("r", v, (3,))
    x, y, z = (float(c) for c in v)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]], dtype=np.float64)


def _rotation(name: str, R: ArrayLike) -> FloatArray:
    matrix = real_array(name, R)
    check_shape(name, matrix, (3, 3))
    if not rotation_is_proper(matrix):
        raise ValueError(f"{name} must be a proper rotation (RᵀR = I, det R = +1 within 1e-9)")
    return matrix


def wrench_transform(r_m: ArrayLike, R: ArrayLike) -> FloatArray:
    """The 6×6 T = [[R, 0], [[r]×·R, R]] (DOMAIN.md §9) moving an interface wrench (F_if, M_if) [N, N·m]
    to the spacecraft-frame wrench about the reference point: F = R·F_if, M = R·M_if + r × (R·F_if).

    ``r_m`` (3,) [m] is the interface point relative to the reference point, in the spacecraft frame —
    the point at which the transfer function's 6 inputs are defined: r = 0 when the structure's model
    gives its FRF at the interface node itself (then T only rotates);
    ``R`` (3, 3) rotates interface-frame components into spacecraft-frame components (a proper rotation,
    else ``ValueError``). T of a translation after a rotation composes as T(r, R) = T(r, I)·T(0, R).
    """
    rotation = _rotation("R", R)
    out = np.zeros((6, 6), dtype=np.float64)
    out[:3, :3] = rotation
    out[3:, 3:] = rotation
    out[3:, :3] = skew(r_m) @ rotation
    return out


def transform_dynamic_mass(T: ArrayLike, M: ArrayLike) -> NDArray[np.complex128]:
    """A dynamic (or static) mass moved like the wrench: M' = T·M·Tᵀ, (6, 6) or (nf, 6, 6).

    M maps the interface's 6 accelerations (linear, angular) to its wrench; the wrench moves by T and
    the motion by Tᵀ (a_if = Tᵀ·a, by the invariance of power), hence T·M·Tᵀ. A rigid mass m at r
    (T = :func:`wrench_transform` (r, I)) gives the static mass matrix about the reference point
    (eq. II.1-38).
    """
    t = real_array("T", T)
    check_shape("T", t, (6, 6))
    m = np.asarray(M)
    if m.dtype.kind not in "biufc" or m.shape[-2:] != (6, 6) or m.ndim not in (2, 3):
        raise ValueError(f"M must have shape (6, 6) or (nf, 6, 6), got {m.shape}")
    mc = np.asarray(m, dtype=np.complex128)
    if not np.all(np.isfinite(mc)):
        raise ValueError("M contains non-finite values (NaN or inf)")
    out: NDArray[np.complex128] = t @ mc @ t.T
    return out


def _axis_rotation(axis: str, angle_rad: float) -> FloatArray:
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    if axis == "X":
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    if axis == "Y":
        return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_from_euler_deg(roll: float, pitch: float, yaw: float, order: str = "ZYX") -> FloatArray:
    """The rotation interface → spacecraft frame (3, 3) from Euler angles [deg]: roll about X, pitch about
    Y, yaw about Z, applied as intrinsic rotations in ``order`` (one of :data:`EULER_ORDERS`).

    The default ``"ZYX"`` is the aerospace sequence R = Rz(yaw)·Ry(pitch)·Rx(roll): yaw first about the
    spacecraft Z axis, then pitch about the new Y axis, then roll about the newest X axis (as
    ``scipy.spatial.transform.Rotation.from_euler("ZYX", [yaw, pitch, roll], degrees=True)``).
    """
    if order not in EULER_ORDERS:
        raise ValueError(f"order={order!r} is not one of {', '.join(map(repr, EULER_ORDERS))}")
    angles = {
        "X": np.deg2rad(check_finite("roll", roll)),
        "Y": np.deg2rad(check_finite("pitch", pitch)),
        "Z": np.deg2rad(check_finite("yaw", yaw)),
    }
    out = np.eye(3)
    for axis in order:
        out = out @ _axis_rotation(axis, float(angles[axis]))
    return np.asarray(out, dtype=np.float64)


def rotation_is_proper(R: ArrayLike, atol: float = 1e-9) -> bool:
    """Whether ``R`` is a finite 3×3 proper rotation: RᵀR = I and det R = +1 within ``atol``."""
    matrix = np.asarray(R)
    if matrix.shape != (3, 3) or matrix.dtype.kind not in "iuf":
        return False
    m = np.asarray(matrix, dtype=np.float64)
    if not np.all(np.isfinite(m)):
        return False
    orthogonal = bool(np.allclose(m.T @ m, np.eye(3), rtol=0.0, atol=atol))
    return orthogonal and abs(float(np.linalg.det(m)) - 1.0) <= atol


__all__ = [
    "EULER_ORDERS",
    "rotation_from_euler_deg",
    "rotation_is_proper",
    "skew",
    "transform_dynamic_mass",
    "wrench_transform",
]
