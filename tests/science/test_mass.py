"""Static mass, dynamic mass and coupled response (manual §6.4, App. I, App. II)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.mass import (
    block_diagonal,
    coupled_response,
    dynamic_mass,
    effective_modal_mass,
    inertia_tensor,
    skew,
    static_mass_matrix,
    two_dof_dynamic_mass,
)


def _point_cloud(seed: int, n: int = 7) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[type-arg]
    rng = np.random.default_rng(seed)
    return rng.uniform(0.1, 2.0, n), rng.normal(0.0, 0.5, (n, 3)) + np.array([0.1, -0.2, 0.3])


def _mass_properties(masses: np.ndarray, points: np.ndarray):  # type: ignore[no-untyped-def,type-arg]
    m = float(masses.sum())
    cg = (masses[:, None] * points).sum(axis=0) / m
    inertia = sum(mi * (p @ p * np.eye(3) - np.outer(p, p)) for mi, p in zip(masses, points, strict=True))
    return m, cg, inertia


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(min_value=0, max_value=10_000))
def test_static_mass_matrix_against_rigid_body_kinematics(seed: int) -> None:
    masses, points = _point_cloud(seed)
    m, cg, inertia_p = _mass_properties(masses, points)
    ms = static_mass_matrix(m, cg, inertia_p, inertia_about="reference_point").matrix
    rng = np.random.default_rng(seed + 1)
    a_p, alpha = rng.normal(size=3), rng.normal(size=3)
    accelerations = a_p + np.cross(alpha, points)  # a_s = a_P + α × r_s (linearised, no ω² terms)
    force = (masses[:, None] * accelerations).sum(axis=0)
    torque = np.cross(points, masses[:, None] * accelerations).sum(axis=0)
    np.testing.assert_allclose(
        ms @ np.concatenate([a_p, alpha]), np.concatenate([force, torque]), rtol=1e-12, atol=1e-12
    )


def test_static_mass_matrix_layout_of_eq_II_1_38() -> None:
    m, (x, y, z) = 3.0, (0.1, -0.2, 0.4)
    ixx, iyy, izz, ixy, ixz, iyz = 0.5, 0.6, 0.7, 0.01, -0.02, 0.03
    inertia = inertia_tensor(ixx=ixx, iyy=iyy, izz=izz, ixy=ixy, ixz=ixz, iyz=iyz)
    ms = static_mass_matrix(m, [x, y, z], inertia, inertia_about="reference_point").matrix
    expected = np.array(
        [
            [m, 0, 0, 0, m * z, -m * y],
            [0, m, 0, -m * z, 0, m * x],
            [0, 0, m, m * y, -m * x, 0],
            [0, -m * z, m * y, ixx, -ixy, -ixz],
            [m * z, 0, -m * x, -ixy, iyy, -iyz],
            [-m * y, m * x, 0, -ixz, -iyz, izz],
        ]
    )
    np.testing.assert_allclose(ms, expected, rtol=1e-15)


def test_inertia_about_centre_of_mass_uses_the_parallel_axis_theorem() -> None:
    masses, points = _point_cloud(3)
    m, cg, inertia_p = _mass_properties(masses, points)
    inertia_c = sum(
        mi * ((p - cg) @ (p - cg) * np.eye(3) - np.outer(p - cg, p - cg))
        for mi, p in zip(masses, points, strict=True)
    )
    about_p = static_mass_matrix(m, cg, inertia_p, inertia_about="reference_point")
    about_c = static_mass_matrix(m, cg, inertia_c, inertia_about="centre_of_mass")
    np.testing.assert_allclose(about_c.matrix, about_p.matrix, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(about_p.inertia_about_centre_of_mass_kg_m2, inertia_c, rtol=1e-12, atol=1e-14)


def test_skew_is_the_cross_product() -> None:
    a, b = np.array([1.0, -2.0, 0.5]), np.array([0.3, 0.7, -1.1])
    np.testing.assert_allclose(skew(a) @ b, np.cross(a, b), rtol=1e-15)


def test_two_dof_dynamic_mass_modal_formula_closed_form_and_direct_solution() -> None:
    m1, m2, k, c = 2.0, 0.5, 8.0e4, 6.0
    freq = np.linspace(0.0, 200.0, 801)
    w1 = math.sqrt(k / m2)
    zeta1 = c / (2 * m2 * w1)
    modal = dynamic_mass(
        freq,
        [[m1 + m2]],
        natural_freq_hz=[w1 / (2 * math.pi)],
        damping_ratio=[zeta1],
        participation=[[math.sqrt(m2)]],
        modal_mass=[1.0],
    )
    closed = two_dof_dynamic_mass(freq, m1_kg=m1, m2_kg=m2, k_n_m=k, c_n_s_m=c)
    np.testing.assert_allclose(modal.matrix[:, 0, 0], closed, rtol=1e-12)
    # direct solution of eq. II.1-41 for F = 1: M = F/(−ω² X1)
    w = 2 * math.pi * freq[1:]
    z = k + 1j * w * c
    x1 = np.array(
        [
            np.linalg.solve(np.array([[-m1 * wi**2 + zi, -zi], [-zi, -m2 * wi**2 + zi]]), [1.0, 0.0])[0]
            for wi, zi in zip(w, z, strict=True)
        ]
    )
    np.testing.assert_allclose(closed[1:], 1.0 / (-(w**2) * x1), rtol=1e-9)
    assert closed[0] == pytest.approx(m1 + m2)  # static mass at ω = 0
    # the anti-resonance of the free system (fig. II.1-4): ω̂ = sqrt((m1 + m2)/(m1 m2)·k)
    undamped = two_dof_dynamic_mass(
        [math.sqrt((m1 + m2) / (m1 * m2) * k) / (2 * math.pi)], m1_kg=m1, m2_kg=m2, k_n_m=k, c_n_s_m=0.0
    )
    assert abs(undamped[0]) < 1e-9 * (m1 + m2)


def test_six_dof_dynamic_mass_of_a_body_with_sprung_masses() -> None:
    """A rigid interface body with point masses on isotropic spring–dashpots: the modal formula
    (fixed-interface modes, eq. II.1-35) against the condensed dynamic stiffness of the full model."""
    body = static_mass_matrix(
        4.0,
        [0.02, -0.01, 0.05],
        inertia_tensor(ixx=0.08, iyy=0.09, izz=0.05, ixy=0.002),
        inertia_about="centre_of_mass",
    ).matrix
    attached = [
        (0.6, np.array([0.1, 0.05, 0.2]), 3.0e5, 40.0),
        (0.3, np.array([-0.15, 0.1, 0.1]), 1.5e5, 15.0),
    ]
    n = 6 + 3 * len(attached)
    mass = np.zeros((n, n))
    stiff = np.zeros((n, n))
    damp = np.zeros((n, n))
    mass[:6, :6] = body
    fn, zeta, delta = [], [], []
    for j, (mj, rj, kj, cj) in enumerate(attached):
        t = np.hstack([np.eye(3), -skew(rj)])  # attachment-point displacement = T·X
        s = slice(6 + 3 * j, 9 + 3 * j)
        mass[s, s] = mj * np.eye(3)
        for matrix, value in ((stiff, kj), (damp, cj)):
            matrix[:6, :6] += value * t.T @ t
            matrix[:6, s] += -value * t.T
            matrix[s, :6] += -value * t
            matrix[s, s] += value * np.eye(3)
        wj = math.sqrt(kj / mj)
        for axis in range(3):
            fn.append(wj / (2 * math.pi))
            zeta.append(cj / (2 * mj * wj))
            delta.append(math.sqrt(mj) * t.T[:, axis])  # δ = Φᵀ M Ψ with φ = e_axis/√m_j
    static = body + sum(
        mj * np.hstack([np.eye(3), -skew(rj)]).T @ np.hstack([np.eye(3), -skew(rj)])
        for mj, rj, _, _ in attached
    )
    freq = np.array([5.0, 60.0, 95.0, 110.0, 160.0, 400.0])
    modal = dynamic_mass(freq, static, natural_freq_hz=fn, damping_ratio=zeta, participation=delta)
    for i, f in enumerate(freq):
        w = 2 * math.pi * f
        z = stiff - w**2 * mass + 1j * w * damp
        condensed = z[:6, :6] - z[:6, 6:] @ np.linalg.solve(z[6:, 6:], z[6:, :6])
        np.testing.assert_allclose(modal.matrix[i], condensed / (-(w**2)), rtol=1e-9, atol=1e-9)
    # the static mass is the rigid mass of everything; far above the modes only the body remains
    np.testing.assert_allclose(static - effective_modal_mass(delta).sum(axis=0), body, rtol=1e-12, atol=1e-12)


def _random_system(
    rng: np.random.Generator, n: int, scale: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # type: ignore[type-arg]
    def spd(s: float) -> np.ndarray:  # type: ignore[type-arg]
        a = rng.normal(size=(n, n))
        return s * (a @ a.T + n * np.eye(n))

    return spd(1.0), spd(scale), spd(scale * 1e-3)


def test_coupled_response_against_a_direct_two_body_solution() -> None:
    """Two sources (6 interface + 4 internal DOFs each) on a structure (12 interface + 6 internal DOFs):
    eqs. 6.4-1 / I.4-1 from the substructure quantities against the assembled system."""
    rng = np.random.default_rng(8)
    n_int_d, n_int_s, n_src = 4, 6, 2
    sources = [_random_system(rng, 6 + n_int_d, 2.0e5) for _ in range(n_src)]
    m_s, k_s, c_s = _random_system(rng, 6 * n_src + n_int_s, 5.0e5)
    internal_forces = [rng.normal(size=n_int_d) + 1j * rng.normal(size=n_int_d) for _ in range(n_src)]
    freq = np.array([3.0, 20.0, 55.0, 140.0])
    nb = 6 * n_src
    sm, dm, dw, sg = [], [], [], []
    direct_a1, direct_f2 = [], []
    eval_dofs = np.array([nb + 1, nb + 4])
    for f in freq:
        w = 2 * math.pi * f
        zs = k_s - w**2 * m_s + 1j * w * c_s
        hs = -(w**2) * np.linalg.inv(zs)  # accelerance of the free structure
        sm.append(np.linalg.inv(hs[:nb, :nb]))
        sg.append(hs[eval_dofs][:, :nb] @ sm[-1])
        blocks, forces = [], []
        for (m_d, k_d, c_d), f4 in zip(sources, internal_forces, strict=True):
            zd = k_d - w**2 * m_d + 1j * w * c_d
            hd = -(w**2) * np.linalg.inv(zd)
            blocks.append(np.linalg.inv(hd[:6, :6]))
            # blocked force: interface held, reaction on the support (eq. I.2-2, ᴰW = −F_3b)
            forces.append(-zd[:6, 6:] @ np.linalg.solve(zd[6:, 6:], f4))
            np.testing.assert_allclose(forces[-1], blocks[-1] @ hd[:6, 6:] @ f4, rtol=1e-8)
        dm.append(block_diagonal(blocks, 1)[0])
        dw.append(np.concatenate(forces))
        # assembled: structure DOFs, then each source's internal DOFs; interfaces shared
        size = nb + n_int_s + n_src * n_int_d
        z = np.zeros((size, size), dtype=complex)
        z[: nb + n_int_s, : nb + n_int_s] += zs
        load = np.zeros(size, dtype=complex)
        for j, ((m_d, k_d, c_d), f4) in enumerate(zip(sources, internal_forces, strict=True)):
            zd = k_d - w**2 * m_d + 1j * w * c_d
            idx = np.concatenate(
                [np.arange(6 * j, 6 * j + 6), nb + n_int_s + n_int_d * j + np.arange(n_int_d)]
            )
            z[np.ix_(idx, idx)] += zd
            load[idx[6:]] = f4
        x = np.linalg.solve(z, load)
        direct_a1.append(-(w**2) * x[eval_dofs])
        direct_f2.append((zs @ x[: nb + n_int_s])[:nb])  # force the sources put on the structure
    result = coupled_response(
        freq,
        structure_dynamic_mass=np.array(sm),
        source_dynamic_mass=np.array(dm),
        blocked_force=np.array(dw),
        structure_transfer=np.array(sg),
    )
    assert result.n_sources == 2
    np.testing.assert_allclose(result.evaluation_acceleration, np.array(direct_a1), rtol=1e-7)  # type: ignore[arg-type]
    np.testing.assert_allclose(result.interface_force, np.array(direct_f2), rtol=1e-7)
    assert not np.allclose(result.interface_force, np.array(dw), rtol=1e-2)  # F₂ ≠ ᴰW
    # the same with ᴰM given as a list of per-source blocks
    per_source = [np.array(dm)[:, 6 * j : 6 * j + 6, 6 * j : 6 * j + 6] for j in range(n_src)]
    again = coupled_response(
        freq, structure_dynamic_mass=np.array(sm), source_dynamic_mass=per_source, blocked_force=np.array(dw)
    )
    np.testing.assert_allclose(again.interface_acceleration, result.interface_acceleration, rtol=1e-12)
    assert again.evaluation_acceleration is None


def test_coupled_response_validates_shapes() -> None:
    with pytest.raises(ValueError, match="blocked_force"):
        coupled_response(
            [1.0],
            structure_dynamic_mass=np.eye(6)[None],
            source_dynamic_mass=np.eye(6)[None],
            blocked_force=np.ones((1, 5)),
        )
    with pytest.raises(ValueError, match="multiple of dof_per_source"):
        coupled_response(
            [1.0],
            structure_dynamic_mass=np.eye(5)[None],
            source_dynamic_mass=np.eye(5)[None],
            blocked_force=np.ones((1, 5)),
        )
    with pytest.raises(ValueError, match="inertia_about"):
        static_mass_matrix(1.0, [0, 0, 0], np.eye(3), inertia_about="somewhere")  # type: ignore[arg-type]
