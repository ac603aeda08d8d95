"""Tests of dmhub.science.spectra against the manual's program (App. VI.2), scipy and physics."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import scipy.signal as sp_signal
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.design import accuracy_from_segments, accuracy_from_smoothing
from dmhub.science.spectra import (
    PsdResult,
    amplitude_from_psd,
    amplitude_spectrum,
    band_power,
    band_rms,
    coherence,
    csd_welch,
    cumulative_rms,
    energy_spectrum,
    median_bias,
    narrowband_rms,
    octave_band_edges,
    octave_band_power,
    phase_spectrum,
    psd_welch,
    smooth_psd,
    transfer_function_h1,
)
from dmhub.science.windows import WINDOW_NAMES, get_window, window_properties

# --------------------------------------------------------------------------------------------------
# The manual's MATLAB program (App. VI.2), transcribed line by line.
#
# OCR notes: the seed prints "(fft_sig(1, 1)*dt)2/t_ave" where the "^" of "^2" was lost, and a page
# break moved one "end" so that it appears to close the k-loop before the j-loop; the j-loop and the
# accumulation "Psd_ave = Psd_ave + Psd_oneside" belong inside the k-loop (otherwise only the last
# segment's interior bins would be kept, and the final "end" would be unmatched).
# MATLAB semantics kept: 1-based inclusive indexing, fix() truncation toward zero, fft(x', Nfft)
# zero-pads (or truncates) to Nfft, and indices must be integers (a non-integer n_begin is an error).
# --------------------------------------------------------------------------------------------------


def matlab_fix(value: float) -> int:
    return int(np.fix(value))


def matlab_index(value: float) -> int:
    """MATLAB refuses non-integer subscripts; so do we."""
    if value != math.floor(value) or value < 1:
        raise IndexError(f"Index must be a positive integer, got {value!r}")
    return int(value)


def psd_average(
    signal: np.ndarray, dt: float, t_ave: float, Nfft: int, overlap: float, win: np.ndarray
) -> np.ndarray:
    # function [Psd_ave] = psd_average(signal, dt, t_ave, Nfft, overlap, win)
    signal = np.asarray(signal, dtype=float).reshape(-1, 1)  # MATLAB column vector
    win = np.asarray(win, dtype=float).reshape(-1, 1)
    # n_sig = length(signal) ;
    n_sig = signal.shape[0]
    # n=fix(t_ave/dt) ;
    n = matlab_fix(t_ave / dt)
    # n_average = fix((n_sig-overlap*n)/(1-overlap)/n) ;
    n_average = matlab_fix((n_sig - overlap * n) / (1 - overlap) / n)
    # Psd_oneside=zeros(1, Nfft/2+1) ;  Psd_ave=zeros(1, Nfft/2+1) ;
    Psd_oneside = np.zeros((1, Nfft // 2 + 1))
    Psd_ave = np.zeros((1, Nfft // 2 + 1))
    # for k = 1:n_average
    for k in range(1, n_average + 1):
        # n_begin = (k-1)*(1-overlap)*n+1 ;
        n_begin = matlab_index((k - 1) * (1 - overlap) * n + 1)
        # x = signal(n_begin:(n_begin+n-1), 1) ;
        x = signal[n_begin - 1 : (n_begin + n - 1), 0:1]
        # x = x.*win ;
        x = x * win
        # fft_sig = abs(fft(x', Nfft)) ;
        fft_sig = np.abs(np.fft.fft(x.T, Nfft, axis=1))
        # Psd_oneside(1, 1)=(fft_sig(1, 1)*dt)^2/t_ave ;
        Psd_oneside[0, 0] = (fft_sig[0, 0] * dt) ** 2 / t_ave
        # Psd_oneside(1, Nfft/2+1)=(fft_sig(1, Nfft/2+1)*dt)^2/t_ave ;
        Psd_oneside[0, Nfft // 2] = (fft_sig[0, Nfft // 2] * dt) ** 2 / t_ave
        # for j=2:Nfft/2
        for j in range(2, Nfft // 2 + 1):
            # Psd_oneside(1, j)=2*(fft_sig(1, j)*dt)^2/t_ave;
            Psd_oneside[0, j - 1] = 2 * (fft_sig[0, j - 1] * dt) ** 2 / t_ave
        # end
        # Psd_ave = Psd_ave + Psd_oneside ;
        Psd_ave = Psd_ave + Psd_oneside
    # end
    # Psd_ave=Psd_ave/n_average;
    Psd_ave = Psd_ave / n_average
    # Power_win=0;
    Power_win = 0.0
    # for i=1:Nfft
    for i in range(1, Nfft + 1):
        # Power_win=Power_win+win(i)^2;   (win(i) beyond length(win) is an error in MATLAB)
        if i > win.shape[0]:
            raise IndexError(f"Index exceeds the number of array elements ({win.shape[0]})")
        Power_win = Power_win + win[i - 1, 0] ** 2
    # end
    # Psd_ave=Psd_ave/(Power_win/Nfft);
    Psd_ave = Psd_ave / (Power_win / Nfft)
    return Psd_ave[0]


def rms_average(Psd_ave: np.ndarray, Fs: float, Nfft: int) -> np.ndarray:
    # df=Fs/Nfft;  RMS_ave=sqrt(Psd_ave*df);
    df = Fs / Nfft
    return np.sqrt(Psd_ave * df)


def scipy_welch(x, fs, n, noverlap, nfft, window, periodic=False, average="mean"):
    w = get_window(window, n, periodic=periodic)
    return sp_signal.welch(
        x,
        fs,
        window=w,
        nperseg=n,
        noverlap=noverlap,
        nfft=nfft,
        detrend=False,
        scaling="density",
        average=average,
        axis=-1,
    )


# --------------------------------------------------------------------------------------------------
# Equality with the manual's program and with scipy
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("n_sig", "n", "overlap", "window", "dt"),
    [
        (5000, 512, 0.5, "hanning", 1 / 1024),
        (4097, 256, 0.0, "rectangular", 1e-3),
        (3333, 200, 0.25, "hamming", 1 / 3000),
        (6000, 1000, 0.75, "blackman-harris", 1 / 8000),
        (2048, 2048, 0.5, "flattop", 1 / 200),
        (2500, 128, 0.875, "hanning", 1 / 250),
    ],
)
def test_psd_equals_manual_program(n_sig: int, n: int, overlap: float, window: str, dt: float) -> None:
    rng = np.random.default_rng(1234)
    signal = rng.standard_normal(n_sig) * 3.0 + np.sin(2 * np.pi * 37.3 * dt * np.arange(n_sig))
    win = get_window(window, n)
    t_ave = n * dt
    reference = psd_average(signal, dt, t_ave, n, overlap, win)
    result = psd_welch(signal, 1 / dt, segment_samples=n, overlap=overlap, window=window)
    np.testing.assert_allclose(result.psd, reference, rtol=1e-10, atol=0)
    assert result.n_segments == matlab_fix((n_sig - overlap * n) / (1 - overlap) / n)
    # same through segment_s (the manual's t_ave; fix(t_ave/dt) is exact for these dt)
    by_time = psd_welch(signal, 1 / dt, segment_s=t_ave, overlap=overlap, window=window)
    assert by_time.segment_samples == n
    np.testing.assert_allclose(by_time.psd, reference, rtol=1e-10, atol=0)
    # rms_average of App. VI.2
    np.testing.assert_allclose(narrowband_rms(result).rms, rms_average(reference, 1 / dt, n), rtol=1e-10)


def test_manual_program_channels_match_two_dimensional_input() -> None:
    rng = np.random.default_rng(7)
    x = rng.standard_normal((3, 4000))
    win = get_window("hanning", 400)
    result = psd_welch(x, 2000.0, segment_samples=400, overlap=0.5)
    for channel in range(3):
        reference = psd_average(x[channel], 1 / 2000.0, 400 / 2000.0, 400, 0.5, win)
        np.testing.assert_allclose(result.psd[channel], reference, rtol=1e-10)


def test_manual_program_cannot_zero_pad() -> None:
    """Documented deviation: the manual's program indexes win(i) up to Nfft, so Nfft > n fails there;
    psd_welch zero-pads with the Parseval-consistent scaling of scipy instead."""
    win = get_window("hanning", 64)
    with pytest.raises(IndexError):
        psd_average(np.ones(256), 1e-3, 64e-3, 128, 0.5, win)


def test_manual_program_breaks_on_inexact_overlap_step() -> None:
    """(1 - 0.9)·100 = 9.999999999999998 in binary floating point, so the manual's 1-based start index
    is not an integer and MATLAB stops; psd_welch takes ⌊0.9·100⌋ = 90 overlapping samples (step 10)."""
    x = np.random.default_rng(2).standard_normal(2500)
    with pytest.raises(IndexError):
        psd_average(x, 1 / 250, 100 / 250, 100, 0.9, get_window("hanning", 100))
    result = psd_welch(x, 250.0, segment_samples=100, overlap=0.9)
    assert result.overlap_samples == 90
    _, reference = scipy_welch(x, 250.0, 100, 90, 100, "hanning")
    np.testing.assert_allclose(result.psd, reference, rtol=1e-12)


@st.composite
def welch_cases(draw: st.DrawFn) -> dict[str, object]:
    n_sig = draw(st.integers(min_value=8, max_value=3000))
    n = draw(st.integers(min_value=4, max_value=n_sig))
    noverlap = draw(st.integers(min_value=0, max_value=n - 1))
    extra = draw(st.sampled_from([0, 0, 1, 7, n]))
    channels = draw(st.sampled_from([(), (1,), (3,), (2, 2)]))
    return {
        "n_sig": n_sig,
        "n": n,
        "noverlap": noverlap,
        "nfft": n + extra,
        "fs": draw(st.floats(min_value=0.5, max_value=1e5, allow_nan=False)),
        "window": draw(st.sampled_from(WINDOW_NAMES)),
        "periodic": draw(st.booleans()),
        "average": draw(st.sampled_from(["mean", "median", "max-hold"])),
        # segment length given in samples, or in seconds as the manual's t_ave (n = fix(t_ave·fs));
        # a fraction of a sample beyond n/fs is truncated away
        "segment_by": draw(st.sampled_from(["samples", "seconds"])),
        "extra_fraction": draw(st.sampled_from([0.0, 0.0, 0.25, 0.5, 0.99])),
        "channels": channels,
        "seed": draw(st.integers(min_value=0, max_value=2**32 - 1)),
    }


def scipy_reference(x, fs, n, noverlap, nfft, window, periodic, average):  # type: ignore[no-untyped-def]
    """``scipy.signal.welch`` for mean / median; for max-hold the per-bin maximum of the segment
    periodograms of ``scipy.signal.spectrogram`` (same window, grid and density scaling)."""
    if average != "max-hold":
        return scipy_welch(x, fs, n, noverlap, nfft, window, periodic, average)
    freq, _, every = sp_signal.spectrogram(
        x,
        fs,
        window=get_window(window, n, periodic=periodic),
        nperseg=n,
        noverlap=noverlap,
        nfft=nfft,
        detrend=False,
        scaling="density",
        mode="psd",
        axis=-1,
    )
    return freq, every.max(axis=-1)


@settings(max_examples=50, deadline=None)
@given(welch_cases())
def test_psd_equals_scipy_welch(case: dict) -> None:
    rng = np.random.default_rng(case["seed"])
    x = rng.standard_normal((*case["channels"], case["n_sig"])) + 0.5
    n, noverlap, fs = case["n"], case["noverlap"], case["fs"]
    overlap = noverlap / n  # maps back to exactly `noverlap` samples
    by_samples = case["segment_by"] == "samples"
    result = psd_welch(
        x,
        fs,
        segment_samples=n if by_samples else None,
        segment_s=None if by_samples else (n + case["extra_fraction"]) / fs,
        overlap=overlap,
        nfft=case["nfft"],
        window=case["window"],
        periodic=case["periodic"],
        average=case["average"],
    )
    freq, reference = scipy_reference(
        x, fs, n, noverlap, case["nfft"], case["window"], case["periodic"], case["average"]
    )
    assert result.segment_samples == n
    assert result.overlap_samples == noverlap
    assert result.n_segments == (case["n_sig"] - noverlap) // (n - noverlap)
    assert result.psd.shape == reference.shape
    np.testing.assert_allclose(result.freq_hz, freq, rtol=1e-15, atol=0)
    # rtol 1e-12 per bin, plus an absolute floor of 1e-16 of the channel's largest bin for the bins
    # that are rounding-limited: the FFT's error is relative to its largest coefficient (here the DC
    # bin, which holds the +0.5 mean), |ΔX_k| ~ ε|X|_max, so a bin far below the peak has
    # ΔP_k/P_k ~ 2ε·sqrt(P_max/P_k), above 1e-12 once P_k < ~1e-7·P_max (a single periodogram value
    # is exponentially distributed, so such bins occur). Measured over 3000 random cases of this
    # strategy (mean, median, max-hold): one bin exceeded rtol 1e-12 — rel 2.6e-12, the Nyquist bin of
    # a rectangular n = 1030 median at 8.7e-8 of the peak, absolute error 2.3e-19 of the peak.
    floor = 1e-16 * reference.max(axis=-1, keepdims=True)
    excess = np.abs(result.psd - reference) - (1e-12 * np.abs(reference) + floor)
    assert np.all(excess <= 0), float(np.max(excess))
    assert result.df_hz == pytest.approx(fs / case["nfft"], rel=1e-15)


def test_non_integer_overlap_is_floored() -> None:
    rng = np.random.default_rng(3)
    x = rng.standard_normal(1000)
    result = psd_welch(x, 10.0, segment_samples=101, overlap=0.5)
    assert result.overlap_samples == 50  # ⌊50.5⌋
    _, reference = scipy_welch(x, 10.0, 101, 50, 101, "hanning")
    np.testing.assert_allclose(result.psd, reference, rtol=1e-12)
    # 0.7 s at 8 kHz: MATLAB's fix(0.7/(1/8000)) = 5599 (float rounding); we take 5600
    assert psd_welch(np.zeros(8000), 8000.0, segment_s=0.7).segment_samples == 5600
    assert matlab_fix(0.7 / (1 / 8000)) == 5599


def test_default_segment_is_the_whole_record() -> None:
    rng = np.random.default_rng(5)
    x = rng.standard_normal(999)
    result = psd_welch(x, 50.0, window="rectangular")
    freq, reference = sp_signal.periodogram(x, 50.0, window="boxcar", detrend=False)
    assert result.n_segments == 1 and result.segment_samples == 999
    np.testing.assert_allclose(result.freq_hz, freq)
    np.testing.assert_allclose(result.psd, reference, rtol=1e-12)


def test_max_hold_is_the_segment_maximum() -> None:
    rng = np.random.default_rng(11)
    x = rng.standard_normal((2, 6000))
    w = get_window("hanning", 512)
    result = psd_welch(x, 1000.0, segment_samples=512, overlap=0.5, nfft=600, average="max-hold")
    _, _, every = sp_signal.spectrogram(
        x, 1000.0, window=w, nperseg=512, noverlap=256, nfft=600, detrend=False, scaling="density", mode="psd"
    )
    assert every.shape[-1] == result.n_segments
    np.testing.assert_allclose(result.psd, every.max(axis=-1), rtol=1e-12)
    mean = psd_welch(x, 1000.0, segment_samples=512, overlap=0.5, nfft=600)
    assert np.all(result.psd >= mean.psd)


@pytest.mark.parametrize(
    ("n", "expected"), [(1, 1.0), (2, 1.0), (3, 1 + 1 / 3 - 1 / 2), (5, 1 + 1 / 3 - 1 / 2 + 1 / 5 - 1 / 4)]
)
def test_median_bias_closed_form(n: int, expected: float) -> None:
    assert median_bias(n) == pytest.approx(expected, rel=1e-15)


def test_median_bias_tends_to_ln2() -> None:
    assert median_bias(100001) == pytest.approx(math.log(2), rel=1e-4)


def test_median_average_matches_scipy_and_resists_an_outlier() -> None:
    rng = np.random.default_rng(13)
    x = rng.standard_normal(64 * 256)
    x[5000:5040] += 300.0  # a transient hitting one or two segments
    med = psd_welch(x, 256.0, segment_samples=256, overlap=0.0, average="median")
    _, reference = scipy_welch(x, 256.0, 256, 0, 256, "hanning", average="median")
    np.testing.assert_allclose(med.psd, reference, rtol=1e-12)
    mean = psd_welch(x, 256.0, segment_samples=256, overlap=0.0)
    expected = 2.0 / 256.0  # white noise of unit variance
    interior = slice(1, -1)
    assert np.median(mean.psd[interior]) > 5 * expected  # the mean is dominated by the transient
    assert np.mean(med.psd[interior]) == pytest.approx(expected, rel=0.1)


# --------------------------------------------------------------------------------------------------
# Physical invariants
# --------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("nfft_factor", [1, 2, 3])
def test_parseval_rectangular_whole_record(nfft_factor: int) -> None:
    """∫PSD df = (1/N) Σ (x - x̄)² (the population variance of the record) for a mean-removed record."""
    rng = np.random.default_rng(17)
    x = rng.standard_normal(4321) * 2.5 + 7.0
    x = x - x.mean()
    variance = float(np.mean(x**2))
    result = psd_welch(x, 123.0, window="rectangular", nfft=4321 * nfft_factor)
    assert float(np.sum(result.psd) * result.df_hz) == pytest.approx(variance, rel=1e-10)
    assert band_power(result, 0.0, 123.0 / 2).value == pytest.approx(variance, rel=1e-10)
    assert cumulative_rms(result).rms[-1] == pytest.approx(math.sqrt(variance), rel=1e-10)


def test_parseval_with_the_mean_in_the_dc_bin() -> None:
    """Without zero padding the DC bin holds exactly x̄²; the other bins hold the variance."""
    rng = np.random.default_rng(19)
    x = rng.standard_normal(2000) + 3.0
    result = psd_welch(x, 10.0, window="rectangular")
    assert result.psd[0] * result.df_hz == pytest.approx(x.mean() ** 2, rel=1e-10)
    assert np.sum(result.psd[1:]) * result.df_hz == pytest.approx(x.var(), rel=1e-10)


def _sine(amplitude: float, freq: float, fs: float, n: int, phase: float = 0.3) -> np.ndarray:
    return amplitude * np.sin(2 * np.pi * freq * np.arange(n) / fs + phase)


@pytest.mark.parametrize("freq", [123.4567, 77.77, 200.125])
def test_sine_band_power_is_half_amplitude_squared(freq: float) -> None:
    amplitude, fs, n = 3.7, 1000.0, 4096
    x = _sine(amplitude, freq, fs, 20 * n)
    result = psd_welch(x, fs, segment_samples=n, overlap=0.5, window="hanning")
    df = result.df_hz
    power = band_power(result, freq - 6 * df, freq + 6 * df).value
    assert power == pytest.approx(amplitude**2 / 2, rel=5e-3)
    assert band_rms(result, freq - 6 * df, freq + 6 * df).value == pytest.approx(
        amplitude / math.sqrt(2), rel=2.5e-3
    )


def test_narrowband_rms_under_reads_a_line_by_sqrt_enbw() -> None:
    amplitude, fs, n = 2.0, 1024.0, 1024
    x = _sine(amplitude, 100.0, fs, 16 * n)  # exactly on bin 100
    result = psd_welch(x, fs, segment_samples=n, overlap=0.5, window="hanning")
    enbw = window_properties("hanning", n).enbw_bins
    peak = narrowband_rms(result).rms.max()
    assert peak == pytest.approx(amplitude / math.sqrt(2) / math.sqrt(enbw), rel=1e-6)


def _flattop_scallop(offset_bins: float, n: int, periodic: bool) -> float:
    """The window's own amplitude response ``|W(ν)| / W(0) - 1`` at ``ν = offset_bins`` bins (DTFT)."""
    w = get_window("flattop", n, periodic=periodic)
    return float(abs(np.exp(-2j * np.pi * offset_bins * np.arange(n) / n) @ w) / w.sum() - 1)


