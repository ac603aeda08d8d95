"""The jig correction on spectra (dmhub.science.jig): the cross-spectral matrix of seeded signals against
scipy.signal.csd element by element, Hermitian with psd_welch's PSD on its diagonal; a known constant 2×2
transfer Q (the rest identity) whose corrected PSD is the PSD of the mixed signals W = Q·F computed in the
time domain (linearity of the DFT), a complex Q against the closed form Q S Qᴴ, the per-axis gains |Q_ii|²,
and the refusals."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.signal as sps

from dmhub.science.jig import (
    INTERFACE_CHANNELS,
    WelchGrid,
    apply_jig_to_psd,
    congruence,
    cross_spectral_matrix,
)
from dmhub.science.spectra import psd_welch
from dmhub.science.windows import get_window

FS = 1000.0
GRID: WelchGrid = {"segment_samples": 256, "nfft": 256, "overlap": 0.5, "window": "hanning"}
N_FREQ = GRID["nfft"] // 2 + 1


def _six(seed: int, n: int = 4096) -> np.ndarray:
    """Six correlated channels: mixtures of three seeded white noises plus a little independent noise."""
    rng = np.random.default_rng(seed)
    mix = np.random.default_rng(seed + 100).standard_normal((6, 3))
    return mix @ rng.standard_normal((3, n)) + 0.1 * rng.standard_normal((6, n))


def test_the_matrix_is_scipy_csd_element_by_element() -> None:
    x = _six(1)
    s = cross_spectral_matrix(x, FS, GRID)
    assert s.shape == (6, 6, N_FREQ)
    w = get_window("hanning", GRID["segment_samples"])
    for i in range(6):
        for j in range(6):
            # ⟨F_i F_j*⟩ is scipy's csd(x_j, x_i) = ⟨X_j* X_i⟩
            _, ref = sps.csd(
                x[j],
                x[i],
                FS,
                window=w,
                nperseg=256,
                noverlap=128,
                nfft=256,
                detrend=False,
                scaling="density",
            )
            np.testing.assert_allclose(s[i, j], ref, rtol=1e-10, atol=1e-14)


def test_the_matrix_is_hermitian_with_the_psd_on_its_diagonal() -> None:
    x = _six(2)
    s = cross_spectral_matrix(x, FS, GRID)
    np.testing.assert_allclose(s, np.conj(np.transpose(s, (1, 0, 2))), rtol=0, atol=1e-15)
    diag = np.real(np.diagonal(s, axis1=0, axis2=1)).T
    np.testing.assert_allclose(diag, psd_welch(x, FS, **GRID).psd, rtol=1e-12)
    np.testing.assert_allclose(np.imag(np.diagonal(s, axis1=0, axis2=1)), 0.0, atol=1e-15)


def _q_with_block(block: np.ndarray) -> np.ndarray:
    """Q (n_freq, 6, 6): ``block`` on (Fx, Fy), identity elsewhere, the same in every bin."""
    q = np.eye(6, dtype=np.complex128)
    q[:2, :2] = block
    return np.broadcast_to(q, (N_FREQ, 6, 6)).copy()


def test_a_known_2x2_transfer_gives_the_psd_of_the_mixed_signals() -> None:
    x = _six(3)
    block = np.array([[2.0, 0.5], [-1.0, 3.0]])
    before, after = apply_jig_to_psd(x, FS, GRID, _q_with_block(block), "matrix")
    w = x.copy()
    w[:2] = block @ x[:2]  # W = Q·F in the time domain: a constant real Q commutes with the DFT
    np.testing.assert_allclose(before, psd_welch(x, FS, **GRID).psd, rtol=1e-12)
    np.testing.assert_allclose(after, psd_welch(w, FS, **GRID).psd, rtol=1e-10, atol=1e-18)
    # the untouched axes keep their PSD
    np.testing.assert_allclose(after[2:], before[2:], rtol=1e-12)


def test_a_complex_q_is_the_congruence_q_s_qh() -> None:
    x = _six(4)
    rng = np.random.default_rng(5)
    q = rng.standard_normal((N_FREQ, 6, 6)) + 1j * rng.standard_normal((N_FREQ, 6, 6))
    s = cross_spectral_matrix(x, FS, GRID)
    ref = np.einsum("fik,klf,fjl->ijf", q, s, np.conj(q))  # Q S Qᴴ per bin, written out
    np.testing.assert_allclose(congruence(q, s), ref, rtol=1e-10, atol=1e-14)
    _, after = apply_jig_to_psd(x, FS, GRID, q, "matrix")
    np.testing.assert_allclose(after, np.real(np.diagonal(ref, axis1=0, axis2=1)).T, rtol=1e-10, atol=1e-14)
    assert np.all(after >= -1e-12)  # the diagonal of a positive semi-definite matrix


def test_per_axis_gain_scales_each_psd_by_the_gain_squared() -> None:
    x = _six(6)
    gains = np.array([1.0, 2.0, 0.5, 3.0, 1.5, 0.25])
    q = np.broadcast_to(np.diag(gains * np.exp(1j * 0.3)), (N_FREQ, 6, 6)).copy()
    before, after = apply_jig_to_psd(x, FS, GRID, q, "per-axis-gain")
    np.testing.assert_allclose(before, psd_welch(x, FS, **GRID).psd, rtol=1e-12)
    np.testing.assert_allclose(after, gains[:, None] ** 2 * before, rtol=1e-10)


def test_refusals_name_the_offending_value() -> None:
    x = _six(7)
    q = _q_with_block(np.eye(2))
    with pytest.raises(ValueError, match="'rotate'"):
        apply_jig_to_psd(x, FS, GRID, q, "rotate")
    with pytest.raises(ValueError, match=r"shape \(4096,\)"):
        cross_spectral_matrix(x[0], FS, GRID)
    with pytest.raises(ValueError, match="q must have shape"):
        apply_jig_to_psd(x, FS, GRID, q[:, :3, :3], "matrix")
    assert [name for name, _ in INTERFACE_CHANNELS] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
