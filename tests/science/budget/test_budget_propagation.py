"""``dmhub.science.budget.propagation`` against closed forms and direct solves of the assembled
structure (manual §6.4, eq. 6.4-1, App. I; DOMAIN.md §9)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.linalg import block_diag, eigh

from dmhub.science.budget import (
    coupled_frf,
    coupled_response,
    interface_force,
    interpolate_frf,
    propagate_lines,
    propagate_psd,
    rotation_from_euler_deg,
    structure_frf,
    wrench_transform,
)

F = np.linspace(1.0, 200.0, 400)
NF = F.size


def _random_frf(rng: np.random.Generator, m: int, k: int = 6) -> np.ndarray:
    return rng.normal(size=(NF, m, k)) + 1j * rng.normal(size=(NF, m, k))


def _random_csd(rng: np.random.Generator, k: int = 6) -> np.ndarray:
    """A Hermitian positive semi-definite cross-spectral density (nf, k, k)."""
    a = rng.normal(size=(NF, k, k)) + 1j * rng.normal(size=(NF, k, k))
    return a @ np.conj(np.swapaxes(a, -1, -2))


def _random_transform(rng: np.random.Generator) -> np.ndarray:
    roll, pitch, yaw = rng.uniform(-180, 180, size=3)
    return wrench_transform(rng.normal(size=3), rotation_from_euler_deg(roll, pitch, yaw))


# ---------------------------------------------------------------------------------------------------
# one source through a unit transfer function is the source


def test_unit_transfer_function_gives_the_source_psd() -> None:
    rng = np.random.default_rng(1)
    S = _random_csd(rng)
    H = np.broadcast_to(np.eye(6), (NF, 6, 6))
    np.testing.assert_allclose(propagate_psd(H, np.eye(6), S), S, rtol=1e-15, atol=0)
    # one output picking component j is that component's auto-spectrum
    for j in range(6):
        Hj = np.zeros((NF, 1, 6))
        Hj[:, 0, j] = 1.0
        np.testing.assert_allclose(propagate_psd(Hj, np.eye(6), S)[:, 0, 0], S[:, j, j], rtol=1e-15)


def test_unit_transfer_function_gives_the_source_lines() -> None:
    rng = np.random.default_rng(2)
    W = rng.normal(size=(5, 6)) + 1j * rng.normal(size=(5, 6))
    f_lines = rng.uniform(F[0], F[-1], size=5)
    H = np.broadcast_to(np.eye(6), (NF, 6, 6))
    np.testing.assert_allclose(propagate_lines(F, H, np.eye(6), f_lines, W), W, rtol=1e-15)


def test_a_translated_installation_adds_the_moment_of_its_force() -> None:
    """Unit H on the spacecraft-frame wrench: a source's Fx auto-spectrum S at r = (0, 1, 0) shows as
    Mz with the same spectrum and a cross-spectrum S_FxMz = −S (M = r × F)."""
    S = np.zeros((NF, 6, 6))
    S[:, 0, 0] = 2.5
    H = np.broadcast_to(np.eye(6), (NF, 6, 6))
    out = propagate_psd(H, wrench_transform([0, 1, 0], np.eye(3)), S)
    np.testing.assert_allclose(out[:, 5, 5], 2.5)
    np.testing.assert_allclose(out[:, 0, 5], -2.5)


# ---------------------------------------------------------------------------------------------------
# linearity and superposition


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), k=st.floats(0.01, 100.0))
def test_psd_superposition_and_scaling(seed: int, k: float) -> None:
    """Two independent sources = the sum of each (against the stacked 12-input system with a
    block-diagonal cross-spectral matrix); a source scaled by k scales the PSD by k²."""
    rng = np.random.default_rng(seed)
    H1, H2 = _random_frf(rng, 3), _random_frf(rng, 3)
    T1, T2 = _random_transform(rng), _random_transform(rng)
    S1, S2 = _random_csd(rng), _random_csd(rng)
    each = propagate_psd(H1, T1, S1) + propagate_psd(H2, T2, S2)
    stacked_H = np.concatenate([H1 @ T1, H2 @ T2], axis=2)
    stacked_S = np.stack([block_diag(a, b) for a, b in zip(S1, S2, strict=True)])
    together = propagate_psd(stacked_H, np.eye(12), stacked_S)
    np.testing.assert_allclose(each, together, rtol=1e-10, atol=1e-10 * np.abs(together).max())
    np.testing.assert_allclose(
        propagate_psd(H1, T1, k * k * S1), k * k * propagate_psd(H1, T1, S1), rtol=1e-12
    )
    # the result is Hermitian with a real non-negative diagonal
    np.testing.assert_allclose(each, np.conj(np.swapaxes(each, -1, -2)), atol=1e-9 * np.abs(each).max())
    assert np.all(np.real(np.diagonal(each, axis1=1, axis2=2)) >= 0.0)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), k=st.floats(-10.0, 10.0))
def test_line_superposition_and_scaling(seed: int, k: float) -> None:
    rng = np.random.default_rng(seed)
    H, T = _random_frf(rng, 2), _random_transform(rng)
    f_lines = rng.uniform(F[0], F[-1], size=4)
    W1 = rng.normal(size=(4, 6)) + 1j * rng.normal(size=(4, 6))
    W2 = rng.normal(size=(4, 6)) + 1j * rng.normal(size=(4, 6))
    y1, y2 = propagate_lines(F, H, T, f_lines, W1), propagate_lines(F, H, T, f_lines, W2)
    np.testing.assert_allclose(propagate_lines(F, H, T, f_lines, W1 + W2), y1 + y2, atol=1e-10)
    np.testing.assert_allclose(propagate_lines(F, H, T, f_lines, k * W1), k * y1, atol=1e-10)


# ---------------------------------------------------------------------------------------------------
# a 2-mass spring–damper structure: analytic FRF against a direct solve

M1, M2 = 2.0, 0.5  # kg
K1, K2 = 4.0e5, 1.5e5  # N/m
C1, C2 = 30.0, 8.0  # N s/m


def _two_mass_analytic(f: np.ndarray) -> np.ndarray:
    """Ground —k1,c1— m1 —k2,c2— m2, forces F1 on m1 and F2 on m2; displacement FRF by Cramer's rule:
    Δ = (k1 + k2 − ω²m1 + iω(c1 + c2))(k2 − ω²m2 + iωc2) − (k2 + iωc2)²,
    x1/F1 = (k2 − ω²m2 + iωc2)/Δ, x2/F1 = x1/F2 = (k2 + iωc2)/Δ, x2/F2 = (k1 + k2 − ω²m1 + iω(c1+c2))/Δ.
    Returned as the acceleration FRF (−ω² x) [m/s²/N], shape (nf, 2 outputs, 6 wrench components)
    with F1 = Fx and F2 = Fy of the wrench."""
    w = 2 * np.pi * f
    d11 = K1 + K2 - w**2 * M1 + 1j * w * (C1 + C2)
    d22 = K2 - w**2 * M2 + 1j * w * C2
    d12 = K2 + 1j * w * C2
    delta = d11 * d22 - d12**2
    H = np.zeros((f.size, 2, 6), dtype=complex)
    H[:, 0, 0] = d22 / delta
    H[:, 1, 0] = d12 / delta
    H[:, 0, 1] = d12 / delta
    H[:, 1, 1] = d11 / delta
    return -(w**2)[:, None, None] * H


def _two_mass_direct(f: np.ndarray) -> np.ndarray:
    Mm = np.diag([M1, M2])
    Kk = np.array([[K1 + K2, -K2], [-K2, K2]])
    Cc = np.array([[C1 + C2, -C2], [-C2, C2]])
    H = np.zeros((f.size, 2, 6), dtype=complex)
    for i, fi in enumerate(f):
        w = 2 * np.pi * fi
        x = np.linalg.solve(-(w**2) * Mm + 1j * w * Cc + Kk, np.eye(2))
        H[i, :, :2] = -(w**2) * x
    return H


def test_two_mass_analytic_frf_equals_the_direct_solve() -> None:
    np.testing.assert_allclose(_two_mass_analytic(F), _two_mass_direct(F), rtol=1e-10)


def test_two_mass_frf_peaks_at_the_undamped_modes() -> None:
    """Light damping: |x2/F1| peaks within 1 % of the eigenfrequencies of (K, M) (scipy.linalg.eigh)."""
    w2 = eigh(np.array([[K1 + K2, -K2], [-K2, K2]]), np.diag([M1, M2]), eigvals_only=True)
    fn = np.sqrt(w2) / (2 * np.pi)
    f = np.linspace(1.0, 200.0, 20001)
    mag = np.abs(_two_mass_analytic(f)[:, 1, 0] / (2 * np.pi * f) ** 2)
    peaks = f[1:-1][(mag[1:-1] > mag[:-2]) & (mag[1:-1] > mag[2:])]
    np.testing.assert_allclose(peaks, fn, rtol=1e-2)


def test_two_mass_psd_through_propagate_psd() -> None:
    """S_yy from the analytic FRF through propagate_psd equals, at every frequency, the direct solve's
    H·S·Hᴴ written out by components: S_y1y1 = |H11|² S11 + |H12|² S22 for independent Fx, Fy, and
    S_y1y2 = H11 S11 H21* + H12 S22 H22*."""
    S = np.zeros((NF, 6, 6))
    S[:, 0, 0] = 1e-2 * (F / 10.0) ** -1  # N²/Hz
    S[:, 1, 1] = 3e-3
    out = propagate_psd(_two_mass_analytic(F), np.eye(6), S)
    Hd = _two_mass_direct(F)
    s11, s22 = S[:, 0, 0], S[:, 1, 1]
    y11 = np.abs(Hd[:, 0, 0]) ** 2 * s11 + np.abs(Hd[:, 0, 1]) ** 2 * s22
    y22 = np.abs(Hd[:, 1, 0]) ** 2 * s11 + np.abs(Hd[:, 1, 1]) ** 2 * s22
    y12 = Hd[:, 0, 0] * s11 * np.conj(Hd[:, 1, 0]) + Hd[:, 0, 1] * s22 * np.conj(Hd[:, 1, 1])
    np.testing.assert_allclose(out[:, 0, 0], y11, rtol=1e-9)
    np.testing.assert_allclose(out[:, 1, 1], y22, rtol=1e-9)
    np.testing.assert_allclose(out[:, 0, 1], y12, rtol=1e-9)
    np.testing.assert_allclose(out[:, 1, 0], np.conj(y12), rtol=1e-9)


# ---------------------------------------------------------------------------------------------------
# eq. 6.4-1 with dynamic masses against a coupled direct solve


MH, MR, KS, CS = 0.8, 1.2, 2.0e5, 15.0  # source: housing, rotor, spring, damper
SM1, SM2, SK2, SC2 = 5.0, 0.7, 6.0e5, 40.0  # structure: interface mass, evaluation mass, spring, damper
FR = 2.0  # N, the rotor's excitation


def _scalar_case(f: np.ndarray) -> tuple[np.ndarray, ...]:
    """A 3-DOF hand case along x: a source (housing mh at the interface, rotor mr on a spring ks, cs,
    excitation force fr on the rotor) on a structure (interface mass m1, spring k2, c2 to the
    evaluation mass m2). Written out by hand, with K = ks + iω cs and K2 = k2 + iω c2:
    blocked force ᴰW = K·fr/(K − ω² mr) (housing held); ᴰM = mh + mr·K/(K − ω² mr);
    ˢM = m1 + m2·K2/(K2 − ω² m2); ˢG = ä2/ä1 = K2/(K2 − ω² m2) (the interface motion prescribed);
    and the assembled system's acceleration of m2 by a direct solve."""
    mh, mr, ks, cs = MH, MR, KS, CS
    m1, m2, k2, c2 = SM1, SM2, SK2, SC2
    fr = FR
    w = 2 * np.pi * f
    K, Kb = ks + 1j * w * cs, k2 + 1j * w * c2
    W = K * fr / (K - w**2 * mr)
    Md = mh + mr * K / (K - w**2 * mr)
    Ms = m1 + m2 * Kb / (Kb - w**2 * m2)
    G = Kb / (Kb - w**2 * m2)
    direct = np.empty(f.size, dtype=complex)
    for i, wi in enumerate(w):
        Mm = np.diag([mr, mh + m1, m2])
        Kk = np.array([[ks, -ks, 0], [-ks, ks + k2, -k2], [0, -k2, k2]])
        Cc = np.array([[cs, -cs, 0], [-cs, cs + c2, -c2], [0, -c2, c2]])
        x = np.linalg.solve(-(wi**2) * Mm + 1j * wi * Cc + Kk, [fr, 0, 0])
        direct[i] = -(wi**2) * x[2]
    return G, Ms, Md, W, direct