#: 41 offsets from a bin centre to the half-bin point: by symmetry every position of a sine
#: relative to the bin grid (for Nfft = 2n they span a whole bin of the padded grid).
FLATTOP_OFFSETS = np.linspace(0.0, 0.5, 41)


@pytest.mark.parametrize("periodic", [False, True])
@pytest.mark.parametrize("base_bin", [12, 300, 777])
def test_flattop_amplitude_reads_the_sine_amplitude(base_bin: int, periodic: bool) -> None:
    """Flattop (MATLAB coefficients, coherent gain Σw) amplitude of a sine at every offset 0 … 0.5 bin.

    The error of the peak bin is the window's own scalloping ``|W(δ)|/W(0) - 1`` at the distance ``δ``
    of the nearest bin (the neighbour at ``1 - δ`` reads lower: -3.4 % at δ = 0); it runs from +0.0269 %
    (at δ = 0.274 bin) down to -0.1125 % at δ = 0.5 (-0.00978 dB; the large-n and periodic value,
    -0.11251 %; the symmetric window's N - 1 denominator widens the main lobe slightly and gives
    -0.1120 % at n = 2048, -0.1087 % at n = 256). So:

    * ``Nfft = 2n`` (the recommended setting for line amplitudes): no sine is more than 0.25 bin of
      ``fs/n`` from a bin, and the error stays in [0, +0.027 %] — within the issue's 0.1 % everywhere;
    * ``Nfft = n``: 0.1 % is impossible for these coefficients beyond δ = 0.4918 bin; the true worst
      case, -0.1125 % at δ = 0.5, is asserted as the bound and equals the window's DTFT there.
    """
    amplitude, fs, n = 1.75, 2048.0, 2048
    freq = (base_bin + FLATTOP_OFFSETS) * fs / n
    t = np.arange(8 * n) / fs
    x = amplitude * np.sin(2 * np.pi * freq[:, np.newaxis] * t + 1.1)  # one channel per offset
    padded = amplitude_spectrum(x, fs, segment_samples=n, nfft=2 * n, window="flattop", periodic=periodic)
    error = padded.amplitude.max(axis=-1) / amplitude - 1
    assert np.all(np.abs(error) <= 1e-3)
    assert error.max() <= 2.71e-4 and error.min() >= -1e-5
    plain = amplitude_spectrum(x, fs, segment_samples=n, window="flattop", periodic=periodic)
    assert plain.correction == "coherent-gain"
    error = plain.amplitude.max(axis=-1) / amplitude - 1
    scallop = np.array([_flattop_scallop(d, n, periodic) for d in FLATTOP_OFFSETS])
    # the measured error is the window's scalloping, plus leakage from the negative frequency (1.2e-6
    # at bin 12, < 1e-7 at bin 300)
    np.testing.assert_allclose(error, scallop, rtol=0, atol=2e-6)
    worst = -1.1251e-3 if periodic else -1.1203e-3
    assert error.min() == pytest.approx(worst, abs=1.5e-6)
    assert FLATTOP_OFFSETS[np.argmin(error)] == 0.5
    assert np.all(error >= -1.126e-3) and np.all(error <= 2.71e-4)
    assert np.all(np.abs(error[FLATTOP_OFFSETS <= 0.49]) <= 1e-3)


