"""Compliance with requirement envelopes (dmhub.science.compliance)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from dmhub.science.background import compare_with_background
from dmhub.science.compliance import (
    VERDICT_FAIL,
    VERDICT_NOT_ASSESSABLE,
    VERDICT_OUTSIDE,
    VERDICT_PASS,
    assessable_at_lines,
    assessable_mask,
    check_lines,
    check_representation,
    check_requirement_line,
    check_spectrum,
    compare_with_model,
    report_over_lines,
)
from dmhub.science.envelope import AxisEnvelope, PowerLawSegment, type_m_wheel_requirement
from dmhub.science.representations import (
    EvaluatedLines,
    EvaluatedSpectrum,
    HarmonicModel,
    LineSpectrum,
    SpectralQuantity,
    spectrum_from_psd,
)
from dmhub.science.spectra import psd_welch
from dmhub.science.synth import synth_wheel_run, type_m_like_spec

AXES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
LINE_0P_N = SpectralQuantity("line_0p", "N")


def _lines(
    freq: list[float], amp: list[float], *, quantity: SpectralQuantity = LINE_0P_N, axis: str = "Fx"
) -> EvaluatedLines:
    return EvaluatedLines(axis=axis, quantity=quantity, freq_hz=np.array(freq), amplitude=np.array(amp))


def _line_envelope(axis: str = "Fx") -> AxisEnvelope:
    return type_m_wheel_requirement(quantity="line_0p", delta_f_hz=None).line("specification").axis(axis)


# ------------------------------------------------------------------------------------------------- lines


def test_line_1_db_under_passes_with_1_00_db_and_0_5_db_over_fails_with_minus_0_50() -> None:
    env = _line_envelope()
    limit_50, limit_150 = 2e-4 * 50.0**2, 2.0  # 0.5 N on the f² part, 2 N on the plateau
    lines = _lines([50.0, 150.0], [limit_50 * 10 ** (-1 / 20), limit_150 * 10 ** (0.5 / 20)])
    res = check_lines(lines, env, line_name="specification")
    assert res.margin_db[0] == pytest.approx(1.0, abs=1e-12)
    assert f"{res.margin_db[0]:.2f}" == "1.00"
    assert res.margin_db[1] == pytest.approx(-0.5, abs=1e-12)
    assert f"{res.margin_db[1]:.2f}" == "-0.50"
    np.testing.assert_array_equal(res.verdict_code, [VERDICT_PASS, VERDICT_FAIL])
    assert list(res.verdict_names) == ["pass", "fail"]
    assert res.verdict == "fail"
    assert res.worst_margin_db == pytest.approx(-0.5, abs=1e-12) and res.worst_freq_hz == 150.0
    (exceed,) = res.exceedances
    assert (exceed.f_start_hz, exceed.f_end_hz, exceed.n_points) == (150.0, 150.0, 1)
    assert res.basis == "lines" and res.margin_factor_db == 20.0
    passing = check_lines(_lines([50.0], [limit_50 * 10 ** (-1 / 20)]), env)
    assert passing.verdict == "pass" and passing.worst_margin_db == pytest.approx(1.0, abs=1e-12)


def test_only_lines_inside_the_band_are_judged() -> None:
    res = check_lines(_lines([5.0, 50.0, 250.0], [100.0, 0.1, 100.0]), _line_envelope())
    np.testing.assert_array_equal(res.verdict_code, [VERDICT_OUTSIDE, VERDICT_PASS, VERDICT_OUTSIDE])
    assert np.isnan(res.margin_db[[0, 2]]).all() and np.isnan(res.limit[[0, 2]]).all()
    assert (res.n_outside, res.n_pass, res.n_fail) == (2, 1, 0)
    assert res.verdict == "pass"
    nothing = check_lines(_lines([5.0], [1.0]), _line_envelope())
    assert nothing.verdict == "not_assessable" and nothing.worst_margin_db is None


def test_lines_below_the_background_are_not_assessable_never_pass() -> None:
    env = _line_envelope()
    lines = _lines([30.0, 60.0, 90.0], [1e-3, 1e-3, 100.0])
    res = check_lines(lines, env, assessable=[True, False, False])
    np.testing.assert_array_equal(
        res.verdict_code, [VERDICT_PASS, VERDICT_NOT_ASSESSABLE, VERDICT_NOT_ASSESSABLE]
    )
    assert res.verdict == "pass" and res.n_not_assessable == 2
    assert res.worst_freq_hz == 30.0  # worst margin over the assessable lines only
    alone = check_lines(lines, env, assessable=[False, False, False])
    assert alone.verdict == "not_assessable" and alone.n_pass == 0 and alone.worst_margin_db is None


def test_zero_peak_against_rms_needs_an_explicit_conversion() -> None:
    rms_env = type_m_wheel_requirement(quantity="line_rms", delta_f_hz=None).line("specification").axis("Fx")
    lines = _lines([50.0], [0.25])
    with pytest.raises(ValueError, match=r"line_0p \[N 0-p\] but the envelope bounds line_rms \[N rms\]"):
        check_lines(lines, rms_env)
    converted = check_lines(lines, rms_env, convert=True)
    assert converted.conversions == ("line_0p -> line_rms (÷√2)",)
    as_0p = check_lines(lines, _line_envelope())
    assert converted.margin_db[0] - as_0p.margin_db[0] == pytest.approx(
        20 * math.log10(math.sqrt(2)), abs=1e-12
    )


def test_axis_unit_and_basis_mismatches_are_refused() -> None:
    with pytest.raises(ValueError, match="axis 'Fx' but the envelope is for axis 'Mx'"):
        check_lines(_lines([50.0], [0.1]), _line_envelope("Mx"))
    with pytest.raises(ValueError, match="units 'N m' and 'N' differ"):
        check_lines(_lines([50.0], [0.1], quantity=SpectralQuantity("line_0p", "N m")), _line_envelope())
    nb_env = type_m_wheel_requirement().line("specification").axis("Fx")
    with pytest.raises(ValueError, match="lines_to_narrowband"):
        check_lines(_lines([50.0], [0.1]), nb_env)
    spectrum = EvaluatedSpectrum(
        axis="Fx",
        quantity=SpectralQuantity("narrowband_rms", "N", delta_f_hz=1.0),
        freq_hz=np.array([50.0]),
        value=np.array([0.1]),
    )
    with pytest.raises(ValueError, match="extract a line table"):
        check_spectrum(spectrum, _line_envelope())


# ------------------------------------------------------------------------------------------------- bins


def _records(seed: int = 5) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Operating run (noise + a strong 50 Hz line + a 120 Hz line buried in the noise) and two backgrounds."""
    fs, n = 1000.0, 16_000
    rng = np.random.default_rng(seed)
    t = np.arange(n) / fs
    noise_level = 0.02
    operating = (
        noise_level * rng.standard_normal(n)
        + 0.3 * np.sin(2 * np.pi * 50 * t)
        + 1e-3 * np.sin(2 * np.pi * 120 * t)
    )
    before = noise_level * rng.standard_normal(n)
    after = noise_level * rng.standard_normal(n)
    return operating, before, after


