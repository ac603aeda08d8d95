"""``dmhub.science.budget.frames`` against hand cases, ``np.cross`` and scipy's rotations (DOMAIN.md §9)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from dmhub.science.budget import (
    rotation_from_euler_deg,
    rotation_is_proper,
    skew,
    transform_dynamic_mass,
    wrench_transform,
)
from dmhub.science.budget.frames import EULER_ORDERS
from dmhub.science.mass import static_mass_matrix

vectors = st.lists(st.floats(-10.0, 10.0), min_size=3, max_size=3).map(np.array)
angles = st.floats(-180.0, 180.0)


def _random_rotation(seed: int) -> np.ndarray:
    return np.asarray(Rotation.random(random_state=seed).as_matrix())


def test_force_along_x_at_unit_y_gives_minus_mz() -> None:
    """M = r × F: (0, 1, 0) × (F, 0, 0) = (0, 0, −F)."""
    F = 3.0
    w = wrench_transform([0.0, 1.0, 0.0], np.eye(3)) @ np.array([F, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(w, [F, 0, 0, 0, 0, -F], atol=1e-15)


def test_force_along_z_at_unit_x_gives_minus_my() -> None:
    """(1, 0, 0) × (0, 0, F) = (0, −F, 0)."""
    w = wrench_transform([1.0, 0.0, 0.0], np.eye(3)) @ np.array([0, 0, 2.0, 0, 0, 0])
    np.testing.assert_allclose(w, [0, 0, 2.0, 0, -2.0, 0], atol=1e-15)


def test_interface_torque_is_not_moved_by_the_translation() -> None:
    w = wrench_transform([4.0, -2.0, 7.0], np.eye(3)) @ np.array([0, 0, 0, 1.0, 2.0, 3.0])
    np.testing.assert_allclose(w, [0, 0, 0, 1.0, 2.0, 3.0], atol=1e-15)


def test_rotation_then_translation_hand_case() -> None:
    """Interface rotated 90° about Z (interface x → spacecraft y) at r = (1, 0, 0): an interface force F
    along x is F along spacecraft y, and M = (1, 0, 0) × (0, F, 0) = (0, 0, F); an interface torque
    about x becomes a torque about spacecraft y."""
    R = rotation_from_euler_deg(0.0, 0.0, 90.0)
    np.testing.assert_allclose(R @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], atol=1e-15)
    T = wrench_transform([1.0, 0.0, 0.0], R)
    np.testing.assert_allclose(T @ [5.0, 0, 0, 0, 0, 0], [0, 5.0, 0, 0, 0, 5.0], atol=1e-14)
    np.testing.assert_allclose(T @ [0, 0, 0, 2.0, 0, 0], [0, 0, 0, 0, 2.0, 0], atol=1e-14)


@settings(max_examples=40, deadline=None)
@given(r=vectors, v=vectors)
def test_skew_is_the_cross_product(r: np.ndarray, v: np.ndarray) -> None:
    np.testing.assert_allclose(skew(r) @ v, np.cross(r, v), atol=1e-12)
    np.testing.assert_allclose(skew(r).T, -skew(r), atol=0)


@settings(max_examples=40, deadline=None)
@given(r=vectors, F=vectors, M=vectors, seed=st.integers(0, 10_000))
def test_wrench_transform_against_the_definition(
    r: np.ndarray, F: np.ndarray, M: np.ndarray, seed: int
) -> None:
    """F = R F_if, M = R M_if + r × (R F_if) (DOMAIN.md §9), with np.cross as the reference."""
    R = _random_rotation(seed)
    w = wrench_transform(r, R) @ np.concatenate([F, M])
    np.testing.assert_allclose(w[:3], R @ F, atol=1e-11)
    np.testing.assert_allclose(w[3:], R @ M + np.cross(r, R @ F), atol=1e-10)


@settings(max_examples=40, deadline=None)
@given(r1=vectors, r2=vectors, s1=st.integers(0, 10_000), s2=st.integers(0, 10_000))
def test_transforms_compose_like_frames(r1: np.ndarray, r2: np.ndarray, s1: int, s2: int) -> None:
    """A translation after a rotation: T(r, R) = T(r, I)·T(0, R); two frames in a chain:
    T(r1, R1)·T(r2, R2) = T(r1 + R1 r2, R1 R2)."""
    R1, R2 = _random_rotation(s1), _random_rotation(s2)
    np.testing.assert_allclose(
        wrench_transform(r1, R1),
        wrench_transform(r1, np.eye(3)) @ wrench_transform([0, 0, 0], R1),
        atol=1e-12,
    )
    np.testing.assert_allclose(
        wrench_transform(r1, R1) @ wrench_transform(r2, R2),
        wrench_transform(r1 + R1 @ r2, R1 @ R2),
        atol=1e-10,
    )


@settings(max_examples=40, deadline=None)
@given(roll=angles, pitch=angles, yaw=angles, order=st.sampled_from(EULER_ORDERS))
def test_euler_angles_against_scipy(roll: float, pitch: float, yaw: float, order: str) -> None:
    """Intrinsic rotations in ``order`` (scipy's upper-case sequences), roll/pitch/yaw about X/Y/Z."""
    by_axis = {"X": roll, "Y": pitch, "Z": yaw}
    expected = Rotation.from_euler(order, [by_axis[a] for a in order], degrees=True).as_matrix()
    R = rotation_from_euler_deg(roll, pitch, yaw, order=order)
    np.testing.assert_allclose(R, expected, atol=1e-12)
    assert rotation_is_proper(R)


def test_zyx_is_yaw_then_pitch_then_roll() -> None:
    """Rz(yaw)·Ry(pitch)·Rx(roll): pitch 90° sends the body x axis to −z of the reference frame."""
    np.testing.assert_allclose(rotation_from_euler_deg(0, 90, 0) @ [1, 0, 0], [0, 0, -1], atol=1e-15)
    np.testing.assert_allclose(rotation_from_euler_deg(90, 0, 0) @ [0, 1, 0], [0, 0, 1], atol=1e-15)


def test_improper_rotations_are_refused() -> None:
    assert not rotation_is_proper(np.diag([1.0, 1.0, -1.0]))  # a reflection
    assert not rotation_is_proper(2.0 * np.eye(3))
    assert not rotation_is_proper(np.eye(2))
    assert not rotation_is_proper(np.full((3, 3), np.nan))
    with pytest.raises(ValueError, match="proper rotation"):
        wrench_transform([0, 0, 0], np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="shape"):
        wrench_transform([0, 0], np.eye(3))
    with pytest.raises(ValueError, match="order"):
        rotation_from_euler_deg(0, 0, 0, order="ZYZ")
    with pytest.raises(ValueError, match="roll"):
        rotation_from_euler_deg(float("nan"), 0, 0)


@settings(max_examples=30, deadline=None)
@given(r=vectors, m=st.floats(0.1, 50.0), seed=st.integers(0, 10_000))
def test_a_rigid_mass_moves_to_the_static_mass_matrix(r: np.ndarray, m: float, seed: int) -> None:
    """A rigid body (m, inertia I_C about its centre of mass at r): its mass matrix about the centre of
    mass, blockdiag(m·E₃, I_C), moved by T·M·Tᵀ with T = T(r, I), is the static mass matrix about the
    reference point of eq. II.1-38 (``dmhub.science.mass.static_mass_matrix``)."""
    Q = _random_rotation(seed)
    I_c = Q @ np.diag([0.3, 0.5, 0.7]) @ Q.T
    about_cm = np.zeros((6, 6))
    about_cm[:3, :3] = m * np.eye(3)
    about_cm[3:, 3:] = I_c
    moved = transform_dynamic_mass(wrench_transform(r, np.eye(3)), about_cm)
    expected = static_mass_matrix(m, r, I_c, inertia_about="centre_of_mass").matrix
    np.testing.assert_allclose(moved.real, expected, atol=1e-10 * max(1.0, m * float(r @ r)))
    np.testing.assert_allclose(moved.imag, 0.0, atol=0)


def test_transform_dynamic_mass_per_frequency_and_shapes() -> None:
    T = wrench_transform([0.1, 0.2, 0.3], rotation_from_euler_deg(10, 20, 30))
    M = np.arange(3 * 36).reshape(3, 6, 6) * (1 + 0.5j)
    out = transform_dynamic_mass(T, M)
    for i in range(3):
        np.testing.assert_allclose(out[i], T @ M[i] @ T.T, rtol=1e-13)
    with pytest.raises(ValueError, match="M must have shape"):
        transform_dynamic_mass(T, np.ones((6, 5)))
