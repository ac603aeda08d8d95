"""Unbiased line amplitudes, their uncertainty, the least-squares refinement and harmonic phases (issue #20).

Reference: a least-squares sine fit on the same samples (``scipy.optimize.curve_fit``), which is the
estimator bound (Cramér-Rao) for a sine in white noise. S/N below is the line's power over the noise in
the resolution bandwidth, ``P / (N·ENBW·Δf)`` — what ``prominence_db`` reads for a bin-centred line; the
line's band S/N ``P / (N·(2h+1)·Δf)`` is 5.2 dB (Hanning) / 4.7 dB (flattop) lower.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import curve_fit  # type: ignore[import-untyped]

from dmhub.science.lines import (
    extract_lines,
    harmonic_phases,
    line_variance_factors,
    refine_lines_lsq,
    wrap_phase,
)
from dmhub.science.spectra import psd_welch
from dmhub.science.windows import get_window

FS = 1000.0
M = 512
AMPLITUDE = 1.0
F0 = 100.3 * FS / M  # 0.3 bin off the grid: scalloping and leakage are part of the test
TRIALS = 50
SNRS_DB = (12, 15, 20, 25, 30, 40)


def _enbw(window: str) -> float:
    w = get_window(window, M)
    return float(M * np.sum(w**2) / np.sum(w) ** 2)


def _trials(window: str, n_segments: int, snr_db: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``TRIALS`` records of a sine of random phase in white noise at the given S/N (seeded)."""
    rng = np.random.default_rng(seed)
    n = (n_segments + 1) * M // 2  # 50 % overlap
    t = np.arange(n) / FS
    power = AMPLITUDE**2 / 2
    noise_psd = power / (10 ** (snr_db / 10) * _enbw(window) * FS / M)
    sigma = math.sqrt(noise_psd * FS / 2)
    phase = rng.uniform(0, 2 * np.pi, TRIALS)
    x = AMPLITUDE * np.sin(2 * np.pi * F0 * t[None, :] + phase[:, None]) + sigma * rng.standard_normal(
        (TRIALS, n)
    )
    return t, x


def _sine(t: np.ndarray, f: float, a: float, b: float, c: float) -> np.ndarray:
    return a * np.sin(2 * np.pi * f * t) + b * np.cos(2 * np.pi * f * t) + c


def _fine_seed(t: np.ndarray, row: np.ndarray, f_seed: float) -> float:
    """The peak of the zero-padded periodogram of the whole record within ±1 PSD bin of the seed: the
    least-squares cost has local minima 1/T apart, so curve_fit needs a seed closer than that."""
    nfft = 1 << (8 * row.size - 1).bit_length()
    spectrum = np.abs(np.fft.rfft(row, nfft))
    freq = np.fft.rfftfreq(nfft, t[1] - t[0])
    near = np.flatnonzero(np.abs(freq - f_seed) <= FS / M)
    return float(freq[near[np.argmax(spectrum[near])]])


def _curve_fit_amplitudes(t: np.ndarray, x: np.ndarray, seeds_hz: np.ndarray) -> np.ndarray:
    out = np.empty(x.shape[0])
    for i, (row, psd_seed) in enumerate(zip(x, seeds_hz, strict=True)):
        f_seed = _fine_seed(t, row, psd_seed)
        s, c = np.sin(2 * np.pi * f_seed * t), np.cos(2 * np.pi * f_seed * t)
        a0, b0 = 2 * np.mean(row * s), 2 * np.mean(row * c)
        popt, _ = curve_fit(_sine, t, row, p0=(f_seed, a0, b0, 0.0))
        out[i] = math.hypot(popt[1], popt[2])
    return out


def _strongest(extraction) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    lines = [max(table.lines, key=lambda line: line.rms) for table in extraction.tables]
    return (
        np.array([line.amplitude_0p for line in lines]),
        np.array([line.amplitude_0p_std for line in lines]),
        np.array([line.frequency_hz for line in lines]),
    )


CONFIGS = [("hanning", 64), ("flattop", 64), ("hanning", 16)]