def test_bins_under_the_background_threshold_are_not_assessable() -> None:
    operating, before, after = _records()
    grid = {"fs": 1000.0, "segment_samples": 1000, "unit": "N"}
    op = psd_welch(operating, grid["fs"], segment_samples=1000, unit="N")  # type: ignore[arg-type]
    bgs = [psd_welch(x, 1000.0, segment_samples=1000, unit="N") for x in (before, after)]
    comparison = compare_with_background(op, bgs, threshold_db=6.0)
    measured = spectrum_from_psd(op, axis="Fx", quantity="narrowband_rms")
    background = spectrum_from_psd(bgs[0], axis="Fx", quantity="narrowband_rms")
    env = type_m_wheel_requirement().line("specification").axis("Fx")
    mask = assessable_mask(comparison, freq_hz=measured.freq_hz)
    res = check_spectrum(measured, env, assessable=mask, background=background, line_name="specification")
    in_band = (measured.freq_hz >= 10.0) & (measured.freq_hz <= 200.0)
    assert np.count_nonzero(in_band & ~mask) > 50  # noise bins: S/N ≈ 0 dB
    np.testing.assert_array_equal(res.verdict_code[in_band & ~mask], VERDICT_NOT_ASSESSABLE)
    assert not np.any((res.verdict_code == VERDICT_PASS) & ~mask)  # never a pass below the background
    np.testing.assert_array_equal(res.verdict_code[~in_band], VERDICT_OUTSIDE)
    assert res.verdict_code[50] == VERDICT_PASS  # the 50 Hz line stands 20+ dB above the background
    assert res.verdict_code[120] == VERDICT_NOT_ASSESSABLE  # buried in the noise
    assert res.n_pass == np.count_nonzero(in_band & mask)
    assert res.n_not_assessable == np.count_nonzero(in_band & ~mask)
    assert res.verdict == "pass"
    assert res.assessable_fraction == pytest.approx(
        np.count_nonzero(in_band & mask) / np.count_nonzero(in_band)
    )
    assert res.background is not None and res.background.shape == res.value.shape
    # a 0.3 N sine in a Hanning bin of 1 Hz: narrowband ≈ 0.212·0.816; limit 0.5 N → margin ≈ 9.2 dB
    expected = 20 * math.log10(0.5 / measured.value[50])
    assert res.margin_db[50] == pytest.approx(expected, rel=1e-12)


