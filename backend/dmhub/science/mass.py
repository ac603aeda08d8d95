"""Static and dynamic mass, and the coupled response of sources on a structure (§6.4, App. I, App. II).

Sign convention. With a_P the acceleration of the reference point P, α the angular acceleration and
r_C the centre of mass relative to P, the linearised rigid-body equations (eqs. II.1-13, II.1-15) are
f = m·a_P − m·r̃_C·α and t = m·r̃_C·a_P + I_P·α, where ã is the cross-product matrix (a × b = ã·b) and
I_P the inertia tensor about P (eq. II.1-16/-37). Hence F = M_S·A with A = [a_P; α] and F = [f; t]:

    M_S = [[m·E₃, −m·r̃_C], [m·r̃_C, I_P]]                                            (eq. II.1-31)

whose entries are exactly those printed in eq. II.1-38 (first row 0, mZ, −mY; fourth row 0, −mZ, mY …),
with the products of inertia I_xy = ∫ x·y dm entering I_P with a minus sign. The tests check M_S against
F = Σ m_s·a_s, T = Σ r_s × m_s·a_s for point masses with a_s = a_P + α × r_s.

Dynamic mass (eq. II.1-35): M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei, H_i = 1/(ω_i² − ω² + 2jζ_iω_iω), with the
effective modal mass M_ei = δ_i·δ_iᵀ/μ_i (δ_i the coupling vector of fixed-interface mode i, μ_i its modal
mass). The two-degree-of-freedom check of eq. II.1-42 is M(ω) = m1 + m2 + ω²·m2/(ω1² − ω² + 2jζ1ω1ω),
ω1 = sqrt(k/m2), ζ1 = c/(2·m2·ω1) (the seed's eq. II.1-43 drops ω1 from ζ1). Since ω²·H_i → −1 as ω → ∞,
M(ω) tends to the residual mass M_R = M_S − Σ_i M_ei (m1 in the two-DOF case, fig. II.1-4): modal data
may give M_R instead of M_S (:func:`modal_dynamic_mass`).

Coupled response (eqs. 6.4-1, I.3-4, I.3-7, I.4-1): for N sources with block-diagonal dynamic mass ᴰM
(6N × 6N), stacked blocked forces ᴰW (6N), structure dynamic mass ˢM (6N × 6N, the inverse of the
structure's accelerance at the N interfaces) and transfer ˢG (M × 6N, interface to evaluation-point
accelerations)::

    A₂ = (ˢM + ᴰM)⁻¹·ᴰW,     A₁ = ˢG·A₂,     F₂ = ˢM·A₂ = ˢM(ˢM + ᴰM)⁻¹·ᴰW ≠ ᴰW.

Everything is vectorised over frequency: matrices are (n_freq, n, n) and ``numpy.linalg.solve`` handles
the whole stack at once.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


def skew(vector: ArrayLike) -> FloatArray:
    """Cross-product matrix ṽ with ṽ·b = v × b (App. II)."""
    v = np.asarray(vector, dtype=np.float64).reshape(-1)
    if v.size != 3:
        raise ValueError(f"vector must have 3 components, got {v.size}")
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def inertia_tensor(
    *, ixx: float, iyy: float, izz: float, ixy: float = 0.0, ixz: float = 0.0, iyz: float = 0.0
) -> FloatArray:
    """Inertia tensor [[Ixx, −Ixy, −Ixz], [−Ixy, Iyy, −Iyz], [−Ixz, −Iyz, Izz]] (eq. II.1-37).

    The products are the integrals I_xy = ∫ x·y dm (positive for mass in the +x+y quadrant).
    """
    values = (ixx, iyy, izz, ixy, ixz, iyz)
    if not all(math.isfinite(float(v)) for v in values):
        raise ValueError("inertia values must be finite")
    tensor = np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]], dtype=np.float64)
    if np.any(np.linalg.eigvalsh(tensor) < -1e-12 * max(abs(ixx), abs(iyy), abs(izz), 1e-300)):
        raise ValueError("inertia tensor is not positive semi-definite")
    return tensor


@dataclass(frozen=True)
class StaticMass:
    """Static (rigid) mass matrix about a reference point P (eq. II.1-38) and the inputs used."""

    matrix: FloatArray
    mass_kg: float
    centre_of_mass_m: FloatArray
    inertia_about_reference_kg_m2: FloatArray
    inertia_about_centre_of_mass_kg_m2: FloatArray


def static_mass_matrix(
    mass_kg: float,
    centre_of_mass_m: ArrayLike,
    inertia_kg_m2: ArrayLike,
    *,
    inertia_about: Literal["reference_point", "centre_of_mass"],
) -> StaticMass:
    """6×6 static mass matrix M_S about the reference point P (eqs. II.1-31, II.1-38).

    Parameters
    ----------
    mass_kg : float
        Mass m [kg].
    centre_of_mass_m : array_like, shape (3,)
        (X, Y, Z)_CG of the centre of mass relative to P [m].
    inertia_kg_m2 : array_like, shape (3, 3)
        Inertia tensor (eq. II.1-37 form, see :func:`inertia_tensor`) [kg m²].
    inertia_about : {"reference_point", "centre_of_mass"}
        Whether the tensor is about P (the manual's I) or about the centre of mass; in the latter case
        the parallel-axis theorem gives I_P = I_C + m·(|r_C|²·E₃ − r_C·r_Cᵀ).
    """
    m = float(mass_kg)
    if not math.isfinite(m) or m <= 0.0:
        raise ValueError(f"mass_kg={mass_kg!r} must be positive")
    r = np.asarray(centre_of_mass_m, dtype=np.float64).reshape(-1)
    if r.size != 3 or not np.all(np.isfinite(r)):
        raise ValueError(f"centre_of_mass_m must be 3 finite values, got {np.asarray(centre_of_mass_m)!r}")
    inertia = np.asarray(inertia_kg_m2, dtype=np.float64)
    if inertia.shape != (3, 3) or not np.all(np.isfinite(inertia)):
        raise ValueError(f"inertia_kg_m2 must be a finite 3×3 tensor, got shape {inertia.shape}")
    if not np.allclose(inertia, inertia.T, rtol=1e-12, atol=1e-15 * float(np.max(np.abs(inertia)) + 1e-300)):
        raise ValueError("inertia_kg_m2 must be symmetric")
    if inertia_about not in ("reference_point", "centre_of_mass"):
        raise ValueError(f"inertia_about={inertia_about!r} must be 'reference_point' or 'centre_of_mass'")
    shift = m * (float(r @ r) * np.eye(3) - np.outer(r, r))
    if inertia_about == "centre_of_mass":
        inertia_c, inertia_p = inertia, inertia + shift
    else:
        inertia_p, inertia_c = inertia, inertia - shift
    rc = skew(r)
    matrix = np.block([[m * np.eye(3), -m * rc], [m * rc, inertia_p]])
    return StaticMass(
        matrix=matrix,
        mass_kg=m,
        centre_of_mass_m=r,
        inertia_about_reference_kg_m2=inertia_p,
        inertia_about_centre_of_mass_kg_m2=inertia_c,
    )


def effective_modal_mass(participation: ArrayLike, modal_mass: ArrayLike | None = None) -> FloatArray:
    """M_ei = δ_i·δ_iᵀ/μ_i for each mode (App. II); ``participation`` (n_modes, n), μ_i default 1."""
    delta = np.asarray(participation, dtype=np.float64)
    if delta.ndim == 1:
        delta = delta[np.newaxis, :]
    if delta.ndim != 2:
        raise ValueError(f"participation must be (n_modes, n_dof), got shape {delta.shape}")
    mu = (
        np.ones(delta.shape[0])
        if modal_mass is None
        else np.asarray(modal_mass, dtype=np.float64).reshape(-1)
    )
    if mu.size != delta.shape[0] or np.any(mu <= 0.0):
        raise ValueError(f"modal_mass needs {delta.shape[0]} positive values, got {mu}")
    return np.asarray(np.einsum("mi,mj->mij", delta, delta) / mu[:, np.newaxis, np.newaxis], dtype=np.float64)


@dataclass(frozen=True)
class DynamicMass:
    """M(ω) (n_freq, n, n) [kg, kg m, kg m²] at ``freq_hz`` from static mass and modes (eq. II.1-35);
    ``residual_mass`` is M_S − Σ_i M_ei, the high-frequency limit."""

    freq_hz: FloatArray
    matrix: ComplexArray
    static_mass: FloatArray
    natural_freq_hz: FloatArray
    damping_ratio: FloatArray
    effective_mass: FloatArray
    residual_mass: FloatArray | None = None


def _square(name: str, value: ArrayLike, n: int | None = None) -> FloatArray:
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[0] != arr.shape[1] or arr.shape[0] < 1:
        raise ValueError(f"{name} must be a square matrix, got shape {arr.shape}")
    if n is not None and arr.shape[0] != n:
        raise ValueError(f"{name} is {arr.shape[0]}×{arr.shape[0]}, expected {n}×{n}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} has non-finite values")
    return arr


def _check_symmetric(name: str, arr: FloatArray) -> None:
    scale = float(np.max(np.abs(arr))) if arr.size else 0.0
    diff = np.abs(arr - np.swapaxes(arr, -1, -2))
    if scale > 0.0 and float(np.max(diff)) > 1e-12 * scale:
        where = np.unravel_index(int(np.argmax(diff)), diff.shape)
        i, j = int(where[-2]), int(where[-1])
        raise ValueError(
            f"{name} must be symmetric: element [{i}][{j}] = {arr[where]!r} but [{j}][{i}] = "
            f"{arr[(*where[:-2], j, i)]!r}"
        )


def _frequencies(freq_hz: ArrayLike) -> FloatArray:
    freq = np.asarray(freq_hz, dtype=np.float64).reshape(-1)
    if not np.all(np.isfinite(freq)) or np.any(freq < 0.0):
        raise ValueError("freq_hz must be finite and >= 0")
    return freq


def _modal_dynamic_mass(
    freq: FloatArray, ms: FloatArray, fn: FloatArray, zeta: FloatArray, me: FloatArray, mr: FloatArray
) -> DynamicMass:
    """M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei, H_i(ω) = 1/(ω_i² − ω² + 2jζ_iω_iω) (eq. II.1-35), checked inputs."""
    w = 2.0 * math.pi * freq[:, np.newaxis]
    wi = 2.0 * math.pi * fn[np.newaxis, :]
    factor = w**2 / (wi**2 - w**2 + 2j * zeta[np.newaxis, :] * wi * w)  # (n_freq, n_modes)
    matrix = ms[np.newaxis, :, :] + np.einsum("fm,mij->fij", factor, me)
    return DynamicMass(
        freq_hz=freq,
        matrix=np.asarray(matrix, dtype=np.complex128),
        static_mass=ms,
        natural_freq_hz=fn,
        damping_ratio=zeta,
        effective_mass=me,
        residual_mass=mr,
    )


def modal_dynamic_mass(
    freq_hz: ArrayLike,
    *,
    natural_freq_hz: ArrayLike,
    damping_ratio: ArrayLike,
    effective_mass: ArrayLike,
    static_mass: ArrayLike | None = None,
    residual_mass: ArrayLike | None = None,
) -> DynamicMass:
    """M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei, H_i(ω) = 1/(ω_i² − ω² + 2jζ_iω_iω) (eq. II.1-35), from the
    effective modal masses M_ei (App. II: δ_i·δ_iᵀ/μ_i, see :func:`effective_modal_mass`).

    Give exactly one of ``static_mass`` M_S (the rigid mass of eq. II.1-38, M(0)) and ``residual_mass``
    M_R = M_S − Σ_i M_ei (the mass that stays rigidly on the interface, the limit of M(ω) for ω → ∞), so
    M_S = M_R + Σ_i M_ei. With M_S = m1 + m2, one mode ω1 = sqrt(k/m2), ζ1 = c/(2·m2·ω1) and M_e1 = m2
    this is eq. II.1-42 (:func:`two_dof_dynamic_mass`).

    Parameters
    ----------
    freq_hz : array_like, shape (n_freq,)
        Frequencies [Hz], finite and >= 0 (ω = 2πf).
    natural_freq_hz, damping_ratio : array_like, shape (n_modes,)
        Fixed-interface natural frequencies f_i > 0 [Hz] and modal damping ratios ζ_i >= 0.
    effective_mass : array_like, shape (n_modes, n, n)
        M_ei, symmetric [kg, kg m, kg m²].
    static_mass, residual_mass : array_like, shape (n, n)
        M_S or M_R, symmetric.
    """
    if (static_mass is None) == (residual_mass is None):
        raise ValueError("give static_mass (M_S) or residual_mass (M_R = M_S − Σ M_ei), not both or neither")
    freq = _frequencies(freq_hz)
    given_name = "static_mass" if static_mass is not None else "residual_mass"
    given = _square(given_name, static_mass if static_mass is not None else residual_mass)  # type: ignore[arg-type]
    _check_symmetric(given_name, given)
    n = given.shape[0]
    fn = np.asarray(natural_freq_hz, dtype=np.float64).reshape(-1)
    zeta = np.asarray(damping_ratio, dtype=np.float64).reshape(-1)
    if fn.size != zeta.size:
        raise ValueError(f"natural_freq_hz has {fn.size} values but damping_ratio has {zeta.size}")
    if not np.all(np.isfinite(fn)) or np.any(fn <= 0.0):
        raise ValueError("natural_freq_hz must be finite and > 0")
    if not np.all(np.isfinite(zeta)) or np.any(zeta < 0.0):
        raise ValueError("damping_ratio must be finite and >= 0")
    me = np.asarray(effective_mass, dtype=np.float64)
    if me.size == 0 and fn.size == 0:
        me = np.zeros((0, n, n))
    if me.shape != (fn.size, n, n):
        raise ValueError(f"effective_mass has shape {me.shape}, expected ({fn.size}, {n}, {n})")
    if not np.all(np.isfinite(me)):
        raise ValueError("effective_mass has non-finite values")
    _check_symmetric("effective_mass", me)
    total = me.sum(axis=0)
    if static_mass is not None:
        ms, mr = given, given - total
    else:
        ms, mr = given + total, given
    return _modal_dynamic_mass(freq, ms, fn, zeta, me, mr)


def dynamic_mass(
    freq_hz: ArrayLike,
    static_mass: ArrayLike,
    *,
    natural_freq_hz: ArrayLike,
    damping_ratio: ArrayLike,
    participation: ArrayLike,
    modal_mass: ArrayLike | None = None,
) -> DynamicMass:
    """M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei, H_i(ω) = 1/(ω_i² − ω² + 2jζ_iω_iω) (eq. II.1-35).

    Parameters
    ----------
    freq_hz : array_like, shape (n_freq,)
        Frequencies [Hz] (ω = 2πf).
    static_mass : array_like, shape (n, n)
        M_S (eq. II.1-38 for n = 6).
    natural_freq_hz, damping_ratio : array_like, shape (n_modes,)
        Fixed-interface natural frequencies [Hz] and modal damping ratios.
    participation : array_like, shape (n_modes, n)
        Coupling vectors δ_i (eqs. II.1-22/-23 stacked).
    modal_mass : array_like, shape (n_modes,), optional
        μ_i (eq. II.1-28); 1 for mass-normalised modes.
    """
    freq = _frequencies(freq_hz)
    ms = np.asarray(static_mass, dtype=np.float64)
    if ms.ndim != 2 or ms.shape[0] != ms.shape[1]:
        raise ValueError(f"static_mass must be square, got shape {ms.shape}")
    fn = np.asarray(natural_freq_hz, dtype=np.float64).reshape(-1)
    zeta = np.asarray(damping_ratio, dtype=np.float64).reshape(-1)
    if fn.size != zeta.size or np.any(fn <= 0.0) or np.any(zeta < 0.0):
        raise ValueError("natural_freq_hz (> 0) and damping_ratio (>= 0) must have one value per mode")
    me = effective_modal_mass(participation, modal_mass)
    if me.shape[0] != fn.size or me.shape[1:] != ms.shape:
        raise ValueError(
            f"participation has shape {me.shape[0]}×{me.shape[1]}, expected {fn.size} modes × {ms.shape[0]}"
        )
    return _modal_dynamic_mass(freq, ms, fn, zeta, me, ms - me.sum(axis=0))


def two_dof_dynamic_mass(
    freq_hz: ArrayLike, *, m1_kg: float, m2_kg: float, k_n_m: float, c_n_s_m: float
) -> ComplexArray:
    """Closed form of eq. II.1-42: M(ω) = m1 + m2 + ω²·m2/(ω1² − ω² + 2jζ1ω1ω), ω1 = sqrt(k/m2),
    ζ1 = c/(2·m2·ω1): the free two-mass oscillator of fig. II.1-2 driven at m1."""
    for name, value in (("m1_kg", m1_kg), ("m2_kg", m2_kg), ("k_n_m", k_n_m)):
        if not math.isfinite(value) or value <= 0.0:
            raise ValueError(f"{name}={value!r} must be positive")
    if not math.isfinite(c_n_s_m) or c_n_s_m < 0.0:
        raise ValueError(f"c_n_s_m={c_n_s_m!r} must be >= 0")
    w = 2.0 * math.pi * np.asarray(freq_hz, dtype=np.float64)
    w1 = math.sqrt(k_n_m / m2_kg)
    zeta1 = c_n_s_m / (2.0 * m2_kg * w1)
    return np.asarray(
        m1_kg + m2_kg + w**2 * m2_kg / (w1**2 - w**2 + 2j * zeta1 * w1 * w), dtype=np.complex128
    )


def block_diagonal(blocks: Sequence[ArrayLike], n_freq: int) -> ComplexArray:
    """Stack per-source dynamic masses into the block-diagonal ᴰM (n_freq, Σn_j, Σn_j) (eq. I.3-8).

    Each block is (n_j, n_j) (frequency independent) or (n_freq, n_j, n_j).
    """
    arrays = []
    for j, block in enumerate(blocks):
        b = np.asarray(block)
        if b.ndim == 2:
            b = np.broadcast_to(b, (n_freq, *b.shape))
        if b.ndim != 3 or b.shape[0] != n_freq or b.shape[1] != b.shape[2]:
            raise ValueError(
                f"block {j} has shape {np.asarray(block).shape}, expected (n, n) or ({n_freq}, n, n)"
            )
        arrays.append(b)
    if not arrays:
        raise ValueError("blocks is empty")
    size = sum(b.shape[1] for b in arrays)
    out = np.zeros((n_freq, size, size), dtype=np.complex128)
    start = 0
    for b in arrays:
        n = b.shape[1]
        out[:, start : start + n, start : start + n] = b
        start += n
    return out


@dataclass(frozen=True)
class CoupledResponse:
    """Interface and evaluation-point response of N sources mounted on a structure (eq. 6.4-1)."""

    freq_hz: FloatArray
    interface_acceleration: ComplexArray
    interface_force: ComplexArray
    evaluation_acceleration: ComplexArray | None
    n_sources: int


def coupled_response(
    freq_hz: ArrayLike,
    *,
    structure_dynamic_mass: ArrayLike,
    source_dynamic_mass: ArrayLike | Sequence[ArrayLike],
    blocked_force: ArrayLike,
    structure_transfer: ArrayLike | None = None,
    dof_per_source: int = 6,
) -> CoupledResponse:
    """A₂ = (ˢM + ᴰM)⁻¹ᴰW, F₂ = ˢM·A₂ (eq. I.4-1), A₁ = ˢG·A₂ (eq. 6.4-1 / I.3-7), per frequency.

    Parameters
    ----------
    freq_hz : array_like, shape (n_freq,)
    structure_dynamic_mass : array_like, shape (n_freq, n, n)
        ˢM at the N interfaces, n = dof_per_source·N (the generalised dynamic mass of App. I).
    source_dynamic_mass : array_like (n_freq, n, n), or a sequence of N blocks (n_freq or none, 6, 6)
        ᴰM, block diagonal (eq. I.3-8); a sequence is assembled with :func:`block_diagonal`.
    blocked_force : array_like, shape (n_freq, n)
        Stacked blocked forces ᴰW (eq. I.3-9), complex amplitudes [N, N m].
    structure_transfer : array_like, shape (n_freq, M, n), optional
        ˢG from interface accelerations to the M evaluation-point accelerations.
    """
    freq = np.asarray(freq_hz, dtype=np.float64).reshape(-1)
    nf = freq.size
    sm = np.asarray(structure_dynamic_mass, dtype=np.complex128)
    if sm.ndim != 3 or sm.shape[0] != nf or sm.shape[1] != sm.shape[2]:
        raise ValueError(f"structure_dynamic_mass has shape {sm.shape}, expected ({nf}, n, n)")
    n = sm.shape[1]
    if dof_per_source < 1 or n % dof_per_source:
        raise ValueError(f"interface size {n} is not a multiple of dof_per_source={dof_per_source}")
    if isinstance(source_dynamic_mass, list | tuple):
        dm = block_diagonal(source_dynamic_mass, nf)
    else:
        dm = np.asarray(source_dynamic_mass, dtype=np.complex128)
    if dm.shape != sm.shape:
        raise ValueError(f"source dynamic mass has shape {dm.shape}, expected {sm.shape}")
    w = np.asarray(blocked_force, dtype=np.complex128)
    if w.shape != (nf, n):
        raise ValueError(f"blocked_force has shape {w.shape}, expected ({nf}, {n})")
    a2 = np.linalg.solve(sm + dm, w[:, :, np.newaxis])[:, :, 0]
    f2 = np.einsum("fij,fj->fi", sm, a2)
    a1: ComplexArray | None = None
    if structure_transfer is not None:
        g = np.asarray(structure_transfer, dtype=np.complex128)
        if g.ndim != 3 or g.shape[0] != nf or g.shape[2] != n:
            raise ValueError(f"structure_transfer has shape {g.shape}, expected ({nf}, M, {n})")
        a1 = np.asarray(np.einsum("fij,fj->fi", g, a2), dtype=np.complex128)
    return CoupledResponse(
        freq_hz=freq,
        interface_acceleration=np.asarray(a2, dtype=np.complex128),
        interface_force=np.asarray(f2, dtype=np.complex128),
        evaluation_acceleration=a1,
        n_sources=n // dof_per_source,
    )
