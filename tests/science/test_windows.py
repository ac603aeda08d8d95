"""Windows of table VI.1-1: formulas, scipy equivalence, gains."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import windows as sp_windows

from dmhub.science.windows import WINDOW_NAMES, get_window, window_properties

SIZES = [2, 3, 7, 8, 64, 1001]


def table_formula(name: str, n_samples: int, periodic: bool) -> np.ndarray:
    """Table VI.1-1 written out literally (denominator N-1, or N for the periodic variant)."""
    n = np.arange(n_samples, dtype=float)
    d = n_samples if periodic else n_samples - 1
    c = 2 * np.pi * n / d
    if name == "rectangular":
        return np.ones(n_samples)
    if name == "hanning":
        return 0.5 - 0.5 * np.cos(c)
    if name == "hamming":
        return 0.54 - 0.46 * np.cos(c)
    if name == "blackman-harris":
        return 0.423 - 0.498 * np.cos(c) + 0.0792 * np.cos(2 * c)
    if name == "flattop":  # MATLAB's flattopwin coefficients ([VI.8]); the table rounds them to 3 digits
        return (
            0.21557895
            - 0.41663158 * np.cos(c)
            + 0.277263158 * np.cos(2 * c)
            - 0.083578947 * np.cos(3 * c)
            + 0.006947368 * np.cos(4 * c)
        )
    raise AssertionError(name)


@pytest.mark.parametrize("name", WINDOW_NAMES)
@pytest.mark.parametrize("n", SIZES)
@pytest.mark.parametrize("periodic", [False, True])
def test_window_equals_the_table_formula(name: str, n: int, periodic: bool) -> None:
    np.testing.assert_allclose(
        get_window(name, n, periodic=periodic), table_formula(name, n, periodic), atol=1e-15
    )


@pytest.mark.parametrize(
    ("name", "scipy_name"),
    [("rectangular", "boxcar"), ("hanning", "hann"), ("hamming", "hamming"), ("flattop", "flattop")],
)
@pytest.mark.parametrize("n", SIZES)
@pytest.mark.parametrize("periodic", [False, True])
def test_window_equals_scipy_where_the_definition_is_the_same(
    name: str, scipy_name: str, n: int, periodic: bool
) -> None:
    ours = get_window(name, n, periodic=periodic)
    theirs = getattr(sp_windows, scipy_name)(n, sym=not periodic)
    np.testing.assert_allclose(ours, theirs, atol=2e-16)


def test_blackman_harris_is_the_manuals_three_term_window_not_scipys() -> None:
    ours = get_window("blackman-harris", 256)
    scipy_four_term = sp_windows.blackmanharris(256)
    assert np.max(np.abs(ours - scipy_four_term)) > 1e-2
    np.testing.assert_allclose(ours, sp_windows.general_cosine(256, [0.423, 0.498, 0.0792]), atol=1e-16)
    # the seed's rounded coefficients leave 0.423 - 0.498 + 0.0792 = 0.0042 at the ends
    assert ours[0] == pytest.approx(0.0042, abs=1e-12)


@pytest.mark.parametrize("name", WINDOW_NAMES)
def test_symmetric_and_periodic_relation(name: str) -> None:
    w = get_window(name, 100)
    np.testing.assert_allclose(w, w[::-1], atol=1e-15)
    # the periodic window is the symmetric window of N+1 samples without its last sample
    np.testing.assert_allclose(get_window(name, 100, periodic=True), get_window(name, 101)[:-1], atol=1e-15)
    assert get_window(name, 1).tolist() == [1.0]


# closed forms for periodic windows (full periods: Σcos = 0, Σcos² = N/2):
# coherent gain = a0, power gain = a0² + Σ_{k>0} a_k²/2, ENBW = power / a0²
def _closed_form(a: tuple[float, ...]) -> tuple[float, float, float]:
    power = a[0] ** 2 + sum(c**2 for c in a[1:]) / 2
    return a[0], power, power / a[0] ** 2


@pytest.mark.parametrize(
    ("name", "coefficients", "enbw_known"),
    [
        ("rectangular", (1.0,), 1.0),
        ("hanning", (0.5, 0.5), 1.5),
        ("hamming", (0.54, 0.46), 1.3628),
        ("blackman-harris", (0.423, 0.498, 0.0792), 1.7105),
        ("flattop", (0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368), 3.7702),
    ],
)
def test_gains_of_periodic_windows(name: str, coefficients: tuple[float, ...], enbw_known: float) -> None:
    n, fs = 4096, 3000.0
    gain, power, enbw = _closed_form(coefficients)
    props = window_properties(name, n, periodic=True, fs_hz=fs)
    assert props.coherent_gain == pytest.approx(gain, rel=1e-12)
    assert props.power_gain == pytest.approx(power, rel=1e-12)
    assert props.enbw_bins == pytest.approx(enbw, rel=1e-12)
    assert props.enbw_bins == pytest.approx(enbw_known, abs=1e-4)  # textbook values (Harris 1978 etc.)
    assert props.enbw_hz == pytest.approx(enbw * fs / n, rel=1e-12)


def test_symmetric_hanning_gains_by_hand() -> None:
    # Σ_{n=0}^{N-1} cos(2πn/(N-1)) = 1 (N-1 samples of a full period plus the last one)
    n = 1000
    props = window_properties("hanning", n)
    assert props.coherent_gain == pytest.approx(0.5 - 0.5 / n, rel=1e-12)
    assert props.enbw_bins == pytest.approx(1.5, rel=2e-3)
    assert props.enbw_hz is None and props.fs_hz is None
    assert window_properties("hanning", 100_000).enbw_bins == pytest.approx(1.5, rel=3e-5)


def test_power_gain_is_the_manuals_power_win_over_nfft() -> None:
    w = get_window("hamming", 512)
    power_win = sum(float(v) ** 2 for v in w)  # App. VI.2 loop
    assert window_properties("hamming", 512).power_gain == pytest.approx(power_win / 512, rel=1e-13)


@pytest.mark.parametrize(
    ("name", "n", "match"),
    [
        ("kaiser", 8, "window='kaiser' is not one of"),
        ("Hanning", 8, "window='Hanning'"),
        ("hanning", 0, "n=0 must be a positive integer"),
        ("hanning", -3, "n=-3"),
        ("hanning", 2.5, "n=2.5"),
        ("hanning", True, "n=True"),
    ],
)
def test_bad_window_parameters(name: str, n: int, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        get_window(name, n)


@pytest.mark.parametrize("fs", [0.0, -1.0, math.nan, math.inf])
def test_bad_sampling_frequency(fs: float) -> None:
    with pytest.raises(ValueError, match="fs_hz="):
        window_properties("hanning", 16, fs_hz=fs)