def test_an_axis_whose_in_band_bins_are_all_below_the_background_is_not_assessable() -> None:
    _, before, after = _records()
    op = psd_welch(before, 1000.0, segment_samples=1000, unit="N")
    bg = psd_welch(after, 1000.0, segment_samples=1000, unit="N")
    comparison = compare_with_background(op, [op, bg], threshold_db=6.0)  # S/N ≤ 0 dB everywhere
    measured = spectrum_from_psd(op, axis="Fx", quantity="narrowband_rms")
    env = type_m_wheel_requirement().line("specification").axis("Fx")
    res = check_spectrum(measured, env, assessable=assessable_mask(comparison, freq_hz=measured.freq_hz))
    assert np.all(measured.value[10:201] < env.evaluate(measured.freq_hz[10:201]))  # far under the limit …
    assert res.verdict == "not_assessable"  # … and still not a pass
    assert res.n_pass == 0 and res.n_fail == 0 and res.worst_margin_db is None


def test_a_psd_against_an_rms_envelope_is_refused() -> None:
    operating, _, _ = _records()
    op = psd_welch(operating, 1000.0, segment_samples=1000, unit="N")
    psd = spectrum_from_psd(op, axis="Fx")
    env = type_m_wheel_requirement().line("specification").axis("Fx")
    with pytest.raises(
        ValueError,
        match=r"measurement is psd \[N\^2/Hz\] but the envelope bounds narrowband_rms \(Δf = 1 Hz\) \[N rms\]",
    ):
        check_spectrum(psd, env)
    converted = check_spectrum(psd, env, convert=True)
    direct = check_spectrum(spectrum_from_psd(op, axis="Fx", quantity="narrowband_rms"), env)
    np.testing.assert_allclose(converted.value, direct.value, rtol=1e-15)
    assert converted.conversions == ("psd -> narrowband_rms (sqrt(PSD·Δf), Δf = 1 Hz)",)
    half_hz = type_m_wheel_requirement(delta_f_hz=0.5).line("specification").axis("Fx")
    with pytest.raises(ValueError, match="estimated with bins of 1 Hz"):
        check_spectrum(psd, half_hz, convert=True)
    with pytest.raises(
        ValueError, match=r"Δf = 1 Hz\) \[N rms\] but the envelope bounds narrowband_rms \(Δf = 0.5 Hz\)"
    ):
        check_spectrum(
            direct_spectrum := spectrum_from_psd(op, axis="Fx", quantity="narrowband_rms"), half_hz
        )
    assert direct_spectrum.quantity.delta_f_hz == 1.0


