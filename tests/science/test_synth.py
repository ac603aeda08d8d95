"""Synthetic reaction-wheel runs: the truth they claim is in the data (manual §10.1, App. V)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from dmhub.science.dynamics.wheel import (
    COMPONENTS,
    BearingGeometry,
    HarmonicTable,
    bearing_frequencies,
    line_band_power,
)
from dmhub.science.synth import (
    BearingLine,
    StructuralMode,
    WheelSynthSpec,
    campaign_seed,
    synth_wheel_campaign,
    synth_wheel_run,
    type_m_like_spec,
)
from dmhub.science.units import RAD_S_PER_RPM

BEARING = BearingGeometry(7.144e-3, 35e-3, math.radians(15.0), 11)
OMEGA = 2 * math.pi * 20.0  # 1200 rpm: integer harmonics fall on the bins of a 2 s record at 1 kHz


def _spec(**overrides) -> WheelSynthSpec:  # type: ignore[no-untyped-def]
    base = {
        "harmonics": (HarmonicTable("Fz", "N", h=np.array([1.0, 2.0]), coefficient=np.array([4e-7, 1e-7])),),
        "static_imbalance_kg_m": 5e-6,
        "dynamic_imbalance_kg_m2": 8e-7,
        "bearing": BEARING,
        "bearing_lines": (BearingLine("cage", {"Mz": 3e-9}),),
    }
    base.update(overrides)
    return WheelSynthSpec(**base)


def _bin(data: np.ndarray, fs: float, freq: float) -> complex:  # type: ignore[type-arg]
    spectrum = np.fft.rfft(data) * 2 / data.size
    return complex(spectrum[round(freq * data.size / fs)])


def test_run_layout_and_determinism() -> None:
    first = synth_wheel_run(_spec(sensor_noise_rms=1e-3), OMEGA, fs_hz=1000.0, duration_s=2.0, seed=4)
    again = synth_wheel_run(_spec(sensor_noise_rms=1e-3), OMEGA, fs_hz=1000.0, duration_s=2.0, seed=4)
    other = synth_wheel_run(_spec(sensor_noise_rms=1e-3), OMEGA, fs_hz=1000.0, duration_s=2.0, seed=5)
    assert first.channels == COMPONENTS and first.units == ("N", "N", "N", "N m", "N m", "N m")
    assert first.data.shape == (6, 2000) and first.data.dtype == np.float64
    np.testing.assert_array_equal(first.data, again.data)
    assert not np.allclose(first.data, other.data)
    assert first.speed_rpm == pytest.approx(1200.0)
    np.testing.assert_allclose(np.diff(first.time_s()), 1e-3)


def test_imbalance_lines_rotate_forward_with_the_stated_amplitude() -> None:
    run = synth_wheel_run(_spec(), OMEGA, fs_hz=1000.0, duration_s=2.0, seed=1)
    fx, fy = _bin(run.data[0], 1000.0, 20.0), _bin(run.data[1], 1000.0, 20.0)
    mx, my = _bin(run.data[3], 1000.0, 20.0), _bin(run.data[4], 1000.0, 20.0)
    assert abs(fx) == pytest.approx(5e-6 * OMEGA**2, rel=1e-9)  # F = U_s Ω² (eq. 10.1.2-6)
    assert abs(fy) == pytest.approx(5e-6 * OMEGA**2, rel=1e-9)
    assert abs(mx) == pytest.approx(8e-7 * OMEGA**2, rel=1e-9)  # T = U_d Ω² (eq. 10.1.2-8)
    # Fx = U cos(Ωt + φ), Fy = U sin(Ωt + φ): Fy lags Fx by 90° (rotation in the sense of the spin)
    assert np.angle(fy / fx) == pytest.approx(-math.pi / 2, abs=1e-9)
    assert np.angle(my / mx) == pytest.approx(-math.pi / 2, abs=1e-9)
    # Fz table line h = 2 with its C·Ω²
    assert abs(_bin(run.data[2], 1000.0, 40.0)) == pytest.approx(1e-7 * OMEGA**2, rel=1e-9)


def test_truth_table_matches_the_data() -> None:
    run = synth_wheel_run(_spec(), OMEGA, fs_hz=1000.0, duration_s=2.0, seed=2)
    cage_order = bearing_frequencies(1.0, BEARING).orders()["cage"]
    fx, mz = run.truth_for("Fx"), run.truth_for("Mz")
    np.testing.assert_allclose(fx.h, [1.0])
    np.testing.assert_allclose(fx.coefficient, [5e-6])
    assert fx.labels == ("static imbalance",)
    np.testing.assert_allclose(mz.h, [cage_order])
    assert mz.labels == ("cage",) and mz.unit == "N m"
    # the evaluated truth reproduces each channel exactly (no noise, no modes)
    for row, table in enumerate(run.truth):
        series = table.time_series(OMEGA, fs_hz=1000.0, n_samples=2000)
        np.testing.assert_allclose(run.data[row], series.data, rtol=0, atol=1e-15)
    # the non-integer cage line carries its power A²/2
    freq, psd = signal.welch(run.data[5], fs=1000.0, nperseg=2000, window="hann", detrend=False)
    power = line_band_power(freq, psd, cage_order * 20.0, df_hz=0.5, floor_half_width_bins=None)
    assert float(power) == pytest.approx((3e-9 * OMEGA**2) ** 2 / 2, rel=2e-3)


def test_structural_mode_amplifies_the_crossing_line() -> None:
    mode = StructuralMode(40.0, 0.01, peak_gain=6.0, components=("Fz",))
    run = synth_wheel_run(_spec(structural_modes=(mode,)), OMEGA, fs_hz=1000.0, duration_s=2.0, seed=3)
    assert abs(_bin(run.data[2], 1000.0, 40.0)) == pytest.approx(6.0 * 1e-7 * OMEGA**2, rel=1e-9)
    # a line far below the mode is almost untouched; other components not at all
    assert abs(_bin(run.data[2], 1000.0, 20.0)) == pytest.approx(4e-7 * OMEGA**2, rel=0.02)
    assert abs(_bin(run.data[0], 1000.0, 20.0)) == pytest.approx(5e-6 * OMEGA**2, rel=1e-9)
    np.testing.assert_allclose(run.truth_for("Fz").coefficient, [4e-7, 1e-7])  # the truth is un-amplified


def test_transmissibility_mode_isolates_above_resonance() -> None:
    mode = StructuralMode(10.0, 0.05, kind="transmissibility", components=("Fz",))
    run = synth_wheel_run(_spec(structural_modes=(mode,)), OMEGA, fs_hz=1000.0, duration_s=2.0, seed=3)
    r = 4.0
    gain = math.sqrt((1 + (0.1 * r) ** 2) / ((1 - r**2) ** 2 + (0.1 * r) ** 2))
    assert abs(_bin(run.data[2], 1000.0, 40.0)) == pytest.approx(gain * 1e-7 * OMEGA**2, rel=1e-9)


def test_noise_levels_and_the_resonance_hump() -> None:
    mode = StructuralMode(150.0, 0.02, peak_gain=5.0, components=("Fx",))
    spec = WheelSynthSpec(
        structural_modes=(mode,),
        sensor_noise_rms=(1e-3, 0, 0, 2e-4, 0, 0),
        broadband_rms=(2e-3, 0, 0, 0, 0, 0),
    )
    run = synth_wheel_run(spec, OMEGA, fs_hz=1000.0, duration_s=40.0, seed=9)
    assert float(np.std(run.data[3])) == pytest.approx(2e-4, rel=0.02)
    np.testing.assert_array_equal(run.data[1], 0.0)
    freq, psd = signal.welch(run.data[0], fs=1000.0, nperseg=1000)
    floor = 2 * (1e-3**2 + 2e-3**2) / 1000.0  # white noise: PSD = 2σ²/fs
    assert float(np.median(psd[(freq > 300) & (freq < 450)])) == pytest.approx(floor, rel=0.1)
    hump = float(psd[np.argmin(np.abs(freq - 150.0))])
    assert hump == pytest.approx(2 * (1e-3**2 + 25 * 2e-3**2) / 1000.0, rel=0.35)


def test_campaign_seeds_and_type_m_like_spec() -> None:
    spec = type_m_like_spec()
    speeds = np.array([1000.0, 2500.0, 4000.0]) * RAD_S_PER_RPM
    runs = synth_wheel_campaign(spec, speeds, fs_hz=3000.0, duration_s=1.0, seed=11)
    assert [run.seed for run in runs] == [campaign_seed(11, k) for k in range(3)]
    assert len({run.seed for run in runs}) == 3
    again = synth_wheel_campaign(spec, speeds, fs_hz=3000.0, duration_s=1.0, seed=11)
    np.testing.assert_array_equal(runs[2].data, again[2].data)
    one_n = runs[2].truth_for("Fx")
    i = int(np.argmin(np.abs(one_n.h - 1.0)))
    assert one_n.coefficient[i] * speeds[2] ** 2 == pytest.approx(2.5e-6 * (4000 * RAD_S_PER_RPM) ** 2)
    # within the example requirement of §10.1 (force ≤ 2e-4·f² N at the 1N frequency)
    f1 = speeds[2] / (2 * math.pi)
    assert one_n.coefficient[i] * speeds[2] ** 2 < 2e-4 * f1**2


def test_spec_validation() -> None:
    with pytest.raises(ValueError, match="static imbalance is that line"):
        WheelSynthSpec(
            harmonics=(HarmonicTable("Fx", "N", h=np.array([1.0]), coefficient=np.array([1e-6])),),
            static_imbalance_kg_m=1e-6,
        )
    with pytest.raises(ValueError, match="expected 'N m'"):
        WheelSynthSpec(harmonics=(HarmonicTable("Mz", "N", h=np.array([2.0]), coefficient=np.array([1e-6])),))
    with pytest.raises(ValueError, match="bearing geometry"):
        WheelSynthSpec(bearing_lines=(BearingLine("cage", {"Fx": 1e-7}),))
    with pytest.raises(ValueError, match="above fs/2"):
        synth_wheel_run(_spec(), 2 * math.pi * 300.0, fs_hz=1000.0, duration_s=1.0, seed=0)
    with pytest.raises(ValueError, match="6 values"):
        WheelSynthSpec(sensor_noise_rms=(1.0, 2.0))
