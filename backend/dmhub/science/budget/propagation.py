"""Propagation of the sources' wrenches through the structure to the evaluation points (manual §6.4,
eq. 6.4-1, App. I; DOMAIN.md §9).

Two forms, as the structures team delivers them:

* **uncoupled**, y = H(ω)·T·W(ω) with H = ˢG·ˢM⁻¹ the structure's force → output FRF (M outputs per 6
  spacecraft-frame wrench components at the installation): valid when the sources are light against the
  structure (ᴰM ≪ ˢM). Continuous spectra by :func:`propagate_psd`, lines by :func:`propagate_lines`.
* **coupled**, eq. 6.4-1: A₁(ω) = ˢG(ω)·(ˢM(ω) + ᴰM(ω))⁻¹·ᴰW(ω), by :func:`coupled_response`, with ˢG the
  output per interface acceleration (M × 6N), ˢM the structure's apparent (dynamic) mass at the N
  interfaces (6N × 6N), ᴰM the sources' free dynamic masses (block-diagonal 6N × 6N) and ᴰW the stacked
  blocked wrenches (6N), all in the spacecraft frame.

Complex amplitudes are 0-peak (a line x(t) = Re(A·e^{iωt})); spectral densities are one-sided.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.budget._arrays import (
    ComplexArray,
    check_shape,
    complex_array,
    frequency_grid,
    real_array,
)


def interpolate_frf(f_grid: ArrayLike, H: ArrayLike, f_query: ArrayLike) -> ComplexArray:
    """A transfer function tabulated on ``f_grid`` (nf,) [Hz] — ``H`` of shape (nf, ...) — at ``f_query``
    [Hz], linearly in the real and the imaginary parts between the two neighbouring grid points.

    Returns shape ``np.shape(f_query) + H.shape[1:]``. A query outside [f_grid[0], f_grid[-1]] raises
    ``ValueError`` (no extrapolation of a structure's FRF).
    """
    f = frequency_grid("f_grid", f_grid)
    h = complex_array("H", H)
    if h.ndim == 0 or h.shape[0] != f.size:
        raise ValueError(f"H must have {f.size} frequencies on its first axis, got shape {h.shape}")
    q = real_array("f_query", f_query)
    flat = q.reshape(-1)
    outside = (flat < f[0]) | (flat > f[-1])
    if np.any(outside):
        bad = float(flat[outside][0])
        raise ValueError(
            f"f_query={bad:g} Hz is outside the transfer function's grid [{float(f[0]):g}, {float(f[-1]):g}] Hz"
        )
    if f.size == 1:
        out = np.broadcast_to(h[0], (flat.size, *h.shape[1:])).copy()
    else:
        j = np.clip(np.searchsorted(f, flat, side="right") - 1, 0, f.size - 2)
        w = (flat - f[j]) / (f[j + 1] - f[j])
        w = w.reshape((flat.size,) + (1,) * (h.ndim - 1))
        out = (1.0 - w) * h[j] + w * h[j + 1]
    return np.asarray(out.reshape(q.shape + h.shape[1:]), dtype=np.complex128)


def _transform(T: ArrayLike, k: int) -> ComplexArray:
    t = complex_array("T", T)
    check_shape("T", t, (k, k))
    return t


def propagate_psd(H: ArrayLike, T: ArrayLike, S_ww: ArrayLike) -> ComplexArray:
    """The output cross-spectral density S_yy = H·T·S_WW·Tᵀ·Hᴴ at every frequency (DOMAIN.md §9).

    ``H`` (nf, M, 6) the structure's FRF from the spacecraft-frame wrench at the installation to the M
    outputs (more generally (nf, M, K) with T (K, K) and S_ww (nf, K, K), e.g. K = 6N for several
    sources stacked, T block-diagonal); ``T`` (6, 6) the installation's real :func:`~dmhub.science.budget.frames.wrench_transform`;
    ``S_ww`` (nf, 6, 6) the source's one-sided cross-spectral density of its interface wrench (Hermitian;
    diagonal when only auto-spectra are known) [N²/Hz, (N·m)²/Hz, N²·m/Hz]. Returns (nf, M, M), Hermitian,
    its diagonal the outputs' one-sided auto-spectra (real, ≥ 0 up to rounding).
    """
    h = complex_array("H", H, ndim=3)
    nf, _, k = h.shape
    t = _transform(T, k)
    s = complex_array("S_ww", S_ww)
    check_shape("S_ww", s, (nf, k, k))
    ht = h @ t
    out: ComplexArray = ht @ s @ np.conj(np.swapaxes(ht, -1, -2))
    return out


def propagate_lines(
    f_grid: ArrayLike, H: ArrayLike, T: ArrayLike, f_lines: ArrayLike, W_lines: ArrayLike
) -> ComplexArray:
    """The outputs' complex 0-peak amplitudes (n, M) of n lines, line by line: y_k = H(f_k)·T·W_k.

    ``f_grid`` (nf,) [Hz] and ``H`` (nf, M, 6) the structure's FRF, interpolated at each line frequency by
    :func:`interpolate_frf` (a line outside the grid raises ``ValueError``); ``T`` (6, 6) the wrench
    transform; ``f_lines`` (n,) [Hz]; ``W_lines`` (n, 6) the lines' complex 0-peak interface wrenches
    (magnitude and phase; a real amplitude is phase 0).
    """
    h = complex_array("H", H, ndim=3)
    fl = real_array("f_lines", f_lines, ndim=1)
    w = complex_array("W_lines", W_lines)
    check_shape("W_lines", w, (fl.size, h.shape[2]))
    t = _transform(T, h.shape[2])
    hk = interpolate_frf(f_grid, h, fl)  # (n, M, 6)
    out: ComplexArray = np.einsum("nmk,kl,nl->nm", hk, t, w)
    return out


def _coupled_parts(G: ArrayLike, Ms: ArrayLike, Md: ArrayLike | None) -> tuple[ComplexArray, ComplexArray]:
    g = complex_array("G", G, ndim=3)
    nf, _, k = g.shape
    if k % 6 != 0:
        raise ValueError(f"G must have 6N interface columns, got {k}")
    ms = complex_array("Ms", Ms)
    check_shape("Ms", ms, (nf, k, k))
    if Md is None:
        return g, ms
    md = complex_array("Md", Md)
    check_shape("Md", md, (nf, k, k))
    return g, ms + md


def _solve(A: ComplexArray, B: ComplexArray, what: str) -> ComplexArray:
    """A⁻¹·B at every frequency by ``np.linalg.solve``; a singular A names the frequency index."""
    try:
        out = np.asarray(np.linalg.solve(A, B), dtype=np.complex128)
    except np.linalg.LinAlgError:
        bad = next((i for i in range(A.shape[0]) if _singular(A[i])), 0)
        raise ValueError(f"{what} is singular at frequency index {bad}") from None
    return out


def coupled_response(G: ArrayLike, Ms: ArrayLike, Md: ArrayLike, W: ArrayLike) -> ComplexArray:
    """The coupled response of eq. 6.4-1 (App. I): A₁(ω) = ˢG(ω)·(ˢM(ω) + ᴰM(ω))⁻¹·ᴰW(ω), (nf, M).

    ``G`` (nf, M, 6N) the outputs per interface acceleration (interface motion prescribed);
    ``Ms`` (nf, 6N, 6N) the structure's apparent mass at the N interfaces; ``Md`` (nf, 6N, 6N) the
    sources' free dynamic masses (block-diagonal, one 6×6 block per source) [kg, kg·m, kg·m²];
    ``W`` (nf, 6N) the stacked blocked wrenches (spacecraft frame, complex 0-peak or spectral
    amplitudes). (ˢM + ᴰM)·A₂ = ᴰW is solved for the interface acceleration A₂ at every frequency with
    ``np.linalg.solve`` (never an explicit inverse); a singular system raises ``ValueError`` naming the
    frequency index. With ᴰM = 0 this is y = H·W, H = ˢG·ˢM⁻¹ (the uncoupled form). For lines off the
    grid, interpolate G, Ms and Md at the line frequencies first (:func:`interpolate_frf`) and pass the
    lines as the "frequencies".
    """
    g, total = _coupled_parts(G, Ms, Md)
    w = complex_array("W", W)
    check_shape("W", w, (g.shape[0], g.shape[2]))
    a2 = _solve(total, w[..., None], "Ms + Md")[..., 0]
    out: ComplexArray = np.einsum("fmk,fk->fm", g, a2)
    return out


def coupled_frf(G: ArrayLike, Ms: ArrayLike, Md: ArrayLike) -> ComplexArray:
    """The coupled force → output FRF of eq. 6.4-1, ˢG·(ˢM + ᴰM)⁻¹ (nf, M, 6N): what multiplies the
    stacked blocked wrenches ᴰW (so ``coupled_frf(G, Ms, Md) @ W == coupled_response(G, Ms, Md, W)``),
    and what :func:`propagate_psd` takes (with T = I of 6N, the sources' S_WW block-diagonal) for
    continuous spectra with coupling. Computed as ((ˢM + ᴰM)ᵀ)⁻¹·ˢGᵀ transposed, by ``np.linalg.solve``.
    """
    g, total = _coupled_parts(G, Ms, Md)
    out: ComplexArray = np.swapaxes(
        _solve(np.swapaxes(total, -1, -2), np.swapaxes(g, -1, -2), "Ms + Md"), -1, -2
    )
    return out


def structure_frf(G: ArrayLike, Ms: ArrayLike) -> ComplexArray:
    """The uncoupled force → output FRF H = ˢG·ˢM⁻¹ (nf, M, 6N) (DOMAIN.md §9): eq. 6.4-1 with ᴰM = 0,
    the form to use when the sources are light against the structure (ᴰM ≪ ˢM) or their dynamic masses
    are unknown."""
    g, ms = _coupled_parts(G, Ms, None)
    out: ComplexArray = np.swapaxes(_solve(np.swapaxes(ms, -1, -2), np.swapaxes(g, -1, -2), "Ms"), -1, -2)
    return out


def interface_force(Ms: ArrayLike, Md: ArrayLike, W: ArrayLike) -> ComplexArray:
    """The wrench actually acting on the structure, F₂ = ˢM·(ˢM + ᴰM)⁻¹·ᴰW (eq. I.4-1), (nf, 6N) —
    not the blocked wrench ᴰW unless ᴰM ≪ ˢM."""
    ms = complex_array("Ms", Ms, ndim=3)
    nf, k, _ = ms.shape
    check_shape("Ms", ms, (nf, k, k))
    md = complex_array("Md", Md)
    check_shape("Md", md, (nf, k, k))
    w = complex_array("W", W)
    check_shape("W", w, (nf, k))
    a2 = _solve(ms + md, w[..., None], "Ms + Md")
    out: ComplexArray = (ms @ a2)[..., 0]
    return out


def _singular(matrix: ComplexArray) -> bool:
    try:
        np.linalg.solve(matrix, np.zeros(matrix.shape[0], dtype=np.complex128))
    except np.linalg.LinAlgError:
        return True
    return False


__all__ = [
    "coupled_frf",
    "coupled_response",
    "interface_force",
    "interpolate_frf",
    "propagate_lines",
    "propagate_psd",
    "structure_frf",
]