def test_amplitude_of_dc_is_the_mean() -> None:
    result = amplitude_spectrum(np.full(1000, 4.5), 100.0, window="hanning")
    assert result.amplitude[0] == pytest.approx(4.5, rel=1e-12)


def test_amplitude_from_psd_equals_the_direct_coherent_gain_formula() -> None:
    rng = np.random.default_rng(27)
    x = rng.standard_normal(5000)
    result = amplitude_spectrum(x, 100.0, segment_samples=1000, overlap=0.0, window="hamming", unit="N")
    assert result.grid.n_samples == 5000 and result.grid.n_segments == 5 and result.unit == "N"
    w = get_window("hamming", 1000)
    spectra = np.fft.rfft(x.reshape(5, 1000) * w, axis=-1)
    expected = 2 * np.sqrt(np.mean(np.abs(spectra) ** 2, axis=0)) / w.sum()  # 2·sqrt⟨|X|²⟩/Σw
    expected[[0, -1]] /= 2
    np.testing.assert_allclose(result.amplitude, expected, rtol=1e-12)
    again = amplitude_from_psd(psd_welch(x, 100.0, segment_samples=1000, overlap=0.0, window="hamming"))
    np.testing.assert_allclose(again.amplitude, result.amplitude, rtol=1e-15)