def test_psd_envelope_margin_is_a_power_ratio() -> None:
    env = AxisEnvelope(
        "Fz", SpectralQuantity("psd", "N"), (PowerLawSegment(c=1e-4, p=0.0, f_min_hz=1.0, f_max_hz=10.0),)
    )
    spectrum = EvaluatedSpectrum(
        axis="Fz",
        quantity=SpectralQuantity("psd", "N"),
        freq_hz=np.array([2.0, 3.0]),
        value=np.array([2e-4, 0.0]),
        resolution_hz=1.0,
    )
    res = check_spectrum(spectrum, env)
    assert res.margin_factor_db == 10.0
    assert res.margin_db[0] == pytest.approx(-10 * math.log10(2), abs=1e-12)
    assert res.margin_db[1] == math.inf and res.verdict_code[1] == VERDICT_PASS  # a zero cannot exceed


def test_contiguous_failing_bins_merge_into_ranges() -> None:
    freq = np.arange(10.0, 41.0)
    value = np.full(freq.size, 0.01)
    value[[10, 11, 12, 20]] = 1e3  # 20–22 Hz and 30 Hz
    value[15] = np.nan  # undefined → not assessable
    spectrum = EvaluatedSpectrum(
        axis="Fx", quantity=SpectralQuantity("narrowband_rms", "N", delta_f_hz=1.0), freq_hz=freq, value=value
    )
    res = check_spectrum(spectrum, type_m_wheel_requirement().line("specification").axis("Fx"))
    assert [(e.f_start_hz, e.f_end_hz, e.n_points) for e in res.exceedances] == [
        (20.0, 22.0, 3),
        (30.0, 30.0, 1),
    ]
    first = res.exceedances[0]
    assert first.worst_freq_hz == 20.0  # the limit grows as f², so the lowest bin is the worst
    assert first.worst_margin_db == pytest.approx(20 * math.log10(2e-4 * 400 / 1e3), abs=1e-12)
    assert res.verdict_code[15] == VERDICT_NOT_ASSESSABLE
    summary = json.loads(json.dumps(res.to_dict(), allow_nan=False))
    assert summary["counts"] == {"pass": 26, "fail": 4, "not_assessable": 1, "outside": 0}
    assert summary["value"][15] is None


# ------------------------------------------------------------------------------------------------ figures


def test_figure_adapter_feeds_the_compliance_figure() -> None:
    from dmhub.figures.compliance import ComplianceAxis, compliance_figure

    operating, before, after = _records()
    op = psd_welch(operating, 1000.0, segment_samples=1000, unit="N")
    bgs = [psd_welch(x, 1000.0, segment_samples=1000, unit="N") for x in (before, after)]
    comparison = compare_with_background(op, bgs, threshold_db=6.0)
    measured = spectrum_from_psd(op, axis="Fx", quantity="narrowband_rms")
    env = type_m_wheel_requirement().line("specification").axis("Fx")
    res = check_spectrum(
        measured,
        env,
        assessable=assessable_mask(comparison, freq_hz=measured.freq_hz),
        background=spectrum_from_psd(bgs[0], axis="Fx", quantity="narrowband_rms"),
        line_name="specification",
    )
    axis = ComplianceAxis(**res.figure_axis_fields())
    assert axis.verdict_overall == res.verdict
    worst = axis.worst()
    assert worst is not None
    assert worst[1] == pytest.approx(res.worst_margin_db, rel=1e-12)
    assert axis.freq_hz[worst[0]] == res.worst_freq_hz
    assert axis.counts()["not_assessable"] == res.n_not_assessable
    fig = compliance_figure([axis])
    assert fig.layout.meta["verdict"] == "pass"


