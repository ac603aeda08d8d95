"""Spectrogram, waterfalls and order tracking (dmhub.science.timefreq)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import chirp, periodogram

from dmhub.science.lines import bearing_frequencies
from dmhub.science.spectra import psd_welch
from dmhub.science.timefreq import (
    RPM_PER_RAD_S,
    order_lines,
    order_spectrum,
    resample_to_angle,
    spectrogram,
    speed_binned_waterfall,
    waterfall_from_runs,
)
from dmhub.science.windows import get_window

FS = 3000.0


def _line_rms(freq: np.ndarray, psd: np.ndarray, df: float, f0: float, half_width: int = 2) -> float:
    k = round(f0 / df)
    k = k - 3 + int(np.argmax(psd[k - 3 : k + 4]))
    return math.sqrt(float(np.sum(psd[k - half_width : k + half_width + 1])) * df)


# ------------------------------------------------------------------------------------------- spectrogram


@pytest.mark.parametrize(("window", "nfft", "overlap"), [("hanning", None, 0.5), ("flattop", 2048, 0.75)])
def test_spectrogram_averages_to_psd_welch(window: str, nfft: int | None, overlap: float) -> None:
    rng = np.random.default_rng(1)
    x = rng.standard_normal((2, 3, 20_000))
    s = spectrogram(x, FS, segment_samples=1000, overlap=overlap, nfft=nfft, window=window)  # type: ignore[arg-type]
    p = psd_welch(x, FS, segment_samples=1000, overlap=overlap, nfft=nfft, window=window)  # type: ignore[arg-type]
    assert s.psd.shape == (2, 3, p.freq_hz.size, p.n_segments)
    assert np.array_equal(s.freq_hz, p.freq_hz)
    np.testing.assert_allclose(s.psd.mean(axis=-1), p.psd, rtol=1e-12)
    assert s.step_samples == 1000 - int(overlap * 1000)
    assert np.allclose(s.time_s, (np.arange(p.n_segments) * s.step_samples + 500) / FS)


def test_spectrogram_columns_are_segment_periodograms_with_parseval() -> None:
    rng = np.random.default_rng(2)
    x = rng.standard_normal(9000)
    s = spectrogram(x, FS, segment_samples=1024, overlap=0.5)
    w = get_window("hanning", 1024)
    for j in (0, 7, s.time_s.size - 1):
        segment = x[j * 512 : j * 512 + 1024]
        _, reference = periodogram(segment, FS, window=w, detrend=False, scaling="density")
        np.testing.assert_allclose(s.psd[:, j], reference, rtol=1e-11)
        # Parseval: Σ PSD·Δf = windowed mean square / window power
        assert np.sum(s.psd[:, j]) * s.df_hz == pytest.approx(
            np.sum((segment * w) ** 2) / np.sum(w**2), rel=1e-12
        )


def test_spectrogram_of_a_chirp_tracks_the_instantaneous_frequency() -> None:
    t = np.arange(int(20 * FS)) / FS
    f0, f1 = 50.0, 900.0
    x = chirp(t, f0=f0, t1=t[-1], f1=f1, method="linear")
    s = spectrogram(x, FS, segment_samples=512, overlap=0.75)
    instantaneous = f0 + (f1 - f0) * s.time_s / t[-1]
    peak = s.freq_hz[np.argmax(s.psd, axis=0)]
    # within one bin (5.9 Hz) everywhere; the sweep moves 21 Hz over one segment
    assert np.max(np.abs(peak - instantaneous)) <= s.df_hz
    # the power of a unit sine stays 1/2 in every segment
    assert np.allclose(np.sum(s.psd, axis=0) * s.df_hz, 0.5, rtol=0.01)


# ---------------------------------------------------------------------------------------------- waterfall

IMBALANCE_KG_M = 2.0e-6  # static imbalance U_s: F = U_s Ω² at 1N (eq. 10.1.2-6)


def _constant_speed_run(speed_rpm: float, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    omega = speed_rpm / RPM_PER_RAD_S
    t = np.arange(int(12 * FS)) / FS
    force = IMBALANCE_KG_M * omega**2
    fx = force * np.cos(omega * t + 0.2) + 1e-4 * rng.standard_normal(t.size)
    fy = force * np.sin(omega * t + 0.2) + 1e-4 * rng.standard_normal(t.size)
    structural = 5e-3 * np.sin(2 * np.pi * 333.0 * t)  # a speed-independent line
    return np.stack([fx + structural, fy])


def test_waterfall_from_constant_speed_runs() -> None:
    speeds_rpm = [3000.0, 1000.0, 5000.0, 2000.0, 4000.0]
    runs = [(s, _constant_speed_run(s, i)) for i, s in enumerate(speeds_rpm)]
    wf = waterfall_from_runs(runs, FS, speed_unit="rpm", segment_samples=8192, window="hanning", unit="N")
    assert np.allclose(wf.speed_rpm, sorted(speeds_rpm))
    assert np.allclose(wf.speed_rad_s, np.array(sorted(speeds_rpm)) * 2 * np.pi / 60)
    assert list(wf.source_index) == [1, 3, 0, 4, 2]
    assert wf.psd.shape == (2, 5, 4097)
    assert wf.method == "constant-speed runs" and wf.unit == "N" and wf.segment_samples == 8192
    # every row is psd_welch of its run with the same parameters
    for row, index in enumerate(wf.source_index):
        reference = psd_welch(runs[index][1], FS, segment_samples=8192)
        np.testing.assert_array_equal(wf.psd[:, row, :], reference.psd)
        assert wf.n_segments[row] == reference.n_segments
    # 1N at the speed frequency with amplitude ∝ Ω²
    for row, omega in enumerate(wf.speed_rad_s):
        spectrum = wf.psd[0, row]
        f_speed = wf.speed_hz[row]
        k = int(np.argmax(np.where(np.abs(wf.freq_hz - f_speed) < 2.0, spectrum, 0.0)))
        assert abs(wf.freq_hz[k] - f_speed) <= wf.df_hz
        rms = _line_rms(wf.freq_hz, spectrum, wf.df_hz, f_speed)
        assert rms / omega**2 == pytest.approx(IMBALANCE_KG_M / math.sqrt(2), rel=0.01)
        # the structural line stays at 333 Hz
        assert _line_rms(wf.freq_hz, spectrum, wf.df_hz, 333.0) == pytest.approx(
            5e-3 / math.sqrt(2), rel=0.01
        )
    nb = wf.narrowband_rms
    assert np.allclose(nb**2 / wf.df_hz, wf.psd)


def test_waterfall_rejects_bad_runs() -> None:
    run = np.zeros((2, 9000))
    with pytest.raises(ValueError, match="runs"):
        waterfall_from_runs([], FS, segment_samples=1024)
    with pytest.raises(ValueError, match="segment"):
        waterfall_from_runs([(1.0, run)], FS)
    with pytest.raises(ValueError, match=r"runs\[1\]"):
        waterfall_from_runs([(1.0, run), (2.0, run[:1])], FS, segment_samples=1024)
    with pytest.raises(ValueError, match=r"runs\[0\] speed"):
        waterfall_from_runs([(-1.0, run)], FS, segment_samples=1024)
    with pytest.raises(ValueError, match=r"runs\[1\].*segment_samples"):
        waterfall_from_runs([(1.0, run), (2.0, run[:, :500])], FS, segment_samples=1024)
    with pytest.raises(ValueError, match="speed_unit"):
        waterfall_from_runs([(1.0, run)], FS, segment_samples=1024, speed_unit="deg/s")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="fs"):
        waterfall_from_runs([(1.0, run)], 0.0, segment_samples=1024)


# ------------------------------------------------------------------------------------ run-up / coast-down


def _run_up(duration_s: float = 40.0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Speed 10 → 50 Hz linearly; a 2nd-order component of constant amplitude 0.3 and noise."""
    rng = np.random.default_rng(4)
    t = np.arange(int(duration_s * FS)) / FS
    omega = 2 * np.pi * (10.0 + 40.0 * t / t[-1])
    theta = 2 * np.pi * (10.0 * t + 20.0 * t**2 / t[-1])  # exact ∫Ω dt
    x = 0.3 * np.sin(2 * theta + 0.4) + 0.01 * rng.standard_normal(t.size)
    return t, omega, theta, x