def test_white_noise_level_within_the_welch_bound() -> None:
    """PSD of white noise of variance σ² is 2σ²/fs; each bin scatters by σ/m from Welch's formula."""
    sigma, fs, n, n_sig = 2.0, 500.0, 1024, 2**16
    rng = np.random.default_rng(23)
    x = rng.normal(0.0, sigma, n_sig)
    result = psd_welch(x, fs, segment_samples=n, overlap=0.5, window="hanning")
    expected = 2 * sigma**2 / fs
    ratio = result.psd[1:-1] / expected
    relative_sd = accuracy_from_segments(result.n_segments, segment_samples=n, overlap=0.5, window="hanning")
    assert result.n_segments == 127
    # adjacent Hanning bins are correlated (ρ² = 4/9, 1/36): at most half the bins are independent
    bound = 5 * relative_sd * math.sqrt(2 / ratio.size)
    assert abs(ratio.mean() - 1) < bound
    assert ratio.std() == pytest.approx(relative_sd, rel=0.2)
    assert np.all(np.abs(ratio - 1) < 6 * relative_sd)


def test_energy_spectrum_is_psd_times_segment_duration() -> None:
    rng = np.random.default_rng(29)
    x = rng.standard_normal(800)
    fs = 200.0
    energy = energy_spectrum(x, fs, window="rectangular")
    dt = 1 / fs
    fft = np.fft.rfft(x)
    expected = 2 * (dt * np.abs(fft)) ** 2  # one-sided |X(f)|², X = Δt·FFT, rectangular window
    expected[0] /= 2
    expected[-1] /= 2
    np.testing.assert_allclose(energy.energy, expected, rtol=1e-12)
    psd = psd_welch(x, fs, segment_samples=200, window="hanning")
    energy = energy_spectrum(x, fs, segment_samples=200, window="hanning")
    np.testing.assert_allclose(energy.energy, psd.psd * 1.0, rtol=1e-14)


