"""The cross-spectral matrix (dmhub.science.cross_spectra): Hermitian and positive semi-definite per
bin, its diagonal psd_welch's PSD, every element scipy.signal.csd's, a known transfer y = 2·x(t − τ)
giving |S_xy| = 2·S_xx and the phase −2πfτ, the unit mean and the rescaling to worst-case auto spectra,
and the JSON round trip."""

from __future__ import annotations

import json

import numpy as np
import pytest
import scipy.signal as sps

from dmhub.science.cross_spectra import (
    CrossSpectralMatrix,
    cross_spectral_matrix,
    mean_matrix,
    rescale_to_auto_spectra,
)
from dmhub.science.spectra import psd_welch

FS = 1000.0
RNG = np.random.default_rng(20)
AXES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
UNITS = ("N", "N", "N", "N m", "N m", "N m")


def _six(seed: int, n: int = 8192) -> np.ndarray:
    """Six correlated channels: mixtures of three seeded white noises."""
    rng = np.random.default_rng(seed)
    sources = rng.standard_normal((3, n))
    mix = np.random.default_rng(1).standard_normal((6, 3))
    return mix @ sources + 0.1 * rng.standard_normal((6, n))


def test_the_matrix_is_hermitian_psd_and_its_diagonal_is_psd_welch() -> None:
    x = _six(0)
    m = cross_spectral_matrix(x, FS, channels=AXES, units=UNITS, segment_samples=512)
    assert m.csd.shape == (257, 6, 6)
    np.testing.assert_allclose(m.csd, np.conj(np.transpose(m.csd, (0, 2, 1))), rtol=0, atol=1e-15)
    eig = np.linalg.eigvalsh(m.csd)
    # PSD: the smallest eigenvalue is ≥ −(round-off of the largest)
    assert np.all(eig[:, 0] >= -1e-12 * eig[:, -1])
    ref = psd_welch(x, FS, segment_samples=512).psd
    np.testing.assert_allclose(m.psd, ref, rtol=1e-12, atol=0)
    assert np.all(np.abs(np.diagonal(m.csd, axis1=1, axis2=2).imag) == 0.0)


def test_every_element_equals_scipy_csd() -> None:
    x = _six(1, 4096)
    m = cross_spectral_matrix(x, FS, channels=AXES, segment_samples=256, overlap=0.5)
    for i, j in ((0, 1), (2, 5), (4, 3)):
        _, ref = sps.csd(
            x[i],
            x[j],
            FS,
            window=sps.get_window("hann", 256, fftbins=False),
            nperseg=256,
            noverlap=128,
            detrend=False,
            scaling="density",
        )
        np.testing.assert_allclose(m.csd[:, i, j], ref, rtol=1e-10, atol=1e-14 * np.abs(ref).max())


def test_a_known_transfer_y_equals_2x_delayed_gives_the_gain_and_the_delay_phase() -> None:
    """y(t) = 2·x(t − τ) with τ = 3 samples (a circular shift of white noise, so exact for every
    segment but the wrap-around one): |S_xy| = 2·S_xx, arg S_xy = −2πfτ, coherence 1."""
    n, delay = 2**15, 3
    x = RNG.standard_normal(n)
    y = 2.0 * np.roll(x, delay)
    m = cross_spectral_matrix(
        np.vstack([x, y]), FS, channels=("Fx", "Fy"), segment_samples=1024, window="hanning"
    )
    f = m.freq_hz
    band = (f > 5) & (f < 400)
    sxx, sxy = m.csd[band, 0, 0].real, m.csd[band, 0, 1]
    # a Hann window on a 1024-sample segment leaks a fraction ~τ/n of the power across the delay:
    # the estimate differs from the exact transfer by O(τ/n_seg) = 0.3 %
    np.testing.assert_allclose(np.abs(sxy) / sxx, 2.0, rtol=5e-3)
    phase = m.relative_phase()[band, 0, 1]
    expected = -2 * np.pi * f[band] * delay / FS
    np.testing.assert_allclose(np.angle(np.exp(1j * (phase - expected))), 0.0, atol=5e-3)
    np.testing.assert_allclose(m.coherence()[band, 0, 1], 1.0, atol=1e-2)
    assert m.relative_phase()[band, 1, 0] == pytest.approx(-phase)


def test_the_mean_over_units_stays_hermitian_psd_and_rescaling_keeps_coherence() -> None:
    units = [
        cross_spectral_matrix(_six(s), FS, channels=AXES, units=UNITS, segment_samples=512) for s in (2, 3, 4)
    ]
    mean = mean_matrix(units)
    np.testing.assert_allclose(mean.csd, (units[0].csd + units[1].csd + units[2].csd) / 3, rtol=1e-14)
    assert mean.rule == "mean over 3 units" and mean.n_averaged == 3
    assert np.all(np.linalg.eigvalsh(mean.csd)[:, 0] >= -1e-12 * np.linalg.eigvalsh(mean.csd)[:, -1])
    worst = np.max(np.stack([u.psd for u in units]), axis=0)  # the worst-case auto spectra
    scaled = rescale_to_auto_spectra(mean, worst)
    np.testing.assert_allclose(scaled.psd, worst, rtol=1e-12)
    np.testing.assert_allclose(scaled.coherence(), mean.coherence(), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(scaled.relative_phase()[1:], mean.relative_phase()[1:], atol=1e-12)
    with pytest.raises(ValueError, match="another frequency grid"):
        mean_matrix(
            [units[0], cross_spectral_matrix(_six(5), FS, channels=AXES, units=UNITS, segment_samples=256)]
        )


def test_the_json_round_trip_is_exact() -> None:
    m = cross_spectral_matrix(_six(6, 2048), FS, channels=AXES, units=UNITS, segment_samples=256)
    back = CrossSpectralMatrix.from_dict(json.loads(json.dumps(m.to_dict())))
    np.testing.assert_array_equal(back.csd, m.csd)
    assert back.channels == AXES and back.units == UNITS and back.df_hz == m.df_hz