def test_order_tracking_puts_the_second_order_at_order_two() -> None:
    t, omega, theta, x = _run_up()
    for kwargs in (
        {"speed_rad_s": omega},
        {"pulse_times_s": np.interp(np.arange(0, theta[-1], 2 * np.pi / 8), theta, t), "pulses_per_rev": 8},
    ):
        o = order_spectrum(x, FS, samples_per_rev=64, revs_per_segment=16, **kwargs)  # type: ignore[arg-type]
        assert o.d_order == pytest.approx(1 / 16)
        k = int(np.argmax(o.psd))
        assert o.order[k] == pytest.approx(2.0)
        rms = math.sqrt(float(np.sum(o.psd[k - 2 : k + 3])) * o.d_order)
        assert rms == pytest.approx(0.3 / math.sqrt(2), rel=0.005)
        # nearly all of the power of the record sits in the order-2 main lobe
        assert rms**2 / (np.sum(o.psd) * o.d_order) > 0.99
        assert o.speed_min_rad_s == pytest.approx(2 * np.pi * 10, rel=0.02)
        assert o.speed_max_rad_s == pytest.approx(2 * np.pi * 50, rel=0.02)
        assert o.n_revolutions == pytest.approx(theta[-1] / (2 * np.pi), abs=1.0)