# --------------------------------------------------------------------------------------------------
# Band power, octave bands, cumulative RMS, smoothing
# --------------------------------------------------------------------------------------------------


def _handmade_psd(values: list[float], df: float = 1.0) -> PsdResult:
    psd = np.asarray(values, dtype=float)
    nfft = 2 * (len(values) - 1)
    return PsdResult(
        freq_hz=np.arange(len(values)) * df,
        psd=psd,
        df_hz=df,
        fs_hz=nfft * df,
        window="rectangular",
        periodic=False,
        segment_samples=nfft,
        nfft=nfft,
        overlap=0.0,
        n_segments=1,
        average="mean",
        unit="N",
    )


def test_band_power_bins_by_hand() -> None:
    psd = _handmade_psd([1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0], df=0.5)  # f = 0 … 4 Hz
    # cells: bin k covers [0.5k - 0.25, 0.5k + 0.25]; DC [0, 0.25], Nyquist [3.75, 4]
    # [0.6, 1.75]: bin 1 (0.25..0.75) 0.3 of it, bins 2, 3 full, bin 4 (1.75..2.25) none
    assert band_power(psd, 0.6, 1.75).value == pytest.approx(0.5 * (0.3 * 2 + 4 + 8), rel=1e-14)
    assert band_power(psd, 0.6, 1.75, edges="whole").value == pytest.approx(0.5 * (4 + 8), rel=1e-14)
    assert band_power(psd, 0.5, 2.0, edges="whole").value == pytest.approx(0.5 * (2 + 4 + 8 + 16), rel=1e-14)
    # the DC and Nyquist bins carry their full PSD·Δf over a half-width cell
    assert band_power(psd, 0.0, 0.125).value == pytest.approx(0.5 * 1.0 * 0.5, rel=1e-14)
    assert band_power(psd, 0.0, 4.0).value == pytest.approx(0.5 * sum(psd.psd), rel=1e-14)
    assert band_rms(psd, 0.0, 4.0).value == pytest.approx(math.sqrt(0.5 * sum(psd.psd)), rel=1e-14)
    # the result records the band, the bins and weights used, Δf and the unit
    band = band_power(psd, 0.6, 1.75)
    assert (band.quantity, band.unit, band.value_unit, band.edges) == ("power", "N", "N^2", "fractional")
    assert (band.f1_hz, band.f2_hz, band.df_hz) == (0.6, 1.75, 0.5)
    np.testing.assert_array_equal(band.bins, [1, 2, 3])
    np.testing.assert_allclose(band.weights, [0.3, 1.0, 1.0], rtol=1e-14)
    assert band.value == pytest.approx(band.df_hz * float(band.weights @ psd.psd[band.bins]), rel=1e-15)
    whole = band_rms(psd, 0.6, 1.75, edges="whole")
    assert (whole.quantity, whole.value_unit, whole.edges) == ("rms", "N rms", "whole")
    np.testing.assert_array_equal(whole.bins, [2, 3])