@pytest.fixture(scope="module")
def runs() -> dict[tuple[str, int, int], dict[str, np.ndarray]]:
    out = {}
    for window, k in CONFIGS:
        for j, snr in enumerate(SNRS_DB):
            t, x = _trials(window, k, snr, seed=1000 * k + 10 * j + len(window))
            p = psd_welch(x, FS, segment_samples=M, window=window)  # type: ignore[arg-type]
            assert p.n_segments == k
            ex = extract_lines(p, prominence_db=6.0, f_min_hz=F0 - 3, f_max_hz=F0 + 3)
            gross = extract_lines(
                p, prominence_db=6.0, f_min_hz=F0 - 3, f_max_hz=F0 + 3, subtract_floor=False
            )
            amp, std, freq = _strongest(ex)
            out[window, k, snr] = {
                "psd": amp,
                "std": std,
                "gross": _strongest(gross)[0],
                "lsq": _curve_fit_amplitudes(t, x, freq),
                "band_snr": np.array([max(tb.lines, key=lambda line: line.rms).snr_db for tb in ex.tables]),
            }
    return out


@pytest.mark.parametrize(("window", "k"), CONFIGS)
def test_no_bias_beyond_1_percent_from_12_to_40_db(runs, window: str, k: int) -> None:  # type: ignore[no-untyped-def]
    for snr in SNRS_DB:
        r = runs[window, k, snr]
        # mean over 50 seeded trials, against the truth and against the least-squares fit on the same data
        assert abs(np.mean(r["psd"]) / AMPLITUDE - 1) <= 0.01, (window, k, snr)
        assert abs(np.mean(r["psd"] - r["lsq"])) / AMPLITUDE <= 0.01, (window, k, snr)
        # the least-squares fit itself is unbiased to the same level (it is the reference)
        assert abs(np.mean(r["lsq"]) / AMPLITUDE - 1) <= 0.01