# -------------------------------------------------------------------------------------------------- models


def test_a_harmonic_model_at_a_speed_against_the_type_m_requirement() -> None:
    u_s = 2.5e-6  # kg m
    model = HarmonicModel(axis="Fx", unit="N", h=(1.0, 4.0), coefficient=(u_s, 1e-8))
    omega = 4000 * 2 * math.pi / 60  # 66.7 Hz; the 4N line at 267 Hz is outside the band
    req = type_m_wheel_requirement(quantity="line_0p", delta_f_hz=None).line("specification")
    res = check_representation(model, req.axis("Fx"), speed_rad_s=omega, line_name=req.name)
    # 2e-4·f² against U_s·(2πf)²: the margin does not depend on the speed
    margin = 20 * math.log10(2e-4 / (u_s * (2 * math.pi) ** 2))
    assert margin == pytest.approx(6.1346, abs=1e-4)  # 2e-4 / (2.5e-6 · 39.478) = 2.0264
    np.testing.assert_array_equal(res.verdict_code, [VERDICT_PASS, VERDICT_OUTSIDE])
    assert res.worst_margin_db == pytest.approx(margin, abs=1e-12)
    nb = check_representation(
        model, type_m_wheel_requirement().line("specification").axis("Fx"), speed_rad_s=omega
    )
    assert nb.basis == "bins" and nb.freq_hz[0] == 10.0 and nb.freq_hz[-1] == 200.0
    # the line's rms lands in the 67 Hz bin [66.5, 67.5) and is judged against the limit at the bin centre
    assert nb.worst_freq_hz == 67.0
    expected_nb = 20 * math.log10(2e-4 * 67.0**2 / (u_s * omega**2 / math.sqrt(2)))
    assert nb.worst_margin_db == pytest.approx(expected_nb, abs=1e-12)
    assert nb.n_pass == nb.freq_hz.size  # a model has no background: every bin is judged
    with pytest.raises(ValueError, match="depends on speed"):
        check_representation(model, req.axis("Fx"))


def test_requirement_report_over_axes_and_lines() -> None:
    req = type_m_wheel_requirement(quantity="line_0p", delta_f_hz=None, manufacturing_margin_db=10.0)
    measured = {
        axis: _lines(
            [50.0],
            [0.1 if axis[0] == "F" else 0.05],
            quantity=SpectralQuantity("line_0p", "N" if axis[0] == "F" else "N m"),
            axis=axis,
        )
        for axis in AXES
    }
    manufacturing, spec = report_over_lines(measured, req.lines)
    assert spec.verdict == "pass"  # 0.1 N under 0.5 N, 0.05 N m under 0.1 N m
    assert manufacturing.verdict == "fail"  # 0.05 N m over 0.1·10^(−10/20) = 0.0316 N m
    assert [a.verdict for a in manufacturing.axes] == ["pass", "pass", "pass", "fail", "fail", "fail"]
    partial = check_requirement_line({k: measured[k] for k in ("Fx", "Fy")}, req.line("specification"))
    assert partial.verdict == "not_assessable" and partial.missing_axes == ("Fz", "Mx", "My", "Mz")
    assert json.dumps(spec.summary(), allow_nan=False)