def test_band_power_is_additive_and_continuous() -> None:
    rng = np.random.default_rng(31)
    result = psd_welch(rng.standard_normal((2, 4096)), 100.0, segment_samples=256)
    edges = np.sort(rng.uniform(0, 50, 9))
    edges = np.concatenate([[0.0], edges, [50.0]])
    parts = sum(band_power(result, a, b).value for a, b in itertools.pairwise(edges))
    np.testing.assert_allclose(parts, result.psd.sum(axis=-1) * result.df_hz, rtol=1e-12)
    a = band_power(result, 10.0, 20.0).value
    b = band_power(result, 10.0 + 1e-9, 20.0).value
    np.testing.assert_allclose(a, b, rtol=1e-7)
    assert isinstance(band_power(psd_welch(np.ones(16) + np.arange(16), 1.0), 0.1, 0.4).value, float)


def test_cumulative_rms_by_hand() -> None:
    psd = _handmade_psd([1.0, 3.0, 5.0, 7.0, 9.0], df=2.0)
    result = cumulative_rms(psd)
    np.testing.assert_allclose(result.rms, np.sqrt(2.0 * np.array([1, 4, 9, 16, 25])), rtol=1e-15)
    assert result.rms[2] == pytest.approx(math.sqrt(band_power(psd, 0.0, 5.0).value), rel=1e-14)


def test_third_octave_centres_follow_iec_61260() -> None:
    centre, lower, upper = octave_band_edges(20.0, 20000.0, fraction=3, base=10)
    nominal = [25, 31.5, 40, 50, 63, 80, 100, 125, 160, 200, 250, 315, 400, 500, 630, 800, 1000,
               1250, 1600, 2000, 2500, 3150, 4000, 5000, 6300, 8000, 10000, 12500, 16000]  # fmt: skip
    assert len(centre) == len(nominal)
    np.testing.assert_allclose(centre, nominal, rtol=0.03)
    assert centre[nominal.index(1000)] == pytest.approx(1000.0, rel=1e-14)
    assert centre[nominal.index(100)] == pytest.approx(100.0, rel=1e-12)  # base 10: a decade = 10 bands
    np.testing.assert_allclose(upper[:-1], lower[1:], rtol=1e-14)
    np.testing.assert_allclose(upper / lower, 10 ** (0.3 / 3), rtol=1e-14)
    assert lower[0] >= 20.0 and upper[-1] <= 20000.0


def test_octave_bands_base_two_and_even_fraction() -> None:
    centre, lower, upper = octave_band_edges(100.0, 3000.0, fraction=1, base=2)
    # base 2: centres 1000·2^x, edges ·2^(∓1/2); the 125 Hz band starts at 88 Hz < 100 Hz
    np.testing.assert_allclose(centre, [250.0, 500.0, 1000.0, 2000.0], rtol=1e-14)
    np.testing.assert_allclose(upper / lower, 2.0, rtol=1e-14)
    half_centre, half_lower, _ = octave_band_edges(900.0, 1500.0, fraction=2, base=10)
    # even b: centres G^((2x+1)/(2b))·1000 straddle 1000 Hz, which is a band edge
    assert 1000.0 in np.round(half_lower, 9)
    np.testing.assert_allclose(half_centre[0], 1000.0 * 10 ** (0.3 / 4), rtol=1e-14)