@pytest.mark.parametrize(("window", "k"), [("hanning", 64), ("flattop", 64)])
def test_error_within_1_percent_from_25_db(runs, window: str, k: int) -> None:  # type: ignore[no-untyped-def]
    for snr in (25, 30, 40):
        r = runs[window, k, snr]
        rms_error = math.sqrt(np.mean((r["psd"] / AMPLITUDE - 1) ** 2))
        lsq_error = math.sqrt(np.mean((r["lsq"] / AMPLITUDE - 1) ** 2))
        assert rms_error <= 0.01, (window, snr, rms_error)
        # the band-power estimate costs sqrt(n·Σw⁴/(Σw²)² / K_cross) over the estimator bound (1.27 for
        # Hanning, 1.45 for flattop at 50 % overlap); 1.4 allows for the spread of two 50-trial RMS values
        # (±10 % each)
        f = line_variance_factors(
            window=window, segment_samples=M, nfft=M, step_samples=M // 2, n_segments=k, half_width_bins=1
        )
        inflation = math.sqrt((k + 1) * M // 2 * f.cross / f.k_cross)
        assert 1.0 < inflation < 2.0
        assert rms_error <= 1.4 * inflation * lsq_error, (window, snr, rms_error, lsq_error, inflation)
        assert math.sqrt(np.mean((r["psd"] - r["lsq"]) ** 2)) / AMPLITUDE <= 0.01


def test_without_floor_subtraction_the_amplitude_reads_high_as_predicted(runs) -> None:  # type: ignore[no-untyped-def]
    # DOMAIN §6: the gross band power holds P + N·B, so A reads sqrt(1 + 1/ρ) high, ρ the band S/N
    for snr in (12, 15, 20):
        r = runs["hanning", 64, snr]
        rho = 10 ** (snr / 10) * _enbw("hanning") / 5  # band S/N, 2h + 1 = 5 bins
        predicted = math.sqrt(1 + 1 / rho) - 1  # +10.2 % at 12 dB
        assert np.mean(r["gross"]) / AMPLITUDE - 1 == pytest.approx(predicted, abs=0.01)
        assert np.mean(r["band_snr"]) == pytest.approx(10 * math.log10(rho), abs=0.5)


@pytest.mark.parametrize(("window", "k"), CONFIGS)
def test_two_sigma_covers_the_truth_in_about_95_percent(runs, window: str, k: int) -> None:  # type: ignore[no-untyped-def]
    inside = np.concatenate(
        [
            np.abs(runs[window, k, snr]["psd"] - AMPLITUDE) <= 2 * runs[window, k, snr]["std"]
            for snr in SNRS_DB
        ]
    )
    # 300 trials: a binomial 95 % has σ = 1.3 %; [0.90, 0.99] is about ±4σ
    assert 0.90 <= float(np.mean(inside)) <= 0.99, (window, k, float(np.mean(inside)))
    # and the predicted σ agrees with the scatter of the 50 trials at each S/N (±25 %: 50 samples)
    for snr in SNRS_DB:
        r = runs[window, k, snr]
        assert np.std(r["psd"]) == pytest.approx(np.mean(r["std"]), rel=0.25), (window, k, snr)


def test_mean_floor_is_unbiased_and_the_median_reads_low_for_a_periodogram() -> None:
    rng = np.random.default_rng(5)
    x = rng.standard_normal((4, 16 * 4096))
    p = psd_welch(x, FS, segment_samples=4096, overlap=0.0, window="hanning", average="mean")
    single = psd_welch(x[:, :4096], FS, window="hanning")  # one periodogram: χ²₂ bins
    true_psd = 2 / FS
    mean_floor = extract_lines(single, prominence_db=20.0).floor_psd[:, 50:-50]
    median_floor = extract_lines(single, prominence_db=20.0, floor_estimator="median").floor_psd[:, 50:-50]
    assert np.mean(mean_floor) / true_psd == pytest.approx(1.0, abs=0.02)
    assert np.mean(median_floor) / true_psd == pytest.approx(math.log(2), abs=0.03)  # median of χ²₂/2
    assert np.mean(extract_lines(p, prominence_db=20.0).floor_psd[:, 50:-50]) / true_psd == pytest.approx(
        1.0, abs=0.01
    )


def test_variance_factors_closed_forms() -> None:
    rect = line_variance_factors(
        window="rectangular", segment_samples=M, nfft=M, step_samples=M, n_segments=8, half_width_bins=1
    )
    assert rect.cross == pytest.approx(1 / M, rel=1e-12)  # σ_P² = 2·N·P·fs/n: the least-squares bound
    assert rect.band == pytest.approx(3.0, rel=1e-9)  # uncorrelated bins
    assert rect.k_cross == rect.k_noise == 8
    hann = line_variance_factors(
        window="hanning", segment_samples=M, nfft=M, step_samples=M // 2, n_segments=8, half_width_bins=2
    )
    assert hann.cross * M == pytest.approx(35 / 18, rel=1e-2)  # Σw⁴/(Σw²)² = (35/128)/(3/8)²/M
    # 50 % overlap of Hanning: c(M/2) = Σ_{overlap} sin⁴cos⁴ / Σ sin⁸ = (3/256)/(35/128) = 3/70
    assert hann.k_cross == pytest.approx(8 / (1 + 2 * (7 / 8) * 3 / 70), rel=1e-2)


def test_lsq_refinement_matches_curve_fit_and_gives_phase() -> None:
    rng = np.random.default_rng(11)
    n = 33 * M
    t = np.arange(n) / FS
    parts = ((F0, 1.0, 0.7), (250.1, 0.3, -2.0))
    clean = sum(a * np.sin(2 * np.pi * f * t + ph) for f, a, ph in parts)
    sigma_a = []
    errors = []
    for trial in range(40):
        x = clean + 0.05 * rng.standard_normal(n)
        ex = extract_lines(psd_welch(x, FS, segment_samples=M, window="hanning"), prominence_db=10.0)
        lsq = refine_lines_lsq(x, FS, ex)
        assert lsq.method == "lsq"
        lines = lsq.table().lines
        assert len(lines) == 2
        for line, (f, a, ph) in zip(lines, parts, strict=True):
            errors.append((line.amplitude_0p - a) / line.amplitude_0p_std)
            assert line.phase_rad is not None and line.phase_std_rad is not None
            assert abs(wrap_phase(line.phase_rad - ph)) < 5 * line.phase_std_rad
            assert abs(line.frequency_hz - f) < 5 * line.frequency_std_hz
            sigma_a.append(line.amplitude_0p_std)
        if trial < 3:  # the same optimum as curve_fit on the same samples
            (a_ref,) = _curve_fit_amplitudes(
                t, x[None, :] - 0.3 * np.sin(2 * np.pi * 250.1 * t - 2.0), np.array([F0])
            )
            del a_ref  # the other line is subtracted only approximately; compare the joint fit instead
            popt, _ = curve_fit(
                lambda tt, f1, a1, b1, f2, a2, b2, c: _sine(tt, f1, a1, b1, c) + _sine(tt, f2, a2, b2, 0.0),
                t,
                x,
                p0=(lines[0].frequency_hz, 1, 0, lines[1].frequency_hz, 0.3, 0, 0),
            )
            assert lines[0].amplitude_0p == pytest.approx(math.hypot(popt[1], popt[2]), rel=1e-6)
            assert lines[1].amplitude_0p == pytest.approx(math.hypot(popt[4], popt[5]), rel=1e-6)
    # σ_A = sqrt(N/T) with N = 2σ²/fs: sqrt(2·0.05²/n)
    assert np.mean(sigma_a) == pytest.approx(math.sqrt(2 * 0.05**2 / n), rel=0.05)
    assert np.std(errors) == pytest.approx(1.0, abs=0.2)  # normalised errors have unit scatter


def _harmonics(t: np.ndarray, f1: float, table: tuple[tuple[float, float], ...]) -> np.ndarray:
    return sum(a * np.sin(2 * np.pi * h * f1 * t + ph) for h, (a, ph) in enumerate(table, start=1))  # type: ignore[return-value]


HARMONICS = ((1.0, 0.4), (0.5, 1.2), (0.2, -2.5), (0.1, 3.0))


def test_harmonic_phases_relative_to_the_1n_line_do_not_depend_on_the_start() -> None:
    rng = np.random.default_rng(21)
    f1 = 12.5
    n = 16384
    expected = wrap_phase([ph - h * HARMONICS[0][1] for h, (_, ph) in enumerate(HARMONICS, start=1)])
    for start_s in (0.0, 0.0137, 1.234):
        t = start_s + np.arange(n) / FS
        x = _harmonics(t, f1, HARMONICS) + 0.02 * rng.standard_normal(n)
        hp = harmonic_phases(x, FS, fundamental_hz=12.48, n_harmonics=4)
        assert hp.reference == "1N" and hp.reference_time_s is None
        assert hp.fundamental_hz == pytest.approx(f1, rel=1e-5)
        np.testing.assert_allclose(
            hp.amplitude_0p, [a for a, _ in HARMONICS], atol=5 * hp.amplitude_0p_std.max()
        )
        err = wrap_phase(hp.relative_phase_rad - expected)
        assert np.all(np.abs(err) <= 4 * hp.relative_phase_std_rad + 1e-12)
        assert hp.relative_phase_rad[0] == 0.0


def test_harmonic_phases_relative_to_a_tach_pulse() -> None:
    rng = np.random.default_rng(22)
    f1 = 20.0
    n = 20000
    t = np.arange(n) / FS
    pulse0 = 0.0173  # the once-per-rev mark: the phases are stated with t = 0 at this pulse
    x = _harmonics(t - pulse0, f1, HARMONICS) + 0.02 * rng.standard_normal(n)
    pulses = pulse0 + np.arange(0, 19) / f1
    hp = harmonic_phases(x[None, :], FS, fundamental_hz=19.0, n_harmonics=4, pulse_times_s=pulses)
    assert hp.reference == "tach" and hp.reference_time_s == pytest.approx(pulse0)
    assert hp.fundamental_hz == pytest.approx(f1, rel=1e-12)
    err = wrap_phase(hp.relative_phase_rad[0] - np.array([ph for _, ph in HARMONICS]))
    assert np.all(np.abs(err) <= 4 * hp.relative_phase_std_rad[0])
    # two pulses per revolution give the same speed and reference
    hp2 = harmonic_phases(
        x,
        FS,
        fundamental_hz=19.0,
        n_harmonics=4,
        pulse_times_s=pulse0 + np.arange(37) / (2 * f1),
        pulses_per_rev=2,
    )
    np.testing.assert_allclose(hp2.relative_phase_rad, hp.relative_phase_rad[0], atol=1e-9)


def test_harmonic_phases_reject_bad_inputs() -> None:
    x = np.zeros(1000)
    with pytest.raises(ValueError, match="Nyquist"):
        harmonic_phases(x, FS, fundamental_hz=200.0, n_harmonics=3)
    with pytest.raises(ValueError, match="pulse_times_s"):
        harmonic_phases(x, FS, fundamental_hz=10.0, n_harmonics=3, pulse_times_s=[0.1])
    with pytest.raises(ValueError, match="n_harmonics"):
        harmonic_phases(x, FS, fundamental_hz=10.0, n_harmonics=0)