def _embed(scalar: np.ndarray, other: float) -> np.ndarray:
    """A 6×6 per frequency with ``scalar`` at (0, 0) and rigid ``other`` on the rest of the diagonal."""
    out = np.zeros((scalar.size, 6, 6), dtype=complex)
    out[:, np.arange(6), np.arange(6)] = other
    out[:, 0, 0] = scalar
    return out


def test_coupled_response_hand_case_against_the_assembled_three_dof_system() -> None:
    G, Ms, Md, W, direct = _scalar_case(F)
    G6 = np.zeros((NF, 1, 6), dtype=complex)
    G6[:, 0, 0] = G
    W6 = np.zeros((NF, 6), dtype=complex)
    W6[:, 0] = W
    out = coupled_response(G6, _embed(Ms, 5.0), _embed(Md, 1.0), W6)
    np.testing.assert_allclose(out[:, 0], direct, rtol=1e-9)


def test_coupling_matters_the_uncoupled_form_differs() -> None:
    """With ᴰM = 0 eq. 6.4-1 is the uncoupled y = ˢG·ˢM⁻¹·ᴰW, which is not the coupled answer here."""
    G, Ms, _, W, direct = _scalar_case(F)
    uncoupled = G * W / Ms
    G6 = np.zeros((NF, 1, 6), dtype=complex)
    G6[:, 0, 0] = G
    W6 = np.zeros((NF, 6), dtype=complex)
    W6[:, 0] = W
    out = coupled_response(G6, _embed(Ms, 5.0), np.zeros((NF, 6, 6)), W6)
    np.testing.assert_allclose(out[:, 0], uncoupled, rtol=1e-12)
    assert np.max(np.abs(uncoupled - direct) / np.abs(direct)) > 0.1