def test_octave_band_power_of_white_noise_grows_with_bandwidth() -> None:
    rng = np.random.default_rng(37)
    fs = 4096.0
    result = psd_welch(rng.standard_normal(2**17), fs, segment_samples=4096, overlap=0.5)
    bands = octave_band_power(result, fraction=3)
    assert (bands.f_min_hz, bands.f_max_hz, bands.df_hz) == (result.df_hz, fs / 2, result.df_hz)
    assert (bands.fraction, bands.base, bands.edges) == (3, 10, "fractional")
    level = 2.0 / fs
    width = bands.upper_hz - bands.lower_hz
    expected = level * width
    # each bin scatters by σ/m (Welch); a band of M bins holds at least M/2 independent ones
    relative_sd = accuracy_from_segments(
        result.n_segments, segment_samples=4096, overlap=0.5, window="hanning"
    )
    n_bins = width / result.df_hz
    wide = n_bins >= 4
    assert np.count_nonzero(wide) >= 15
    bound = 5 * relative_sd * np.sqrt(2 / n_bins[wide])
    assert np.all(np.abs(bands.power[wide] / expected[wide] - 1) < bound)
    assert bands.power.sum() == pytest.approx(
        band_power(result, bands.lower_hz[0], bands.upper_hz[-1]).value, rel=1e-12
    )
    np.testing.assert_allclose(bands.rms, np.sqrt(bands.power))
    assert bands.lower_hz[0] >= result.df_hz and bands.upper_hz[-1] <= fs / 2


def test_smoothing_by_hand_with_truncated_edges() -> None:
    psd = _handmade_psd([1.0, 2.0, 3.0, 10.0, 5.0])
    smoothed = smooth_psd(psd, 1)
    np.testing.assert_allclose(smoothed.psd, [1.5, 2.0, 5.0, 6.0, 7.5], rtol=1e-15)
    assert smoothed.processing == ("smooth(n=1)",)
    np.testing.assert_allclose(smooth_psd(psd, 2).psd, [2.0, 4.0, 4.2, 5.0, 6.0], rtol=1e-15)
    assert smooth_psd(psd, 0).psd.tolist() == psd.psd.tolist()
    assert smooth_psd(psd, 50).psd == pytest.approx(np.full(5, 4.2))


def test_smoothing_keeps_precision_far_below_a_peak() -> None:
    psd = _handmade_psd([1e-20, 1e-20, 1e-20, 1e10, 1e-20, 1e-20, 1e-20, 1e-20, 1e-20])
    smoothed = smooth_psd(psd, 1)
    assert smoothed.psd[0] == pytest.approx(1e-20, rel=1e-12)
    assert smoothed.psd[-1] == pytest.approx(1e-20, rel=1e-12)


@pytest.mark.parametrize(("n", "pad"), [(2, 1), (5, 1), (5, 2)])
def test_smoothing_reduces_scatter_as_eq_8_2_6_says(n: int, pad: int) -> None:
    rng = np.random.default_rng(41)
    n_sig = 2**15
    result = psd_welch(rng.standard_normal(n_sig), 1.0, window="rectangular", nfft=pad * n_sig)
    smoothed = smooth_psd(result, n)
    interior = smoothed.psd[n + 1 : -n - 1] / 2.0
    expected = accuracy_from_smoothing(n_sig, (pad - 1) * n_sig, n)
    assert interior.std() == pytest.approx(expected, rel=0.15)
    assert interior.mean() == pytest.approx(1.0, rel=0.03)


# --------------------------------------------------------------------------------------------------
# Phase, cross spectra, coherence, H1
# --------------------------------------------------------------------------------------------------


def test_relative_phase_of_two_lines() -> None:
    fs, n = 1000.0, 1000
    t = np.arange(20 * n) / fs
    phi1, phi2 = 0.4, -1.9
    x = 2.0 * np.sin(2 * np.pi * 10 * t + phi1) + 0.5 * np.sin(2 * np.pi * 20 * t + phi2)
    result = phase_spectrum(x, fs, segment_samples=n, overlap=0.5)
    assert result.reference == "psd-maximum"
    assert float(result.reference_hz) == pytest.approx(10.0)
    k2 = int(np.argmin(np.abs(result.freq_hz - 20.0)))
    expected = np.angle(np.exp(1j * (phi2 - phi1)))
    # symmetric Hanning: the 10 Hz line leaks ~1e-5 rad into the 20 Hz bin
    assert result.phase_rad[k2] == pytest.approx(expected, abs=1e-4)
    assert result.phase_rad[int(result.reference_bin)] == 0.0
    given_ref = phase_spectrum(x, fs, reference_hz=20.0, segment_samples=n, overlap=0.5, periodic=True)
    k1 = int(np.argmin(np.abs(result.freq_hz - 10.0)))
    # the periodic Hanning window has exact zeros at the other integer bins: no leakage at all
    assert given_ref.phase_rad[k1] == pytest.approx(-expected, abs=1e-10)
    assert given_ref.reference == "given" and float(given_ref.reference_hz) == 20.0


