"""Pre-processing (§8.2 [3]), recolouring (§8.2 [5]), zero-phase filters and decimation."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.signal as sp_signal
from scipy.linalg import toeplitz

from dmhub.science.preprocess import (
    bandpass,
    decimate,
    detrend,
    fit_ar,
    highpass,
    lowpass,
    prewhiten_ar,
    prewhiten_difference,
    recolour,
    remove_mean,
)
from dmhub.science.spectra import band_power, psd_welch


def test_remove_mean() -> None:
    rng = np.random.default_rng(1)
    x = rng.standard_normal((2, 3, 500)) + np.array([1.0, -2.0, 5.0])[:, None]
    result = remove_mean(x)
    np.testing.assert_allclose(result.x.mean(axis=-1), 0.0, atol=1e-14)
    np.testing.assert_allclose(result.mean, x.mean(axis=-1), rtol=1e-15)
    np.testing.assert_allclose(result.x + result.mean[..., None], x, rtol=0, atol=1e-14)
    assert result.unit == "" and remove_mean(x, unit="N").unit == "N"


def test_linear_detrend_equals_scipy() -> None:
    rng = np.random.default_rng(2)
    n = 1001
    x = rng.standard_normal((3, n)) + 0.01 * np.arange(n) - 4.0
    result = detrend(x, 100.0, order=1)
    np.testing.assert_allclose(result.x, sp_signal.detrend(x, type="linear", axis=-1), atol=1e-12)
    assert result.order == 1 and result.fs_hz == 100.0 and result.unit == ""
    assert detrend(x, 100.0, unit="N m").unit == "N m"


def test_polynomial_trend_is_removed_exactly_and_coefficients_rebuild_it() -> None:
    n = 2000
    u = np.linspace(-1.0, 1.0, n)
    trend = 3.0 - 2.0 * u + 0.5 * u**2 + 4.0 * u**3
    result = detrend(trend, 50.0, order=3)
    np.testing.assert_allclose(result.x, 0.0, atol=1e-12)
    np.testing.assert_allclose(result.coefficients, [3.0, -2.0, 0.5, 4.0], atol=1e-12)
    rebuilt = np.polynomial.polynomial.polyval(u, result.coefficients)
    np.testing.assert_allclose(rebuilt, result.trend, atol=1e-12)


def test_detrend_residual_is_orthogonal_to_the_polynomials() -> None:
    rng = np.random.default_rng(3)
    x = rng.standard_normal(777) + np.linspace(0, 30, 777) ** 2 * 0.01
    result = detrend(x, 1.0, order=2)
    u = np.linspace(-1, 1, 777)
    for power in range(3):
        assert abs(np.dot(result.x, u**power)) < 1e-9 * np.linalg.norm(x)
    assert detrend(x, 1.0, order=0).x == pytest.approx(x - x.mean())


def test_difference_prewhitening() -> None:
    rng = np.random.default_rng(4)
    x = rng.standard_normal((2, 100))
    result = prewhiten_difference(x, 10.0, coefficient=0.9)
    np.testing.assert_allclose(result.x, x[:, 1:] - 0.9 * x[:, :-1], rtol=1e-15)
    assert result.dropped_samples == 1 and result.unit == ""
    assert prewhiten_difference(x, 10.0, coefficient=0.9, unit="N").unit == "N"
    f = np.linspace(0, 5, 11)
    expected = 1 - 2 * 0.9 * np.cos(2 * np.pi * f / 10.0) + 0.81
    np.testing.assert_allclose(result.filter.power_response(f), expected, rtol=1e-13)


def _ar2(n: int, seed: int, phi: tuple[float, float] = (1.6, -0.8), sigma: float = 1.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    e = rng.normal(0.0, sigma, n + 1000)
    return sp_signal.lfilter([1.0], [1.0, -phi[0], -phi[1]], e)[1000:]


def test_yule_walker_by_hand() -> None:
    x = np.array([1.0, 3.0, -2.0, 0.5, 4.0, -1.0, 2.0, 0.0, -3.0, 1.5])
    c = x - x.mean()
    r = np.array([np.dot(c[: len(c) - k], c[k:]) / len(c) for k in range(3)])
    expected = np.linalg.solve(toeplitz(r[:2]), r[1:3])
    np.testing.assert_allclose(fit_ar(x, order=2, method="yule-walker"), expected, rtol=1e-12)
    design = np.stack([c[1:-1], c[:-2]], axis=1)
    expected_ls = np.linalg.lstsq(design, c[2:], rcond=None)[0]
    np.testing.assert_allclose(fit_ar(x, order=2, method="least-squares"), expected_ls, rtol=1e-12)


@pytest.mark.parametrize("method", ["yule-walker", "least-squares"])
def test_ar_fit_recovers_a_known_process(method: str) -> None:
    x = np.stack([_ar2(2**15, 5), _ar2(2**15, 6, phi=(0.5, 0.2))])
    phi = fit_ar(x, order=2, method=method)  # type: ignore[arg-type]
    # standard error of AR estimates ≈ sqrt((1 - φ2²)/N) ≤ 0.006 here
    np.testing.assert_allclose(phi, [[1.6, -0.8], [0.5, 0.2]], atol=0.03)
    whitened = prewhiten_ar(x, 1.0, order=2, method=method)  # type: ignore[arg-type]
    assert whitened.x.shape == (2, 2**15 - 2)
    assert whitened.filter.method == f"ar-{method}"
    assert prewhiten_ar(x, 1.0, order=2, method=method, unit="N").unit == "N"  # type: ignore[arg-type]
    np.testing.assert_allclose(whitened.filter.b[:, 0], 1.0)
    # the whitened process is white: low and high band powers per Hz agree
    psd = psd_welch(whitened.x, 1.0, segment_samples=512)
    low = band_power(psd, 0.02, 0.12).value
    high = band_power(psd, 0.38, 0.48).value
    np.testing.assert_allclose(low / high, 1.0, atol=0.1)


def test_recolouring_restores_the_ar_spectrum() -> None:
    fs = 200.0
    x = _ar2(2**16, 7)
    whitened = prewhiten_ar(x, fs, order=2)
    psd_white = psd_welch(whitened.x, fs, segment_samples=1024)
    recoloured = recolour(psd_white, whitened)
    assert recoloured.processing == ("recolour(ar-yule-walker, p=2)",)
    # theoretical AR(2) spectrum, σ_e = 1: PSD = (2/fs) / |1 - φ1 e^{-iω} - φ2 e^{-2iω}|²
    w = 2 * np.pi * recoloured.freq_hz / fs
    theory = (2 / fs) / np.abs(1 - 1.6 * np.exp(-1j * w) + 0.8 * np.exp(-2j * w)) ** 2
    # band averages (≈ 20 bins × 127 segments) within a few percent of the theory everywhere,
    # including the resonance peak that a direct Hanning PSD of x smears
    for f1 in (2.0, 10.0, 17.0, 40.0, 80.0):
        sel = (recoloured.freq_hz >= f1) & (recoloured.freq_hz < f1 + 4.0)
        assert recoloured.psd[sel].mean() / theory[sel].mean() == pytest.approx(1.0, rel=0.06)


def test_recolour_divides_by_the_power_response_and_flags_zeros() -> None:
    rng = np.random.default_rng(8)
    result = prewhiten_difference(rng.standard_normal(1000), 10.0, coefficient=1.0)
    psd = psd_welch(result.x, 10.0, segment_samples=100)
    recoloured = recolour(psd, result.filter)
    expected = psd.psd[1:] / (2 - 2 * np.cos(2 * np.pi * psd.freq_hz[1:] / 10.0))
    np.testing.assert_allclose(recoloured.psd[1:], expected, rtol=1e-12)
    assert math.isnan(recoloured.psd[0])  # |H(0)|² = 0 for the plain difference
    with pytest.raises(ValueError, match="whitening fs_hz=10 differs from the PSD's fs_hz=20"):
        recolour(psd_welch(result.x, 20.0, segment_samples=100), result)


def test_lowpass_250_hz_of_the_paddle_case() -> None:
    fs = 3000.0
    t = np.arange(int(2 * fs)) / fs
    passband = np.sin(2 * np.pi * 64.0 * t + 0.3)
    stopband = np.sin(2 * np.pi * 600.0 * t)
    result = lowpass(passband + stopband, fs, cutoff_hz=250.0)
    reference = sp_signal.sosfiltfilt(
        sp_signal.butter(8, 250.0, fs=fs, output="sos"), passband + stopband, axis=-1
    )
    np.testing.assert_allclose(result.x, reference, rtol=1e-12, atol=1e-12)
    middle = slice(1000, -1000)
    # zero phase, unit gain in the passband, the 600 Hz line attenuated by |H|² < 1e-5
    np.testing.assert_allclose(result.x[middle], passband[middle], atol=2e-4)
    assert result.kind == "lowpass" and result.cutoff_hz == (250.0,) and result.zero_phase
    assert (result.order, result.fs_hz, result.unit) == (8, fs, "")
    assert lowpass(passband, fs, cutoff_hz=250.0, unit="N").unit == "N"


def test_bandpass_and_highpass() -> None:
    fs = 1000.0
    t = np.arange(4000) / fs
    lines = {5.0: 1.0, 60.0: 1.0, 300.0: 1.0}
    x = sum(a * np.sin(2 * np.pi * f * t) for f, a in lines.items())
    band = bandpass(x, fs, low_hz=30.0, high_hz=120.0)
    middle = slice(1000, -1000)
    np.testing.assert_allclose(band.x[middle], np.sin(2 * np.pi * 60.0 * t)[middle], atol=5e-3)
    assert band.cutoff_hz == (30.0, 120.0)
    assert bandpass(x, fs, low_hz=30.0, high_hz=120.0, unit="m/s^2").unit == "m/s^2"
    high = highpass(x, fs, cutoff_hz=150.0, order=6, unit="N")
    assert (high.kind, high.order, high.unit) == ("highpass", 6, "N")
    np.testing.assert_allclose(high.x[middle], np.sin(2 * np.pi * 300.0 * t)[middle], atol=5e-3)


def test_decimation() -> None:
    fs = 1000.0
    t = np.arange(10_000) / fs
    x = np.stack([np.sin(2 * np.pi * 10.0 * t), np.sin(2 * np.pi * 400.0 * t)])
    result = decimate(x, fs, factor=4)
    np.testing.assert_allclose(result.x, sp_signal.decimate(x, 4, ftype="iir", zero_phase=True), rtol=1e-12)
    assert result.fs_hz == 250.0 and result.stages == (4,) and result.x.shape == (2, 2500)
    assert (result.fs_in_hz, result.factor, result.ftype, result.unit) == (fs, 4, "iir", "")
    assert decimate(x, fs, factor=4, unit="N").unit == "N"
    middle = slice(200, -200)
    # in the passband the shape is kept within the Chebyshev-I ripple (0.05 dB per pass, 2 passes)
    ripple = 10 ** (2 * 0.05 / 20) - 1
    np.testing.assert_allclose(result.x[0, middle], np.sin(2 * np.pi * 10.0 * t[::4])[middle], atol=ripple)
    assert np.max(np.abs(result.x[1, middle])) < 1e-3  # 400 Hz would alias to 100 Hz: removed
    staged = decimate(x, fs, factor=20)
    assert staged.stages == (10, 2) and staged.fs_hz == 50.0
    fir = decimate(x, fs, factor=5, ftype="fir")
    np.testing.assert_allclose(fir.x, sp_signal.decimate(x, 5, ftype="fir", zero_phase=True), rtol=1e-12)
    assert decimate(x, fs, factor=1).x.shape == x.shape


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: detrend(np.ones(5), 1.0, order=5), "order=5"),
        (lambda: detrend(np.ones(5), 0.0), "fs=0.0"),
        (lambda: detrend(np.array([]), 1.0), "x is empty"),
        (lambda: remove_mean(np.array([1.0, np.nan])), "non-finite"),
        (lambda: prewhiten_difference(np.ones(10), 1.0, coefficient=1.5), "coefficient=1.5"),
        (lambda: prewhiten_ar(np.ones(10), 1.0, order=6), "order=6"),
        (lambda: prewhiten_ar(np.ones(100), 1.0, order=2), "constant"),
        (lambda: fit_ar(np.arange(100.0), order=2, method="burg"), "method='burg'"),
        (
            lambda: lowpass(np.ones(1000), 1000.0, cutoff_hz=500.0),
            "cutoff_hz=500.0 must be below the Nyquist",
        ),
        (lambda: lowpass(np.ones(1000), 1000.0, cutoff_hz=-1.0), "cutoff_hz=-1.0"),
        (lambda: lowpass(np.ones(20), 1000.0, cutoff_hz=100.0), "x has 20 samples"),
        (lambda: bandpass(np.ones(1000), 1000.0, low_hz=200.0, high_hz=100.0), "low_hz=200.0 must be below"),
        (lambda: decimate(np.ones(1000), 1000.0, factor=17), "factor=17"),
        (lambda: decimate(np.ones(1000), 1000.0, factor=0), "factor=0"),
        (lambda: decimate(np.ones(20), 1000.0, factor=2), "too short"),
        (lambda: decimate(np.ones(100), 1000.0, factor=2, ftype="cic"), "ftype='cic'"),
    ],
)
def test_bad_parameters_raise_value_error(call, match: str) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=match):
        call()