def test_resample_to_angle_samples_the_angle_uniformly() -> None:
    t, omega, theta, x = _run_up(10.0)
    r = resample_to_angle(np.stack([x, np.sin(theta)]), FS, speed_rad_s=omega, samples_per_rev=32)
    assert np.allclose(np.diff(r.angle_rad), 2 * np.pi / 32)
    # the shaft really is at those angles at those times
    assert np.allclose(np.interp(r.time_s, t, theta), r.angle_rad, atol=1e-6)
    np.testing.assert_allclose(r.x[1], np.sin(r.angle_rad), atol=1e-4)
    assert (r.unit, r.fs_hz, r.pulses_per_rev, r.speed_source) == ("", FS, None, "speed channel")
    pulses = np.interp(np.arange(0, theta[-1], 2 * np.pi / 8), theta, t)
    tach = resample_to_angle(x, FS, pulse_times_s=pulses, pulses_per_rev=8, samples_per_rev=32, unit="N")
    assert (tach.unit, tach.fs_hz, tach.pulses_per_rev, tach.speed_source) == ("N", FS, 8, "tach pulses")


def test_speed_binned_waterfall_of_a_run_up() -> None:
    rng = np.random.default_rng(9)
    t = np.arange(int(40 * FS)) / FS
    omega = 2 * np.pi * (10.0 + 40.0 * t / t[-1])
    theta = 2 * np.pi * (10.0 * t + 20.0 * t**2 / t[-1])
    x = 0.2 * np.sin(theta) + 0.001 * rng.standard_normal(t.size)
    pulses = np.interp(np.arange(0, theta[-1], 2 * np.pi), theta, t)
    for kwargs in ({"speed_rad_s": omega}, {"pulse_times_s": pulses}):
        wf = speed_binned_waterfall(
            x, FS, speed_bin_width_rad_s=2 * np.pi * 5.0, segment_samples=2048, window="hanning", **kwargs
        )  # type: ignore[arg-type]
        assert wf.method == "speed-binned"
        assert np.all(np.diff(wf.speed_rad_s) > 0)
        assert (
            wf.n_segments.sum() + wf.n_segments_unused == spectrogram(x, FS, segment_samples=2048).time_s.size
        )
        for row in range(wf.speed_rad_s.size):
            # the 1N peak sits at the bin's mean speed
            f_speed = wf.speed_hz[row]
            k = int(np.argmax(wf.psd[row]))
            assert abs(wf.freq_hz[k] - f_speed) <= 1.5 * wf.df_hz
            # a 0.68 s segment sweeps ~0.7 Hz (< 1 bin): the band power of the line stays A²/2
            assert _line_rms(wf.freq_hz, wf.psd[row], wf.df_hz, f_speed, half_width=4) == pytest.approx(
                0.2 / math.sqrt(2), rel=0.02
            )
    explicit = speed_binned_waterfall(
        x,
        FS,
        speed_rad_s=omega,
        speed_bin_edges_rad_s=2 * np.pi * np.array([20.0, 30.0]),
        segment_samples=2048,
    )
    assert explicit.speed_rad_s.size == 1 and 20 < explicit.speed_hz[0] < 30
    assert explicit.n_segments_unused > 0