def test_phase_reference_is_per_channel() -> None:
    fs, n = 512.0, 512
    t = np.arange(8 * n) / fs
    x = np.stack([np.sin(2 * np.pi * 30 * t), np.sin(2 * np.pi * 60 * t)])
    result = phase_spectrum(x, fs, segment_samples=n)
    np.testing.assert_allclose(result.reference_hz, [30.0, 60.0])
    assert result.phase_rad.shape == (2, n // 2 + 1)


def _pair(seed: int = 43, n: int = 20000) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(n)
    b, a = sp_signal.butter(2, 0.2)
    y = sp_signal.lfilter(b, a, x) + 0.05 * rng.standard_normal(n)
    return x, y, b, a


@pytest.mark.parametrize("average", ["mean", "median"])
def test_csd_equals_scipy(average: str) -> None:
    x, y, _, _ = _pair()
    y2 = np.stack([y, -2 * y + x])
    result = csd_welch(
        x, y2, 100.0, segment_samples=500, overlap=0.3, nfft=512, window="hamming", average=average
    )
    w = get_window("hamming", 500)
    _, reference = sp_signal.csd(
        x, y2, 100.0, window=w, nperseg=500, noverlap=150, nfft=512, detrend=False, average=average
    )
    np.testing.assert_allclose(result.csd, reference, rtol=1e-12, atol=1e-14 * np.abs(reference).max())
    assert result.csd.shape == (2, 257)


def test_coherence_equals_scipy() -> None:
    x, y, _, _ = _pair()
    result = coherence(x, y, 50.0, segment_samples=256, overlap=0.5)
    w = get_window("hanning", 256)
    _, reference = sp_signal.coherence(x, y, 50.0, window=w, nperseg=256, noverlap=128, detrend=False)
    np.testing.assert_allclose(result.coherence, reference, rtol=1e-12)
    assert np.all((result.coherence >= 0) & (result.coherence <= 1 + 1e-12))


def test_h1_recovers_a_known_filter() -> None:
    x, y, b, a = _pair(n=2**16)
    result = transfer_function_h1(x, y, 1.0, segment_samples=1024, overlap=0.5, unit_x="N", unit_y="m")
    _, pxx = scipy_welch(x, 1.0, 1024, 512, 1024, "hanning")
    w = get_window("hanning", 1024)
    _, pxy = sp_signal.csd(x, y, 1.0, window=w, nperseg=1024, noverlap=512, detrend=False)
    np.testing.assert_allclose(result.h1, pxy / pxx, rtol=1e-12)
    np.testing.assert_allclose(result.pxx, pxx, rtol=1e-12)
    _, h_true = sp_signal.freqz(b, a, worN=result.freq_hz, fs=1.0)
    passband = result.freq_hz < 0.08
    np.testing.assert_allclose(result.h1[passband], h_true[passband], rtol=0.02, atol=0.01)
    assert np.all(result.coherence[passband] > 0.98)


# --------------------------------------------------------------------------------------------------
# Validation
# --------------------------------------------------------------------------------------------------

_X = np.random.default_rng(0).standard_normal(4000)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"segment_samples": 5000}, r"segment_samples=5000 is longer than the record \(4000 samples\)"),
        ({"segment_s": 5.0}, "segment_s"),
        ({"segment_samples": 0}, "segment_samples"),
        ({"segment_samples": 100, "segment_s": 0.1}, "segment_samples"),
        ({"overlap": 1.0}, "overlap=1.0"),
        ({"overlap": -0.1}, "overlap=-0.1"),
        ({"overlap": float("nan")}, "overlap"),
        ({"segment_samples": 256, "nfft": 128}, "nfft=128"),
        ({"window": "kaiser"}, "window='kaiser'"),
        ({"average": "mode"}, "average='mode'"),
        ({"fs": 0.0}, "fs=0.0"),
        ({"fs": -5.0}, "fs=-5.0"),
        ({"fs": float("inf")}, "fs=inf"),
    ],
)
def test_psd_rejects_bad_parameters(kwargs: dict, match: str) -> None:
    fs = kwargs.pop("fs", 1000.0)
    with pytest.raises(ValueError, match=match):
        psd_welch(_X, fs, **kwargs)


@pytest.mark.parametrize(
    ("x", "match"),
    [
        (np.array([]), "x is empty"),
        (np.zeros((3, 0)), "x is empty"),
        (np.array([1.0, np.nan, 2.0]), "x contains 1 non-finite"),
        (np.array([1.0, np.inf]), "x contains 1 non-finite"),
        (np.array([1.0 + 1j, 2.0]), "x must be real"),
        (np.array(3.0), "x must have at least one axis"),
    ],
)
def test_psd_rejects_bad_signals(x: np.ndarray, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        psd_welch(x, 100.0)


def test_frequencies_above_nyquist_are_rejected() -> None:
    result = psd_welch(_X, 1000.0, segment_samples=256)
    with pytest.raises(ValueError, match=r"f2_hz=600.0 is above the Nyquist frequency \(500 Hz\)"):
        band_power(result, 10.0, 600.0)
    with pytest.raises(ValueError, match=r"f1_hz=-1\.0"):
        band_power(result, -1.0, 10.0)
    with pytest.raises(ValueError, match=r"f1_hz=20\.0 must be below f2_hz=10\.0"):
        band_power(result, 20.0, 10.0)
    with pytest.raises(ValueError, match=r"reference_hz=501\.0"):
        phase_spectrum(_X, 1000.0, reference_hz=501.0, segment_samples=256)
    with pytest.raises(ValueError, match=r"f_max_hz=900\.0"):
        octave_band_power(result, f_max_hz=900.0)
    with pytest.raises(ValueError, match="edges='middle'"):
        band_power(result, 1.0, 2.0, edges="middle")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="n=-1"):
        smooth_psd(result, -1)


def test_cross_spectra_reject_mismatched_inputs() -> None:
    with pytest.raises(ValueError, match="x has 4000 samples but y has 3999"):
        csd_welch(_X, _X[:-1], 100.0)
    with pytest.raises(ValueError, match="do not broadcast"):
        coherence(np.zeros((2, 100)), np.zeros((3, 100)), 100.0)
    with pytest.raises(ValueError, match="average='max-hold'"):
        csd_welch(_X, _X, 100.0, average="max-hold")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="y contains"):
        transfer_function_h1(_X, np.full(4000, np.nan), 100.0)
