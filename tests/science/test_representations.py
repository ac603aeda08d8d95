"""Disturbance-model representations and their evaluation (dmhub.science.representations)."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.dynamics.stepper import ideal_waveform, ideal_waveform_fourier
from dmhub.science.dynamics.wheel import HarmonicTable
from dmhub.science.lines import extract_lines
from dmhub.science.representations import (
    REPRESENTATION_KINDS,
    ContinuousSpectrum,
    EvaluatedLines,
    EvaluatedSpectrum,
    FourierSeries,
    HarmonicModel,
    IdealWaveformModel,
    LineSpectrum,
    MeasuredWaveform,
    SineSeries,
    SpectralQuantity,
    SpeedSpectrum,
    StatisticsModel,
    VariationRecord,
    convert_lines,
    convert_spectrum,
    lines_from_table,
    lines_to_narrowband,
    representation_from_dict,
    spectrum_from_psd,
)
from dmhub.science.spectra import psd_welch
from dmhub.science.stats import time_statistics

RNG_SEED = 20261213


def _examples() -> list[Any]:
    rng = np.random.default_rng(RNG_SEED)
    record = rng.standard_normal(64) * 1e-3
    return [
        LineSpectrum(
            axis="Fx",
            unit="N",
            freq_hz=(0.1, 1 / 3, 66.6),
            amplitude=(1e-300, 2 / 3, 5e-324),
            amplitude_meaning="3sigma",
            phase_rad=(-math.pi, 0.0, 1e-17),
            labels=("a", "b", "ç"),
            variation=VariationRecord(method="mean+k-sigma", n_inputs=3, k_sigma=3.0),
        ),
        LineSpectrum(axis="Mz", unit="N m", freq_hz=(), amplitude=(), amplitude_meaning="rms"),
        ContinuousSpectrum(
            axis="Fy", unit="N", form="psd", freq_hz=(1.0, 2.5, 10.0), values=(1e-9, 0.1 + 0.2, 1.0)
        ),
        ContinuousSpectrum(
            axis="Fy",
            unit="N",
            form="amplitude_phase",
            freq_hz=(1.0, 2.0),
            values=(0.5, 0.25),
            delta_f_hz=0.1,
            phase_rad=(0.3, -2.0),
            interpolation="log-log",
        ),
        ContinuousSpectrum(
            axis="Mx",
            unit="N m",
            form="narrowband_rms",
            freq_hz=(0.0, 0.7),
            values=(0.0, 3e-3),
            delta_f_hz=0.7,
        ),
        SineSeries(
            axis="Mx", unit="N m", omega_rad_s=(2 * math.pi * 7.1,), amplitude=(1.5,), phase_rad=(1.0,)
        ),
        FourierSeries(
            axis="Fz", unit="N", period_s=0.0468, a0=0.1, a_n=(1.0, 0.0, 1 / 7), b_n=(0.0, -0.5, 0.2)
        ),
        IdealWaveformModel(
            axis="Mz", unit="N m", shape="impulse", amplitude=0.25, onset_s=0.01, pulse_width_s=2e-3
        ),
        IdealWaveformModel(
            axis="Mz", unit="N m", shape="trapezoidal", h_m=1e-3, tau_m_s=0.01, tau_0_s=0.002, period_s=0.0468
        ),
        MeasuredWaveform(axis="Fx", unit="N", fs_hz=3000.0, samples=tuple(record), t0_s=-0.5),
        StatisticsModel.from_samples(record, 3000.0, axis="Fx", unit="N", sigma_form="set"),
        HarmonicModel(
            axis="Fx",
            unit="N",
            h=(1.0, 2.0, 4.87),
            coefficient=(2.5e-6, 1.5e-7, 3e-8),
            labels=("1N", "2N", "cage"),
            speed_min_rad_s=0.0,
            speed_max_rad_s=628.3,
        ),
        SpeedSpectrum(
            axis="Fz",
            unit="N",
            form="narrowband_rms",
            speeds_rad_s=(52.35987755982988, 104.71975511965977, 0.1 + 314.0),
            freq_hz=(0.0, 1 / 3, 2.0),
            values=((1e-300, 0.1 + 0.2, 5e-324), (0.0, 1.0, 2 / 3), (3e-3, 1e-9, 7.0)),
            delta_f_hz=1 / 3,
            sources=("run-a", "run-ç", ""),
            variation=VariationRecord(method="worst-case", n_inputs=2),
        ),
        SpeedSpectrum(
            axis="Mz", unit="N m", form="psd", speeds_rad_s=(100.0,), freq_hz=(5.0,), values=((1e-12,),)
        ),
    ]


# ---------------------------------------------------------------------------------------------- round trip


@pytest.mark.parametrize("model", _examples(), ids=lambda m: m.kind)
def test_every_representation_round_trips_through_json_exactly(model: Any) -> None:
    data = model.to_dict()
    assert data["kind"] == model.kind and data["version"] == 1
    text = json.dumps(data, allow_nan=False)  # standard JSON: no NaN/inf
    back = representation_from_dict(json.loads(text))
    assert type(back) is type(model)
    assert back == model
    assert json.dumps(back.to_dict(), allow_nan=False) == text


def test_every_kind_has_an_example_and_the_registry_refuses_unknowns() -> None:
    assert {m.kind for m in _examples()} == set(REPRESENTATION_KINDS)
    with pytest.raises(ValueError, match="kind='gyro' is not one of"):
        representation_from_dict({"kind": "gyro"})
    with pytest.raises(ValueError, match="version=2 is not supported"):
        LineSpectrum.from_dict({**_examples()[0].to_dict(), "version": 2})


def test_validation_names_the_offending_field() -> None:
    with pytest.raises(ValueError, match="amplitude_meaning='peak'"):
        LineSpectrum(axis="Fx", unit="N", freq_hz=(1.0,), amplitude=(1.0,), amplitude_meaning="peak")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="freq_hz must be strictly increasing"):
        LineSpectrum(axis="Fx", unit="N", freq_hz=(2.0, 1.0), amplitude=(1.0, 1.0), amplitude_meaning="rms")
    with pytest.raises(ValueError, match="NaN/inf cannot be stored"):
        LineSpectrum(axis="Fx", unit="N", freq_hz=(1.0,), amplitude=(math.nan,), amplitude_meaning="rms")
    with pytest.raises(ValueError, match="needs delta_f_hz"):
        ContinuousSpectrum(axis="Fx", unit="N", form="narrowband_rms", freq_hz=(1.0,), values=(1.0,))
    with pytest.raises(ValueError, match="three_sigma"):
        StatisticsModel(
            axis="Fx",
            unit="N",
            mean=0,
            sigma=1,
            three_sigma=2.9,
            rms=1,
            time_rate_value=3,
            zero_to_peak=1,
            peak_to_peak=2,
        )
    with pytest.raises(ValueError, match=r"tau_0_s=0\.02 must not exceed tau_m_s=0\.01"):
        IdealWaveformModel(
            axis="Mz", unit="N m", shape="trapezoidal", h_m=1.0, tau_m_s=0.01, tau_0_s=0.02, period_s=1.0
        )
    with pytest.raises(ValueError, match="belong to the rectangular/trapezoidal"):
        IdealWaveformModel(axis="Mz", unit="N m", shape="step", amplitude=1.0, period_s=1.0)


# ----------------------------------------------------------------------------- lines → series → lines


@pytest.mark.parametrize("meaning", ["0-p worst window", "rms"])
def test_line_model_to_time_series_and_back_recovers_the_lines(meaning: str) -> None:
    f_true = np.array([37.3, 123.45, 211.7, 402.9])
    a_true = np.array([0.01, 0.005, 0.02, 0.002])
    model = LineSpectrum(
        axis="Fx",
        unit="N",
        freq_hz=tuple(f_true),
        amplitude=tuple(a_true),
        amplitude_meaning=meaning,  # type: ignore[arg-type]
    )
    series = model.to_time_series(fs_hz=1000.0, duration_s=64.0, phase_seed=7)
    assert series.phase_source == "random" and series.phase_seed == 7
    noise = np.random.default_rng(RNG_SEED).standard_normal(series.data.size) * 1e-5
    psd = psd_welch(series.data + noise, series.fs_hz, segment_s=4.0, unit="N")
    table = extract_lines(psd, prominence_db=20.0).table()
    recovered = lines_from_table(table, axis="Fx", unit="N", quantity=model.quantity.kind)  # type: ignore[arg-type]
    assert recovered.freq_hz.size == f_true.size
    np.testing.assert_allclose(recovered.freq_hz, f_true, atol=0.05 * psd.df_hz)  # within 5 % of a bin
    np.testing.assert_allclose(recovered.amplitude, a_true, rtol=0.01)
    # the same through the model's own line evaluation
    np.testing.assert_allclose(model.to_lines(quantity="line_rms").amplitude, recovered.rms, rtol=0.01)


def test_line_time_series_uses_the_given_phases_and_0p_amplitudes() -> None:
    model = LineSpectrum(
        axis="Fx",
        unit="N",
        freq_hz=(5.0, 12.5),
        amplitude=(1.0, 0.5),
        amplitude_meaning="rms",
        phase_rad=(0.3, -1.2),
    )
    series = model.to_time_series(fs_hz=200.0, duration_s=2.0)
    t = np.arange(400) / 200.0
    expected = math.sqrt(2) * (np.sin(2 * np.pi * 5 * t + 0.3) + 0.5 * np.sin(2 * np.pi * 12.5 * t - 1.2))
    np.testing.assert_allclose(series.data, expected, atol=1e-12)
    assert series.phase_source == "given" and series.phase_seed is None
    again = model.to_time_series(fs_hz=200.0, duration_s=2.0, phase_seed=3)
    np.testing.assert_array_equal(
        again.data, model.to_time_series(fs_hz=200.0, duration_s=2.0, phase_seed=3).data
    )
    without = LineSpectrum(axis="Fx", unit="N", freq_hz=(5.0,), amplitude=(1.0,), amplitude_meaning="rms")
    with pytest.raises(ValueError, match="no phases: give phase_seed"):
        without.to_time_series(fs_hz=200.0, duration_s=1.0)
    with pytest.raises(ValueError, match="Nyquist"):
        model.to_time_series(fs_hz=20.0, duration_s=1.0)


def test_sine_series_is_the_line_spectrum_at_omega_over_2pi() -> None:
    sines = SineSeries(
        axis="Fx", unit="N", omega_rad_s=(10.0, 31.4), amplitude=(2.0, 0.5), phase_rad=(0.0, 1.0)
    )
    lines = sines.to_lines()
    np.testing.assert_allclose(lines.freq_hz, [10.0 / (2 * np.pi), 31.4 / (2 * np.pi)], rtol=1e-15)
    t = np.arange(1000) / 100.0
    np.testing.assert_allclose(
        sines.to_time_series(fs_hz=100.0, duration_s=10.0).data,
        2.0 * np.sin(10.0 * t) + 0.5 * np.sin(31.4 * t + 1.0),
        atol=1e-12,
    )


# ------------------------------------------------------------------------------------------- conversions


def test_line_conversions_and_narrowband_bins() -> None:
    lines = EvaluatedLines(
        axis="Mx",
        quantity=SpectralQuantity("line_0p", "N m"),
        freq_hz=np.array([10.2, 10.4, 30.0, 99.9]),
        amplitude=np.array([0.3, 0.4, 1.0, 1.0]),
    )
    rms = convert_lines(lines, "line_rms")
    np.testing.assert_allclose(rms.amplitude, lines.amplitude / math.sqrt(2), rtol=1e-15)
    assert rms.conversions == ("line_0p -> line_rms (÷√2)",)
    np.testing.assert_allclose(convert_lines(rms, "line_0p").amplitude, lines.amplitude, rtol=1e-15)
    grid = np.arange(0.0, 50.0, 1.0)
    nb = lines_to_narrowband(lines, freq_hz=grid)
    assert nb.quantity == SpectralQuantity("narrowband_rms", "N m", delta_f_hz=1.0)
    # 10.2 and 10.4 Hz share the bin [9.5, 10.5): powers add, 0.3²/2 + 0.4²/2 = 0.125
    assert nb.value[10] == pytest.approx(math.sqrt(0.125), rel=1e-14)
    assert nb.value[30] == pytest.approx(1 / math.sqrt(2), rel=1e-14)  # a line into its bin = its rms
    assert np.count_nonzero(nb.value) == 2  # 99.9 Hz is outside the grid
    with pytest.raises(ValueError, match="must equal the spacing"):
        lines_to_narrowband(lines, freq_hz=grid, delta_f_hz=0.5)


def test_line_models_refuse_a_psd() -> None:
    model = LineSpectrum(axis="Fx", unit="N", freq_hz=(10.0,), amplitude=(1.0,), amplitude_meaning="rms")
    with pytest.raises(ValueError, match="has no psd"):
        model.to_spectrum(quantity="psd", freq_hz=[1.0, 2.0])
    nb = model.to_spectrum(quantity="narrowband_rms", freq_hz=np.arange(5.0, 15.0, 0.5))
    assert nb.value[10] == 1.0 and nb.quantity.delta_f_hz == 0.5


def test_continuous_conversions() -> None:
    f = np.array([10.0, 20.0, 30.0])
    psd_model = ContinuousSpectrum(
        axis="Fx", unit="N", form="psd", freq_hz=tuple(f), values=(4e-4, 1e-4, 9e-4)
    )
    nb = psd_model.to_spectrum(quantity="narrowband_rms", freq_hz=f, delta_f_hz=0.25)
    np.testing.assert_allclose(nb.value, np.sqrt(np.array([4e-4, 1e-4, 9e-4]) * 0.25), rtol=1e-15)
    mid = psd_model.to_spectrum(quantity="psd", freq_hz=[9.0, 15.0, 31.0])
    assert mid.value[1] == pytest.approx(2.5e-4)  # linear interpolation
    assert np.isnan(mid.value[[0, 2]]).all()  # not defined outside [f_1, f_n]
    nb_model = ContinuousSpectrum(
        axis="Fx", unit="N", form="narrowband_rms", freq_hz=(10.0, 20.0), values=(0.02, 0.04), delta_f_hz=0.5
    )
    np.testing.assert_allclose(nb_model.psd_values(), [0.02**2 / 0.5, 0.04**2 / 0.5], rtol=1e-15)
    same = nb_model.to_spectrum(quantity="narrowband_rms", freq_hz=[10.0, 20.0], delta_f_hz=0.5)
    np.testing.assert_allclose(same.value, [0.02, 0.04], rtol=1e-14)
    assert same.conversions == ()
    amp = ContinuousSpectrum(
        axis="Fx", unit="N", form="amplitude_phase", freq_hz=(10.0,), values=(0.2,), delta_f_hz=0.5
    )
    assert amp.psd_values()[0] == pytest.approx(0.2**2 / (2 * 0.5), rel=1e-15)
    loglog = ContinuousSpectrum(
        axis="Fx", unit="N", form="psd", freq_hz=(10.0, 100.0), values=(1.0, 100.0), interpolation="log-log"
    )
    assert loglog.psd_at([10**1.5])[0] == pytest.approx(10.0, rel=1e-12)
    with pytest.raises(ValueError, match="has no lines"):
        psd_model.to_lines()


def test_convert_spectrum_where_defined_only() -> None:
    psd = EvaluatedSpectrum(
        axis="Fx",
        quantity=SpectralQuantity("psd", "N"),
        freq_hz=np.array([1.0, 2.0]),
        value=np.array([4.0, 9.0]),
        resolution_hz=0.25,
    )
    nb = convert_spectrum(psd, "narrowband_rms")
    np.testing.assert_allclose(nb.value, [1.0, 1.5], rtol=1e-15)
    assert nb.quantity.delta_f_hz == 0.25
    back = convert_spectrum(nb, "psd")
    np.testing.assert_allclose(back.value, [4.0, 9.0], rtol=1e-15)
    np.testing.assert_allclose(
        convert_spectrum(nb, "amplitude_0p").value, [math.sqrt(2), 1.5 * math.sqrt(2)], rtol=1e-15
    )
    with pytest.raises(ValueError, match="cannot convert psd"):
        convert_spectrum(psd, "narrowband_rms", delta_f_hz=1.0)  # an estimate cannot change its Δf
    density = EvaluatedSpectrum(
        axis="Fx", quantity=SpectralQuantity("psd", "N"), freq_hz=np.array([1.0]), value=np.array([4.0])
    )
    with pytest.raises(ValueError, match="give delta_f_hz"):
        convert_spectrum(density, "narrowband_rms")
    assert convert_spectrum(density, "narrowband_rms", delta_f_hz=4.0).value[0] == 4.0
    band = EvaluatedSpectrum(
        axis="Fx",
        quantity=SpectralQuantity("band_rms", "N", band="1/3 octave"),
        freq_hz=np.array([10.0]),
        value=np.array([1.0]),
    )
    with pytest.raises(ValueError, match=r"cannot convert band_rms \(1/3 octave\) \[N rms\] to psd"):
        convert_spectrum(band, "psd")


def test_spectrum_from_psd_matches_narrowband_definition() -> None:
    rng = np.random.default_rng(RNG_SEED)
    x = rng.standard_normal((2, 4000))
    psd = psd_welch(x, 1000.0, segment_samples=1000, unit="N m")
    nb = spectrum_from_psd(psd, axis="My", channel=1, quantity="narrowband_rms")
    np.testing.assert_allclose(nb.value, np.sqrt(psd.psd[1] * psd.df_hz), rtol=1e-15)
    assert nb.quantity == SpectralQuantity("narrowband_rms", "N m", delta_f_hz=1.0)
    with pytest.raises(ValueError, match="index every leading axis"):
        spectrum_from_psd(psd, axis="My")


# -------------------------------------------------------------------------------- continuous → series


def test_psd_model_to_random_series_keeps_parseval_and_the_spectrum() -> None:
    f = np.linspace(5.0, 200.0, 40)
    model = ContinuousSpectrum(
        axis="Fz", unit="N", form="psd", freq_hz=tuple(f), values=tuple(1e-4 * (1 + f / 50.0))
    )
    series = model.to_time_series(fs_hz=1000.0, duration_s=32.0, phase_seed=11)
    assert series.phase_seed == 11 and series.phase_source == "random"
    df = 1 / 32.0
    grid = np.arange(series.data.size // 2 + 1) * df
    expected_power = float(np.nansum(model.psd_at(grid)[1:-1]) * df)
    assert np.mean(series.data**2) == pytest.approx(expected_power, rel=1e-10)
    est = psd_welch(series.data, 1000.0, segment_s=2.0, unit="N")
    band = (est.freq_hz > 20.0) & (est.freq_hz < 190.0)
    ratio = est.psd[band] / model.psd_at(est.freq_hz[band])
    assert abs(float(np.mean(ratio)) - 1.0) < 0.03
    again = model.to_time_series(fs_hz=1000.0, duration_s=32.0, phase_seed=11)
    np.testing.assert_array_equal(again.data, series.data)
    with pytest.raises(ValueError, match="no phases"):
        model.to_time_series(fs_hz=1000.0, duration_s=1.0)


def test_amplitude_phase_series_is_the_cosine_sum() -> None:
    model = ContinuousSpectrum(
        axis="Fx",
        unit="N",
        form="amplitude_phase",
        freq_hz=(3.0, 7.0),
        values=(1.0, 0.2),
        delta_f_hz=1.0,
        phase_rad=(0.5, 0.0),
    )
    t = np.arange(500) / 100.0
    np.testing.assert_allclose(
        model.to_time_series(fs_hz=100.0, duration_s=5.0).data,
        np.cos(2 * np.pi * 3 * t + 0.5) + 0.2 * np.cos(2 * np.pi * 7 * t),
        atol=1e-12,
    )


# ------------------------------------------------------------------------------------------ Fourier series


def test_fourier_coefficients_use_two_over_t() -> None:
    period, fs = 0.5, 400.0
    t = np.arange(int(period * fs)) / fs
    w = 2 * np.pi / period
    x = 0.3 + 1.0 * np.cos(w * t) - 0.5 * np.sin(2 * w * t) + 0.25 * np.cos(3 * w * t + 0.4)
    series = FourierSeries.from_samples(x, fs, n_harmonics=5, axis="Mz", unit="N m")
    assert series.period_s == period
    assert series.a0 == pytest.approx(0.6, abs=1e-12)  # a_0/2 = the mean
    np.testing.assert_allclose(series.a_n, [1.0, 0.0, 0.25 * math.cos(0.4), 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(series.b_n, [0.0, -0.5, -0.25 * math.sin(0.4), 0.0, 0.0], atol=1e-12)
    # the seed's (T/2)∫ f cos ω_1 t dt would give T²/4 = 0.0625 for the unit cosine, not 1
    seed_form = period / 2 * float(np.sum(x * np.cos(w * t)) / fs)
    assert seed_form == pytest.approx(period**2 / 4, rel=1e-9)
    np.testing.assert_allclose(series.to_time_series(fs_hz=fs, duration_s=period).data, x, atol=1e-12)
    lines = series.to_lines()
    assert lines.dc_value == pytest.approx(0.3, abs=1e-12)
    real = lines.amplitude > 1e-12  # the 4th and 5th harmonics are rounding noise (~1e-17)
    np.testing.assert_allclose(lines.freq_hz[real], [2.0, 4.0, 6.0])
    np.testing.assert_allclose(lines.amplitude[real], [1.0, 0.5, 0.25], atol=1e-12)


def test_fourier_of_a_sampled_trapezoid_matches_the_closed_form() -> None:
    kw = {"h_m_n_m_s": 2e-3, "tau_m_s": 0.015, "period_s": 0.05, "tau_0_s": 0.004}
    fs = 200_000.0
    wave = ideal_waveform("trapezoidal", fs, kw["period_s"], **kw)
    sampled = FourierSeries.from_samples(
        wave.angular_momentum_n_m_s, fs, n_harmonics=8, axis="Mz", unit="N m s"
    )
    closed = ideal_waveform_fourier("trapezoidal", n_harmonics=8, **kw)
    np.testing.assert_allclose(sampled.a_n, closed.momentum_a_n, atol=2e-3 * kw["h_m_n_m_s"] * 1e-2)
    np.testing.assert_allclose(sampled.b_n, closed.momentum_b_n, atol=2e-3 * kw["h_m_n_m_s"] * 1e-2)
    assert sampled.a0 == pytest.approx(closed.momentum_a0, rel=1e-4)


# ----------------------------------------------------------------------------------------- ideal waveforms


def test_transient_ideal_waveforms() -> None:
    fs = 1000.0
    step = IdealWaveformModel(axis="Mz", unit="N m", shape="step", amplitude=0.2, onset_s=0.1)
    data = step.to_time_series(fs_hz=fs, duration_s=0.3).data
    assert np.all(data[:100] == 0.0) and np.all(data[100:] == 0.2)  # h(0) = 1
    ramp = IdealWaveformModel(axis="Mz", unit="N m", shape="ramp", amplitude=3.0)
    np.testing.assert_allclose(
        ramp.to_time_series(fs_hz=fs, duration_s=0.01).data, 3.0 * np.arange(10) / fs, rtol=1e-15
    )
    for width, n_expected in ((None, 1), (5e-3, 5), (1e-5, 1)):
        imp = IdealWaveformModel(
            axis="Mz", unit="N m", shape="impulse", amplitude=0.04, onset_s=0.05, pulse_width_s=width
        )
        series = imp.to_time_series(fs_hz=fs, duration_s=0.2)
        assert np.sum(series.data) / fs == pytest.approx(0.04, rel=1e-14)  # stated area, exactly
        assert np.count_nonzero(series.data) == n_expected
        assert np.flatnonzero(series.data)[0] == 50
        assert f"{n_expected} sample" in series.note
    for model in (step, ramp):
        with pytest.raises(ValueError, match="is a transient"):
            model.to_lines(f_max_hz=100.0)
        with pytest.raises(ValueError, match="is a transient"):
            model.to_spectrum(quantity="narrowband_rms", freq_hz=[1.0, 2.0])


def test_rectangular_torque_lines_closed_form_and_momentum_form() -> None:
    h_m, tau, period = 1e-3, 0.0156, 0.0468
    rect = IdealWaveformModel(
        axis="Mz", unit="N m", shape="rectangular", h_m=h_m, tau_m_s=tau, period_s=period
    )
    lines = rect.to_lines(f_max_hz=300.0)
    n = np.arange(1, 15)
    expected = (
        4 * h_m / period * np.abs(np.sin(np.pi * n * tau / period))
    )  # |2 c_n|, c_n = h_M(1 − e^{−jωτ})/T
    nonzero = expected > 1e-12 * expected.max()  # n = 3, 6, 9 … vanish (τ_M = T/3)
    np.testing.assert_allclose(lines.freq_hz, (n / period)[nonzero], rtol=1e-12)
    np.testing.assert_allclose(lines.amplitude, expected[nonzero], rtol=1e-10)
    assert lines.quantity == SpectralQuantity("line_0p", "N m")
    momentum = IdealWaveformModel(
        axis="Mz",
        unit="N m",
        shape="rectangular",
        h_m=h_m,
        tau_m_s=tau,
        period_s=period,
        output="angular_momentum",
    )
    m_lines = momentum.to_lines(f_max_hz=100.0)
    assert m_lines.quantity.unit == "N m s"
    assert m_lines.dc_value == pytest.approx(h_m * tau / period, rel=1e-14)
    with pytest.raises(ValueError, match="f_max_hz is required"):
        rect.to_lines()


def test_trapezoid_torque_is_the_derivative_of_the_momentum() -> None:
    kw: dict[str, Any] = {"h_m": 2e-3, "tau_m_s": 0.015, "tau_0_s": 0.004, "period_s": 0.05}
    fs = 20_000.0
    torque = IdealWaveformModel(axis="Mz", unit="N m", shape="trapezoidal", **kw).to_time_series(
        fs_hz=fs, duration_s=0.1
    )
    momentum = IdealWaveformModel(
        axis="Mz", unit="N m", shape="trapezoidal", output="angular_momentum", **kw
    ).to_time_series(fs_hz=fs, duration_s=0.1)
    assert momentum.unit == "N m s" and torque.unit == "N m"
    assert float(np.max(torque.data)) == pytest.approx(kw["h_m"] / kw["tau_0_s"], rel=1e-12)  # T_M = h_M/τ_0
    integrated = np.cumsum(torque.data) / fs
    np.testing.assert_allclose(integrated, momentum.data, atol=kw["h_m"] * 2 / (kw["tau_0_s"] * fs))


# -------------------------------------------------------------------------------------- measured waveform


def test_measured_waveform_statistics_spectrum_and_series() -> None:
    rng = np.random.default_rng(RNG_SEED)
    x = rng.standard_normal(6000) * 0.01 + 0.02 * np.sin(2 * np.pi * 50 * np.arange(6000) / 3000.0)
    wave = MeasuredWaveform(axis="Fx", unit="N", fs_hz=3000.0, samples=tuple(x))
    assert wave.max_abs == float(np.max(np.abs(x)))
    assert wave.max_rate_per_s == pytest.approx(float(np.max(np.abs(np.diff(x)))) * 3000.0, rel=1e-15)
    nb = wave.to_spectrum(quantity="narrowband_rms", delta_f_hz=1.5)
    ref = psd_welch(x, 3000.0, segment_samples=2000, unit="N")
    np.testing.assert_allclose(nb.value, np.sqrt(ref.psd * ref.df_hz), rtol=1e-13)
    picked = wave.to_spectrum(quantity="psd", delta_f_hz=1.5, freq_hz=[49.5, 51.0])
    np.testing.assert_allclose(picked.value, ref.psd[[33, 34]], rtol=1e-13)
    with pytest.raises(ValueError, match="bins of the Welch grid"):
        wave.to_spectrum(quantity="psd", delta_f_hz=1.5, freq_hz=[50.0])
    with pytest.raises(ValueError, match="whole segments"):
        wave.to_spectrum(quantity="psd", delta_f_hz=0.7)
    np.testing.assert_array_equal(wave.to_time_series(fs_hz=3000.0, duration_s=1.0).data, x[:3000])
    with pytest.raises(ValueError, match="resample the record upstream"):
        wave.to_time_series(fs_hz=1000.0, duration_s=1.0)
    with pytest.raises(ValueError, match="longer than the record"):
        wave.to_time_series(fs_hz=3000.0, duration_s=3.0)
    with pytest.raises(ValueError, match="extract a line table"):
        wave.to_lines()


def test_statistics_model_matches_table_6_3_4_1_and_refuses_spectra() -> None:
    rng = np.random.default_rng(RNG_SEED)
    x = rng.standard_normal(5000) * 0.3 + 1.0
    stats = StatisticsModel.from_samples(x, 100.0, axis="Fz", unit="N")
    ref = time_statistics(x, 100.0)
    assert stats.mean == float(ref.mean) and stats.sigma == float(ref.sigma_time)
    assert stats.three_sigma == 3 * stats.sigma and stats.peak_to_peak == 2 * stats.zero_to_peak
    assert stats.sigma == pytest.approx(float(np.std(x)), rel=1e-12)  # 1/N for a time series
    assert stats.n_samples == 5000
    with pytest.raises(ValueError, match="no spectrum"):
        stats.to_spectrum(quantity="psd", freq_hz=[1.0])
    with pytest.raises(ValueError, match="does not fix a waveform"):
        stats.to_time_series(fs_hz=100.0, duration_s=1.0)
    stand_in = stats.white_gaussian_series(fs_hz=100.0, duration_s=100.0, seed=5)
    assert "assumption" in stand_in.note and stand_in.phase_seed == 5
    assert float(np.mean(stand_in.data)) == pytest.approx(stats.mean, abs=4 * stats.sigma / 100)
    assert float(np.std(stand_in.data)) == pytest.approx(stats.sigma, rel=0.05)


# ----------------------------------------------------------------------------------------- harmonic model


def test_harmonic_model_wraps_the_wheel_table() -> None:
    table = HarmonicTable(
        "Fx",
        "N",
        h=np.array([1.0, 2.0, 4.87]),
        coefficient=np.array([2.5e-6, 1.5e-7, 3e-8]),
        phase_rad=np.array([0.1, 0.2, 0.3]),
    )
    model = HarmonicModel.from_table(table, speed_max_rad_s=700.0)
    omega = 4000 * 2 * np.pi / 60
    lines = model.to_lines(speed_rad_s=omega)
    ref = table.line_spectrum(omega)
    np.testing.assert_allclose(lines.freq_hz, ref.freq_hz, rtol=1e-15)
    np.testing.assert_allclose(lines.amplitude, ref.amplitude, rtol=1e-15)
    assert lines.amplitude[0] == pytest.approx(2.5e-6 * omega**2, rel=1e-15)  # U_s·Ω²
    assert lines.speed_rad_s == omega
    series = model.to_time_series(fs_hz=3000.0, duration_s=1.0, speed_rad_s=omega)
    np.testing.assert_allclose(
        series.data, table.time_series(omega, fs_hz=3000.0, n_samples=3000).data, atol=1e-18
    )
    nb = model.to_spectrum(quantity="narrowband_rms", freq_hz=np.arange(0.0, 500.0), speed_rad_s=omega)
    assert nb.value[round(omega / (2 * np.pi))] == pytest.approx(2.5e-6 * omega**2 / math.sqrt(2), rel=1e-14)
    assert nb.speed_rad_s == omega
    with pytest.raises(ValueError, match="depends on speed"):
        model.to_lines()
    with pytest.raises(ValueError, match="above the model's range"):
        model.to_lines(speed_rad_s=800.0)
    hz = HarmonicModel.from_table(table.in_speed_unit("Hz"))
    np.testing.assert_allclose(hz.to_lines(speed_rad_s=omega).amplitude, lines.amplitude, rtol=1e-13)
    assert hz.coefficient_unit == "N/Hz^2" and model.coefficient_unit == "kg m"


# ------------------------------------------------------------------------------------------ speed spectrum

SPEEDS = (100.0, 200.0, 400.0)  # rad/s
NB_ROWS = ((1.0, 2.0, 3.0, 0.5), (3.0, 1.0, 0.0, 0.5), (0.5, 0.5, 0.5, 4.0))  # N rms per 0.5 Hz bin


def _speed_model(form: str = "narrowband_rms") -> SpeedSpectrum:
    return SpeedSpectrum(
        axis="Fx",
        unit="N",
        form=form,  # type: ignore[arg-type]
        speeds_rad_s=SPEEDS,
        freq_hz=(10.0, 10.5, 11.0, 11.5),
        values=NB_ROWS,
        delta_f_hz=0.5 if form == "narrowband_rms" else None,
        sources=("r1", "r2", "r3"),
    )


def test_speed_spectrum_validation_names_the_field() -> None:
    base: dict[str, Any] = {
        "axis": "Fx",
        "unit": "N",
        "form": "narrowband_rms",
        "speeds_rad_s": SPEEDS,
        "freq_hz": (10.0, 10.5, 11.0, 11.5),
        "values": NB_ROWS,
        "delta_f_hz": 0.5,
    }
    for change, message in (
        ({"speeds_rad_s": (100.0, 100.0, 400.0)}, "speeds_rad_s must be strictly increasing"),
        ({"speeds_rad_s": (-1.0, 200.0, 400.0)}, "speeds_rad_s must be >= 0"),
        ({"speeds_rad_s": ()}, "speeds_rad_s must hold at least 1 values"),
        ({"values": NB_ROWS[:2]}, r"values has shape \(2, 4\) but there are 3 speeds × 4 frequencies"),
        ({"values": (NB_ROWS[0], NB_ROWS[1][:3], NB_ROWS[2])}, "values must be a table of numbers"),
        ({"values": (NB_ROWS[0], NB_ROWS[1], (0.5, -0.5, 0.5, 4.0))}, "values must be >= 0"),
        ({"values": (NB_ROWS[0], NB_ROWS[1], (0.5, math.nan, 0.5, 4.0))}, "NaN/inf cannot be stored"),
        ({"delta_f_hz": None}, "needs delta_f_hz"),
        ({"form": "psd"}, "delta_f_hz does not apply"),
        ({"form": "amplitude_phase"}, "form='amplitude_phase' is not one of"),
        ({"sources": ("r1",)}, "sources has 1 entries but there are 3 speeds"),
        (
            {"freq_hz": (10.0, 10.5, 11.0)},
            r"values has shape \(3, 4\) but there are 3 speeds × 3 frequencies",
        ),
    ):
        with pytest.raises(ValueError, match=message):
            SpeedSpectrum(**{**base, **change})
    assert SpeedSpectrum(**base).quantity == SpectralQuantity("narrowband_rms", "N", delta_f_hz=0.5)


def test_speed_spectrum_at_a_measured_speed_is_that_row_exactly() -> None:
    model = _speed_model()
    for j, speed in enumerate(SPEEDS):
        nb = model.to_spectrum(quantity="narrowband_rms", freq_hz=model.freq_hz, speed_rad_s=speed)
        assert nb.value.tolist() == list(NB_ROWS[j]) and nb.conversions == () and nb.speed_rad_s == speed
        assert model.at_speed(speed).values == NB_ROWS[j]
    # a speed one rounding away (rpm → rad/s) is the measured one
    assert model.bracket(200.0 * (1 + 1e-13))[1:] == (1, 0.0)
    psd = model.to_spectrum(quantity="psd", freq_hz=model.freq_hz, speed_rad_s=200.0)
    np.testing.assert_allclose(psd.value, np.array(NB_ROWS[1]) ** 2 / 0.5, rtol=1e-15)
    assert psd.conversions == ("narrowband_rms -> psd (rms²/Δf)",)


def test_speed_spectrum_between_two_speeds_is_the_power_average() -> None:
    model = _speed_model()
    r0, r1, r2 = (np.array(r) for r in NB_ROWS)
    # 150 rad/s: halfway between 100 and 200; 250 rad/s: a quarter of the way from 200 to 400
    for speed, expected in (
        (150.0, np.sqrt(0.5 * r0**2 + 0.5 * r1**2)),
        (250.0, np.sqrt(0.75 * r1**2 + 0.25 * r2**2)),
    ):
        nb = model.to_spectrum(quantity="narrowband_rms", freq_hz=model.freq_hz, speed_rad_s=speed)
        np.testing.assert_allclose(nb.value, expected, rtol=1e-15)
        assert nb.conversions[0].startswith("speed: linear in rms² between the rows")
    # by hand, bin 0 at 150 rad/s: sqrt((1² + 3²)/2) = sqrt(5) — not the amplitude mean (2)
    mid = model.to_spectrum(quantity="narrowband_rms", freq_hz=[10.0], delta_f_hz=0.5, speed_rad_s=150.0)
    assert mid.value[0] == pytest.approx(math.sqrt(5.0), rel=1e-15)
    # a PSD model: linear in the PSD; off the grid linear in frequency too, NaN outside it
    psd_model = _speed_model("psd")
    psd = psd_model.to_spectrum(quantity="psd", freq_hz=[9.0, 10.25, 11.5], speed_rad_s=300.0)
    assert np.isnan(psd.value[0])
    assert psd.value[1] == pytest.approx(
        0.5 * (0.5 * 3.0 + 0.5 * 0.5) + 0.5 * (0.5 * 1.0 + 0.5 * 0.5), rel=1e-15
    )
    assert psd.value[2] == pytest.approx(0.5 * 0.5 + 0.5 * 4.0, rel=1e-15)
    # narrowband of another Δf from a PSD model: sqrt(PSD·Δf)
    nb = psd_model.to_spectrum(quantity="narrowband_rms", freq_hz=[11.5], delta_f_hz=0.25, speed_rad_s=400.0)
    assert nb.value[0] == pytest.approx(math.sqrt(4.0 * 0.25), rel=1e-15)


def test_speed_spectrum_refuses_outside_the_measured_speeds_and_without_a_speed() -> None:
    model = _speed_model()
    grid = model.freq_hz
    with pytest.raises(ValueError, match=r"depends on speed: give speed_rad_s \(measured at 100 … 400 rad/s"):
        model.to_spectrum(quantity="narrowband_rms", freq_hz=grid)
    for speed in (99.0, 400.5):
        with pytest.raises(
            ValueError,
            match=rf"speed_rad_s={speed:g} .* is outside the measured speeds 100 … 400 rad/s "
            r"\(954\.93 … 3819\.72 rpm\): a speed spectrum is not extrapolated",
        ):
            model.to_spectrum(quantity="narrowband_rms", freq_hz=grid, speed_rad_s=speed)
    with pytest.raises(ValueError, match="outside the measured speeds"):
        model.to_time_series(fs_hz=100.0, duration_s=1.0, phase_seed=1, speed_rad_s=500.0)
    with pytest.raises(ValueError, match="has no lines"):
        model.to_lines(speed_rad_s=200.0)
    one = SpeedSpectrum(
        axis="Fx", unit="N", form="psd", speeds_rad_s=(300.0,), freq_hz=(1.0, 2.0), values=((1.0, 2.0),)
    )
    assert one.to_spectrum(quantity="psd", freq_hz=[1.0, 2.0], speed_rad_s=300.0).value.tolist() == [1.0, 2.0]
    with pytest.raises(ValueError, match="outside the measured speeds 300 … 300 rad/s"):
        one.to_spectrum(quantity="psd", freq_hz=[1.0], speed_rad_s=301.0)


def test_speed_spectrum_time_series_is_the_spectrum_at_the_speed_with_a_recorded_seed() -> None:
    model = _speed_model()
    with pytest.raises(ValueError, match="give phase_seed"):
        model.to_time_series(fs_hz=100.0, duration_s=4.0, speed_rad_s=150.0)
    series = model.to_time_series(fs_hz=100.0, duration_s=4.0, phase_seed=9, speed_rad_s=150.0)
    reference = model.at_speed(150.0).to_time_series(fs_hz=100.0, duration_s=4.0, phase_seed=9)
    assert np.array_equal(series.data, reference.data)
    assert series.phase_source == "random" and series.phase_seed == 9 and series.speed_rad_s == 150.0
    assert series.source_kind == "speed_spectrum" and "150 rad/s" in series.note
    # Parseval on the record's grid (Δf = 0.25 Hz): mean(x²) = Σ PSD(f_k)·Δf with the interpolated PSD
    psd = model.to_spectrum(quantity="psd", freq_hz=np.arange(40, 47) * 0.25, speed_rad_s=150.0)
    assert float(np.mean(series.data**2)) == pytest.approx(float(np.sum(psd.value) * 0.25), rel=1e-12)


# -------------------------------------------------------------------------------------------- properties


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.tuples(st.floats(0.6, 99.4), st.floats(0.0, 10.0)), min_size=1, max_size=12),
    st.sampled_from([0.25, 0.5, 1.0]),
)
def test_lines_into_bins_keep_their_total_power(pairs: list[tuple[float, float]], df: float) -> None:
    freq = np.array([p[0] for p in pairs])
    amp = np.array([p[1] for p in pairs])
    lines = EvaluatedLines(axis="Fx", quantity=SpectralQuantity("line_rms", "N"), freq_hz=freq, amplitude=amp)
    nb = lines_to_narrowband(lines, freq_hz=np.arange(0.0, 100.0 + df / 2, df))
    assert float(np.sum(nb.value**2)) == pytest.approx(float(np.sum(amp**2)), rel=1e-12, abs=1e-300)