def test_order_lines() -> None:
    speeds = np.array([0.0, 100.0, 200.0, 300.0])
    bearing = bearing_frequencies(
        1.0, ball_diameter_m=7e-3, pitch_diameter_m=39e-3, contact_angle_rad=0.26, n_balls=14
    )
    lines = order_lines(speeds, {"1N": 1.0, "2N": 2.0, **bearing.orders()})
    assert lines.labels[:3] == ("1N", "2N", "FTF")
    assert lines.freq_hz.shape == (7, 4)
    np.testing.assert_allclose(lines.freq_hz[1], 2 * speeds / (2 * np.pi))
    np.testing.assert_allclose(lines.freq_hz[2], bearing.cage_hz * speeds / (2 * np.pi))
    assert np.allclose(lines.speed_rpm, speeds * 60 / (2 * np.pi))
    assert order_lines(speeds, [1, 2.5]).labels == ("1N", "2.5N")
    with pytest.raises(ValueError, match="orders"):
        order_lines(speeds, [])
    with pytest.raises(ValueError, match="speed_rad_s"):
        order_lines(-speeds - 1, [1.0])


def test_time_frequency_rejects_bad_inputs() -> None:
    _t, omega, _theta, x = _run_up(5.0)
    with pytest.raises(ValueError, match="segment"):
        spectrogram(x, FS)
    with pytest.raises(ValueError, match="segment_samples"):
        spectrogram(x, FS, segment_samples=10**6)
    with pytest.raises(ValueError, match="speed_rad_s"):
        order_spectrum(x, FS)
    with pytest.raises(ValueError, match="speed_rad_s"):
        order_spectrum(x, FS, speed_rad_s=omega, pulse_times_s=np.array([0.0, 1.0, 2.0]))
    with pytest.raises(ValueError, match="speed_rad_s"):
        order_spectrum(x, FS, speed_rad_s=omega - omega[100])
    with pytest.raises(ValueError, match="speed_rad_s"):
        order_spectrum(x, FS, speed_rad_s=omega[:-1])
    with pytest.raises(ValueError, match="pulse_times_s"):
        order_spectrum(x, FS, pulse_times_s=np.array([0.0, 2.0, 1.0]))
    with pytest.raises(ValueError, match="pulses_per_rev"):
        order_spectrum(x, FS, pulse_times_s=np.array([0.0, 1.0, 2.0]), pulses_per_rev=0)
    with pytest.raises(ValueError, match="samples_per_rev"):
        order_spectrum(x, FS, speed_rad_s=omega, samples_per_rev=2)
    with pytest.raises(ValueError, match="revs_per_segment"):
        order_spectrum(x, FS, speed_rad_s=omega, revs_per_segment=10_000)
    with pytest.raises(ValueError, match="speed_bin"):
        speed_binned_waterfall(x, FS, speed_rad_s=omega, segment_samples=1024)
    with pytest.raises(ValueError, match="speed_bin_width_rad_s"):
        speed_binned_waterfall(x, FS, speed_rad_s=omega, segment_samples=1024, speed_bin_width_rad_s=-1.0)
    with pytest.raises(ValueError, match="speed_bin_edges_rad_s"):
        speed_binned_waterfall(
            x, FS, speed_rad_s=omega, segment_samples=1024, speed_bin_edges_rad_s=np.array([5.0, 1.0])
        )