def test_wheel_run_against_the_type_m_requirement_with_background() -> None:
    spec = type_m_like_spec()
    omega = 4000 * 2 * math.pi / 60
    run = synth_wheel_run(spec, omega, fs_hz=3000.0, duration_s=8.0, seed=1)
    rng = np.random.default_rng(2)
    background = np.array(spec.sensor_noise_rms)[:, None] * rng.standard_normal((6, run.data.shape[1]))
    op = psd_welch(run.data, 3000.0, segment_samples=3000)
    bg = psd_welch(background, 3000.0, segment_samples=3000)
    comparison = compare_with_background(op, bg, threshold_db=6.0)
    line = type_m_wheel_requirement().line("specification")
    measured = {
        axis: spectrum_from_psd(
            op, axis=axis, channel=i, quantity="narrowband_rms", unit="N" if i < 3 else "N m"
        )
        for i, axis in enumerate(AXES)
    }
    masks = {axis: assessable_mask(comparison, freq_hz=op.freq_hz, channel=i) for i, axis in enumerate(AXES)}
    report = check_requirement_line(measured, line, assessable=masks)
    assert report.verdict == "pass"  # the synthetic wheel is built within the requirement
    for axis in report.axes:
        assert axis.n_not_assessable > 0 and axis.n_fail == 0
        assert axis.worst_margin_db is not None and axis.worst_margin_db > 6.0


def test_flight_model_against_the_model() -> None:
    grid = np.arange(10.0, 20.0)
    q = SpectralQuantity("narrowband_rms", "N", delta_f_hz=1.0)
    model = EvaluatedSpectrum(axis="Fx", quantity=q, freq_hz=grid, value=np.full(10, 0.1))
    fm_values = np.full(10, 0.05)
    fm_values[[3, 4]] = 0.2
    fm = EvaluatedSpectrum(axis="Fx", quantity=q, freq_hz=grid, value=fm_values)
    cmp = compare_with_model(fm, model)
    np.testing.assert_array_equal(np.flatnonzero(cmp.flagged), [3, 4])
    assert cmp.worst_margin_db == pytest.approx(20 * math.log10(0.5), abs=1e-12) and cmp.worst_freq_hz == 13.0
    assert [(r.f_start_hz, r.f_end_hz) for r in cmp.flagged_ranges] == [(13.0, 14.0)]
    masked = compare_with_model(fm, model, assessable=[True] * 4 + [False] * 6)
    np.testing.assert_array_equal(np.flatnonzero(masked.flagged), [3])
    with pytest.raises(ValueError, match="evaluate the model in the measurement's quantity"):
        compare_with_model(
            fm,
            EvaluatedSpectrum(
                axis="Fx", quantity=SpectralQuantity("psd", "N"), freq_hz=grid, value=np.ones(10)
            ),
        )
    # lines: 50.02 Hz matches the model's 50 Hz; 77 Hz is not in the model; 120 Hz is only in the model
    fm_lines = _lines([50.02, 77.0], [0.12, 0.01])
    model_lines = LineSpectrum(
        axis="Fx", unit="N", freq_hz=(50.0, 120.0), amplitude=(0.1, 0.3), amplitude_meaning="0-p worst window"
    ).to_lines()
    lc = compare_with_model(fm_lines, model_lines, tolerance_hz=0.1)
    np.testing.assert_array_equal(lc.freq_hz, [50.02, 77.0])
    np.testing.assert_array_equal(lc.model, [0.1, 0.0])
    assert lc.margin_db[0] == pytest.approx(20 * math.log10(0.1 / 0.12), abs=1e-12)
    assert lc.margin_db[1] == -math.inf
    np.testing.assert_array_equal(lc.flagged, [True, True])
    assert lc.unmodelled_hz == (77.0,) and lc.model_only_hz == (120.0,)


def test_assessable_at_lines_uses_the_nearest_bin() -> None:
    operating, before, after = _records()
    op = psd_welch(operating, 1000.0, segment_samples=1000, unit="N")
    bgs = [psd_welch(x, 1000.0, segment_samples=1000, unit="N") for x in (before, after)]
    comparison = compare_with_background(op, bgs, threshold_db=6.0)
    mask = assessable_at_lines(comparison, [50.3, 120.0, 600.0])
    np.testing.assert_array_equal(mask, [True, False, False])  # 600 Hz is beyond the grid (Nyquist 500 Hz)
    with pytest.raises(ValueError, match="compute both on the same grid"):
        assessable_mask(comparison, freq_hz=np.arange(10.0))