def _spd(rng: np.random.Generator, n: int, scale: float) -> np.ndarray:
    a = rng.normal(size=(n, n))
    return scale * (a @ a.T + n * np.eye(n))


def _dynamic_stiffness(Mm: np.ndarray, Cc: np.ndarray, Kk: np.ndarray, w: float) -> np.ndarray:
    return -(w**2) * Mm + 1j * w * Cc + Kk


@settings(max_examples=10, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_coupled_response_two_sources_against_the_assembled_system(seed: int) -> None:
    """N = 2 sources (6 interface DOFs each, 3 internal DOFs driven by internal forces) on a structure
    (12 interface DOFs, 8 internal, 3 of them outputs), random symmetric positive definite M, C, K.
    From each part alone: ˢM = −S_s/ω², ᴰM = −S_d/ω² (S the dynamic stiffness condensed to the
    interface with the internal DOFs free), ˢG = −D_ii⁻¹·D_ib restricted to the outputs (interface
    motion prescribed), ᴰW = −D_br·D_rr⁻¹·f_r (interface held). Eq. 6.4-1 must equal the acceleration
    of the outputs from solving the assembled structure + sources system directly."""
    rng = np.random.default_rng(seed)
    nb, ni, nr, outputs = 12, 8, 3, [1, 4, 6]
    ns = nb + ni  # structure DOFs: interface first
    Ms_, Ks_, Cs_ = _spd(rng, ns, 1.0), _spd(rng, ns, 1e5), _spd(rng, ns, 5.0)
    src = [(_spd(rng, 6 + nr, 0.3), _spd(rng, 6 + nr, 3e4), _spd(rng, 6 + nr, 2.0)) for _ in range(2)]
    forces = [rng.normal(size=nr) + 1j * rng.normal(size=nr) for _ in range(2)]
    f = np.linspace(2.0, 150.0, 25)
    G = np.zeros((f.size, len(outputs), nb), dtype=complex)
    SM = np.zeros((f.size, nb, nb), dtype=complex)
    DM = np.zeros((f.size, nb, nb), dtype=complex)
    W = np.zeros((f.size, nb), dtype=complex)
    direct = np.zeros((f.size, len(outputs)), dtype=complex)
    for i, fi in enumerate(f):
        w = 2 * np.pi * fi
        D = _dynamic_stiffness(Ms_, Cs_, Ks_, w)
        Dbb, Dbi, Dib, Dii = D[:nb, :nb], D[:nb, nb:], D[nb:, :nb], D[nb:, nb:]
        SM[i] = -(Dbb - Dbi @ np.linalg.solve(Dii, Dib)) / w**2
        G[i] = (-np.linalg.solve(Dii, Dib))[[o for o in outputs]]
        # assembled: structure DOFs, then each source's internal DOFs
        n_all = ns + 2 * nr
        A = np.zeros((n_all, n_all), dtype=complex)
        A[:ns, :ns] = D
        rhs = np.zeros(n_all, dtype=complex)
        for s, ((Mm, Kk, Cc), fr) in enumerate(zip(src, forces, strict=True)):
            Dsrc = _dynamic_stiffness(Mm, Cc, Kk, w)
            b = slice(6 * s, 6 * s + 6)  # this source's interface DOFs in the structure
            r = slice(ns + nr * s, ns + nr * s + nr)
            dbb, dbr, drb, drr = Dsrc[:6, :6], Dsrc[:6, 6:], Dsrc[6:, :6], Dsrc[6:, 6:]
            DM[i, b, b] = -(dbb - dbr @ np.linalg.solve(drr, drb)) / w**2
            W[i, b] = -dbr @ np.linalg.solve(drr, fr)
            A[b, b] += dbb
            A[b, r] = dbr
            A[r, b] = drb
            A[r, r] = drr
            rhs[r] = fr
        x = np.linalg.solve(A, rhs)
        direct[i] = -(w**2) * x[nb:][outputs]
    out = coupled_response(G, SM, DM, W)
    np.testing.assert_allclose(out, direct, rtol=1e-8, atol=1e-10 * np.abs(direct).max())


def _embedded_scalar_case() -> tuple[np.ndarray, ...]:
    G, Ms, Md, W, direct = _scalar_case(F)
    G6 = np.zeros((NF, 1, 6), dtype=complex)
    G6[:, 0, 0] = G
    W6 = np.zeros((NF, 6), dtype=complex)
    W6[:, 0] = W
    return G6, _embed(Ms, 5.0), _embed(Md, 1.0), W6, direct


def test_coupled_frf_times_the_blocked_wrench_is_the_coupled_response() -> None:
    """ˢG(ˢM + ᴰM)⁻¹ applied to ᴰW is eq. 6.4-1; through propagate_psd (T = I) a blocked-force PSD S_W
    gives |ˢG/(ˢM + ᴰM)|²·S_W — the coupled direct solve's |ä2/fr|²·|fr|²/|ᴰW|²·S_W."""
    G6, Ms6, Md6, W6, direct = _embedded_scalar_case()
    Hc = coupled_frf(G6, Ms6, Md6)
    np.testing.assert_allclose(np.einsum("fmk,fk->fm", Hc, W6), coupled_response(G6, Ms6, Md6, W6))
    S = np.zeros((NF, 6, 6))
    S[:, 0, 0] = 1e-3
    Syy = propagate_psd(Hc, np.eye(6), S)[:, 0, 0]
    np.testing.assert_allclose(Syy, np.abs(direct / W6[:, 0]) ** 2 * 1e-3, rtol=1e-9)


def test_structure_frf_is_the_structure_s_own_force_to_output_frf() -> None:
    """H = ˢG·ˢM⁻¹ against a direct solve of the structure alone (m1 —k2, c2— m2, free) under a unit
    force on the interface mass m1: ä2/F1."""
    G6, Ms6, _, _, _ = _embedded_scalar_case()
    H = structure_frf(G6, Ms6)
    expected = np.empty(NF, dtype=complex)
    for i, fi in enumerate(F):
        w = 2 * np.pi * fi
        D = -(w**2) * np.diag([SM1, SM2]) + (SK2 + 1j * w * SC2) * np.array([[1, -1], [-1, 1]])
        expected[i] = -(w**2) * np.linalg.solve(D, [1.0, 0.0])[1]
    np.testing.assert_allclose(H[:, 0, 0], expected, rtol=1e-9)
    np.testing.assert_allclose(H, coupled_frf(G6, Ms6, np.zeros((NF, 6, 6))), rtol=1e-12)


def test_interface_force_is_the_spring_force_of_the_assembled_system() -> None:
    """F₂ = ˢM(ˢM + ᴰM)⁻¹ᴰW (eq. I.4-1) equals the force the source's spring and damper put on the
    structure in the assembled 3-DOF solve, (ks + iω cs)(x_r − x_1) — and differs from ᴰW."""
    _, Ms6, Md6, W6, _ = _embedded_scalar_case()
    F2 = interface_force(Ms6, Md6, W6)[:, 0]
    expected = np.empty(NF, dtype=complex)
    for i, fi in enumerate(F):
        w = 2 * np.pi * fi
        Mm = np.diag([MR, MH + SM1, SM2])
        Kk = np.array([[KS, -KS, 0], [-KS, KS + SK2, -SK2], [0, -SK2, SK2]])
        Cc = np.array([[CS, -CS, 0], [-CS, CS + SC2, -SC2], [0, -SC2, SC2]])
        x = np.linalg.solve(-(w**2) * Mm + 1j * w * Cc + Kk, [FR, 0, 0])
        # the source's wrench on the structure: spring/damper force minus the housing's inertia
        expected[i] = (KS + 1j * w * CS) * (x[0] - x[1]) + w**2 * MH * x[1]
    np.testing.assert_allclose(F2, expected, rtol=1e-9)
    assert np.max(np.abs(F2 - W6[:, 0]) / np.abs(W6[:, 0])) > 0.1


def test_coupled_response_is_refused_when_singular_or_misshaped() -> None:
    G = np.ones((3, 1, 6))
    W = np.ones((3, 6))
    singular = np.zeros((3, 6, 6))
    singular[:2] = np.eye(6)
    with pytest.raises(ValueError, match="singular at frequency index 2"):
        coupled_response(G, singular, np.zeros((3, 6, 6)), W)
    with pytest.raises(ValueError, match="6N"):
        coupled_response(np.ones((3, 1, 5)), np.ones((3, 5, 5)), np.ones((3, 5, 5)), np.ones((3, 5)))
    with pytest.raises(ValueError, match="Md must have shape"):
        coupled_response(G, np.ones((3, 6, 6)), np.ones((2, 6, 6)), W)


# ---------------------------------------------------------------------------------------------------
# a line at a known speed through a known mode


def test_a_wheel_line_through_a_known_mode() -> None:
    """A single-DOF mode (m, k, c) seen along spacecraft y, force → acceleration
    H(ω) = −ω²/(k − ω² m + iωc). A wheel installed with its x axis along spacecraft y (yaw 90°) at
    the origin spins at Ω such that its 1× line sits on the mode, ω_n = √(k/m): there H = iω_n/c —
    magnitude ω_n/c, phase +90° — and the response to a 0-peak Fx of A∠φ is A·ω_n/c ∠(φ + 90°).
    A second line (2×) falls between grid points: the response is H(2Ω)·A within the interpolation
    error of the fine grid."""
    m, k, c = 3.0, 4.0e5, 12.0
    wn = np.sqrt(k / m)
    fn = wn / (2 * np.pi)
    speed_rpm = 60.0 * fn
    f = np.linspace(1.0, 3 * fn, 30001)
    f[np.argmin(np.abs(f - fn))] = fn  # the mode is on the grid
    w = 2 * np.pi * f
    H = np.zeros((f.size, 1, 6), dtype=complex)
    H[:, 0, 1] = -(w**2) / (k - w**2 * m + 1j * w * c)
    T = wrench_transform([0, 0, 0], rotation_from_euler_deg(0, 0, 90))
    A, phi = 0.05, 0.3  # N, rad
    f_lines = np.array([speed_rpm / 60.0, 2 * speed_rpm / 60.0])
    W = np.zeros((2, 6), dtype=complex)
    W[:, 0] = A * np.exp(1j * phi)
    y = propagate_lines(f, H, T, f_lines, W)[:, 0]
    assert abs(y[0]) == pytest.approx(A * wn / c, rel=1e-9)
    assert np.angle(y[0]) == pytest.approx(phi + np.pi / 2, abs=1e-9)
    w2 = 2 * np.pi * f_lines[1]
    expected = -(w2**2) / (k - w2**2 * m + 1j * w2 * c) * A * np.exp(1j * phi)
    np.testing.assert_allclose(y[1], expected, rtol=1e-6)


# ---------------------------------------------------------------------------------------------------
# interpolation


def test_interpolation_is_exact_on_linear_functions_and_refuses_extrapolation() -> None:
    f = np.array([1.0, 2.0, 4.0, 8.0])
    H = (3.0 + 2.0j) * f[:, None] + (1.0 - 1.0j)
    q = np.array([1.0, 1.5, 3.0, 7.9, 8.0])
    np.testing.assert_allclose(interpolate_frf(f, H, q)[:, 0], (3 + 2j) * q + (1 - 1j), rtol=1e-14)
    assert interpolate_frf(f, H, 5.0).shape == (1,)
    with pytest.raises(ValueError, match="outside"):
        interpolate_frf(f, H, 8.5)
    with pytest.raises(ValueError, match="outside"):
        interpolate_frf(f, H, [0.5])
    with pytest.raises(ValueError, match="strictly increasing"):
        interpolate_frf([1.0, 1.0, 2.0, 3.0], H, 1.5)
    with pytest.raises(ValueError, match="first axis"):
        interpolate_frf(f, H[:3], 1.5)


def test_shapes_are_checked() -> None:
    H = np.ones((NF, 2, 6))
    with pytest.raises(ValueError, match="S_ww must have shape"):
        propagate_psd(H, np.eye(6), np.ones((NF, 5, 5)))
    with pytest.raises(ValueError, match="T must have shape"):
        propagate_psd(H, np.eye(5), np.ones((NF, 6, 6)))
    with pytest.raises(ValueError, match="W_lines must have shape"):
        propagate_lines(F, H, np.eye(6), [10.0], np.ones((2, 6)))
    with pytest.raises(ValueError, match="non-finite"):
        propagate_psd(H, np.eye(6), np.full((NF, 6, 6), np.nan))
