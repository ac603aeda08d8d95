"""Compliance over a speed range (dmhub.science.speed_compliance): closed forms of a single harmonic
C·Ω² at h·Ω against c·f^p envelopes, the worst case at a breakpoint crossing Ω = 2π·f_b/h found exactly,
the speed grid's contents, a speed spectrum's worst row, a wheel's mode crossings, a whole line."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmhub.science.dynamics.representations import WheelAnalyticalModel
from dmhub.science.envelope import AxisEnvelope, EnvelopeLine, PowerLawSegment
from dmhub.science.representations import HarmonicModel, SpectralQuantity, SpeedSpectrum
from dmhub.science.speed_compliance import (
    DEFAULT_SPEED_POINTS,
    envelope_breakpoints,
    grid_for,
    judge_line_over_speed,
    judge_over_speed,
    model_speed_range,
    speed_grid,
)

LINE_0P = SpectralQuantity("line_0p", "N")
RPM = 2.0 * math.pi / 60.0
C = 2.5e-6  # kg m: an imbalance of 2.5 g·mm


def _harmonic(h: float = 1.0, c: float = C, lo: float = 1000 * RPM, hi: float = 6000 * RPM) -> HarmonicModel:
    return HarmonicModel(
        axis="Fx", unit="N", h=(h,), coefficient=(c,), speed_min_rad_s=lo, speed_max_rad_s=hi
    )


def _envelope(
    *segments: PowerLawSegment, quantity: SpectralQuantity = LINE_0P, axis: str = "Fx"
) -> AxisEnvelope:
    return AxisEnvelope(axis=axis, quantity=quantity, segments=segments)


def test_a_harmonic_against_a_c_f2_envelope_has_the_same_margin_at_every_speed() -> None:
    """C·Ω² at f = hΩ/2π against c·f²: limit/value = c·h²/(4π²·C), independent of Ω (closed form)."""
    h, c = 2.0, 2e-4
    model = _harmonic(h=h)
    env = _envelope(PowerLawSegment(c=c, p=2.0, f_min_hz=10.0, f_max_hz=500.0))
    grid = grid_for([model], [env], model_speed_range(model))  # type: ignore[arg-type]
    sweep = judge_over_speed(model, env, grid)
    expected = 20 * math.log10(c * h**2 / (4 * math.pi**2 * C))
    judged = np.isfinite(sweep.margin_db)
    # the line 2Ω/2π runs 33 … 200 Hz: inside the band at every speed of 1000 … 6000 rpm
    assert judged.all() and sweep.margin_db.size >= DEFAULT_SPEED_POINTS
    np.testing.assert_allclose(sweep.margin_db, expected, rtol=0, atol=1e-9)  # float round-off only
    assert sweep.verdict == "pass" and sweep.worst_margin_db == pytest.approx(expected, abs=1e-9)
    np.testing.assert_allclose(sweep.worst_freq_hz, h * sweep.speed_rad_s / (2 * math.pi), rtol=1e-12)


def test_against_a_flat_envelope_the_worst_speed_is_the_top_of_the_range() -> None:
    """A constant limit L: margin 20·log10(L/(C·Ω²)) falls as Ω rises, worst at Ω_hi, exactly."""
    lo, hi = 1000 * RPM, 6000 * RPM
    limit = 0.5
    model = _harmonic(lo=lo, hi=hi)
    env = _envelope(PowerLawSegment(c=limit, p=0.0, f_min_hz=1.0, f_max_hz=500.0))
    sweep = judge_over_speed(model, env, speed_grid(lo, hi, n_uniform=11))
    assert sweep.worst_speed_rad_s == hi
    assert sweep.worst_margin_db == pytest.approx(20 * math.log10(limit / (C * hi**2)), abs=1e-12)
    np.testing.assert_allclose(
        sweep.margin_db, 20 * np.log10(limit / (C * sweep.speed_rad_s**2)), rtol=0, atol=1e-12
    )
    assert np.all(np.diff(sweep.margin_db) < 0)
    # 6000 rpm: C·Ω² = 0.987 N > 0.5 N fails; 1000 rpm: 0.027 N passes
    assert sweep.verdicts[0] == "pass" and sweep.verdicts[-1] == "fail" and sweep.verdict == "fail"
    assert sweep.at_worst is not None and sweep.at_worst.verdict == "fail"


def test_the_worst_case_at_a_breakpoint_crossing_is_found_exactly() -> None:
    """Flat L on [10, 100] Hz, then L·(f/100)³ on [100, 400] Hz (continuous at 100 Hz). The line h = 2
    C·Ω² at 2Ω/2π: below the breakpoint the margin falls as Ω² rises; above it the limit grows as Ω³,
    faster than the line, so the margin rises again. The minimum is exactly at the crossing
    Ω* = 2π·100/2, margin 20·log10(L/(C·Ω*²)); a uniform grid of 10 speeds steps over it."""
    h, limit = 2.0, 0.5
    lo, hi = 2 * math.pi * 30.0, 2 * math.pi * 170.0  # line 60 … 340 Hz
    model = _harmonic(h=h, lo=lo, hi=hi)
    env = _envelope(
        PowerLawSegment(c=limit, p=0.0, f_min_hz=10.0, f_max_hz=100.0),
        PowerLawSegment(c=limit / 100.0**3, p=3.0, f_min_hz=100.0, f_max_hz=400.0, include_min=False),
    )
    np.testing.assert_array_equal(envelope_breakpoints(env), [10.0, 100.0, 400.0])
    grid = grid_for([model], [env], (lo, hi), n_uniform=10)
    star = 2 * math.pi * 100.0 / h
    assert [c.speed_rad_s for c in grid.crossings] == [pytest.approx(star, rel=1e-15)]
    assert grid.kinds[np.argmin(np.abs(grid.speed_rad_s - star))] == "breakpoint"
    sweep = judge_over_speed(model, env, grid)
    assert sweep.worst_speed_rad_s == pytest.approx(star, rel=1e-15)
    assert sweep.worst_freq_hz_overall == pytest.approx(100.0, rel=1e-15)
    expected = 20 * math.log10(limit / (C * star**2))
    assert sweep.worst_margin_db == pytest.approx(expected, abs=1e-12)
    uniform_only = judge_over_speed(model, env, np.linspace(lo, hi, 10))
    assert uniform_only.worst_margin_db is not None and uniform_only.worst_margin_db > expected + 0.5


def test_the_grid_is_uniform_points_ends_and_crossings_sorted_and_unique() -> None:
    lo, hi = 100.0, 600.0
    grid = speed_grid(lo, hi, n_uniform=6, harmonics=[1.0, 2.0], breakpoints_hz=[50.0, 100.0, 1e4])
    crossings = sorted(2 * math.pi * f / h for h in (1.0, 2.0) for f in (50.0, 100.0))
    inside = [s for s in crossings if lo <= s <= hi]  # 157.08 (h=2, 50 Hz), 314.16 (twice: merged)
    assert np.all(np.diff(grid.speed_rad_s) > 0)
    expected = np.unique(np.concatenate([np.linspace(lo, hi, 6), inside]))
    np.testing.assert_allclose(grid.speed_rad_s, expected, rtol=1e-15)
    assert grid.speed_rad_s[0] == lo and grid.speed_rad_s[-1] == hi
    assert len(grid.crossings) == 3 and grid.to_dict()["n_points"] == expected.size
    with pytest.raises(ValueError, match="0 <= lo < hi"):
        speed_grid(600.0, 100.0)
    with pytest.raises(ValueError, match="n_uniform"):
        speed_grid(lo, hi, n_uniform=1)


def test_a_speed_spectrum_is_judged_at_its_rows_and_the_worst_row_is_reported() -> None:
    """Rows at 1000/2000/3000 rpm 3 dB under, 0.5 dB over and 1 dB under a flat 1 N rms limit at 50 Hz;
    between rows the power is linear in Ω, so the grid's extremes are at the rows: worst at 2000 rpm,
    −0.5 dB, and the sweep's verdict fails."""
    f = np.arange(0.0, 101.0)
    rows = np.full((3, f.size), 0.01)
    for j, db in enumerate((-3.0, 0.5, -1.0)):
        rows[j, 50] = 10 ** (db / 20)
    rep = SpeedSpectrum(
        axis="Fx",
        unit="N",
        form="narrowband_rms",
        speeds_rad_s=(1000 * RPM, 2000 * RPM, 3000 * RPM),
        freq_hz=tuple(f.tolist()),
        values=rows,
        delta_f_hz=1.0,
    )
    env = _envelope(
        PowerLawSegment(c=1.0, p=0.0, f_min_hz=10.0, f_max_hz=100.0),
        quantity=SpectralQuantity("narrowband_rms", "N", delta_f_hz=1.0),
    )
    grid = grid_for([rep], [env], model_speed_range(rep), n_uniform=5)  # type: ignore[arg-type]
    assert {"measured"} <= set(grid.kinds.tolist())
    sweep = judge_over_speed(rep, env, grid)
    assert sweep.worst_speed_rad_s == pytest.approx(2000 * RPM, rel=1e-12)
    assert sweep.worst_margin_db == pytest.approx(-0.5, abs=1e-12) and sweep.worst_freq_hz_overall == 50.0
    rows_at = [sweep.margin_db[np.argmin(np.abs(sweep.speed_rad_s - s * RPM))] for s in (1000, 3000)]
    np.testing.assert_allclose(rows_at, [3.0, 1.0], atol=1e-12)
    assert sweep.verdict == "fail"


def test_a_wheel_model_grid_holds_its_mode_crossings() -> None:
    """The radial mode ω_r = sqrt(k/M) is crossed by the line h at Ω = ω_r/h (App. V)."""
    mass, k = 5.0, 5.0e6
    wheel = WheelAnalyticalModel(
        axis="Fx",
        unit="N",
        rotor_mass_kg=mass,
        radial_stiffness_n_m=k,
        radial_damping_n_s_m=20.0,
        i_rr_kg_m2=0.02,
        i_zz_kg_m2=0.03,
        rocking_stiffness_n_m_rad=2.0e4,
        rocking_damping_n_m_s_rad=0.5,
        h=(1.0, 2.0),
        coefficient=(C, 0.1 * C),
        speed_min_rad_s=100.0,
        speed_max_rad_s=700.0,
    )
    env = _envelope(PowerLawSegment(c=1e3, p=0.0, f_min_hz=1.0, f_max_hz=1000.0))
    grid = grid_for([wheel], [env], (100.0, 700.0), n_uniform=7)
    radial = math.sqrt(k / mass)  # 1000 rad/s: h = 2 crosses at 500 rad/s, h = 1 above the range
    assert np.any(np.abs(grid.speed_rad_s - radial / 2.0) < 1e-9)
    assert "mode (radial)" in {c.what for c in grid.crossings}
    sweep = judge_over_speed(wheel, env, grid)
    # the amplified h = 2 line peaks at its crossing; the margin there is the worst over the grid
    assert sweep.worst_speed_rad_s == pytest.approx(radial / 2.0, rel=1e-12)


def test_a_line_over_speed_takes_the_worst_axis_at_each_speed() -> None:
    """Fx C·Ω² and Fy 2C·Ω² against one flat limit: Fy sets every speed's margin (6.02 dB lower), and
    the worst case is Fy at the top of the range."""
    lo, hi = 1000 * RPM, 3000 * RPM
    fx = _harmonic(lo=lo, hi=hi)
    fy = HarmonicModel(axis="Fy", unit="N", h=(1.0,), coefficient=(2 * C,))
    segment = PowerLawSegment(c=1.0, p=0.0, f_min_hz=1.0, f_max_hz=500.0)
    line = EnvelopeLine(
        name="specification",
        axes=(_envelope(segment), _envelope(segment, axis="Fy"), _envelope(segment, axis="Fz")),
    )
    report = judge_line_over_speed({"Fx": fx, "Fy": fy}, line, (lo, hi), n_uniform=21)
    assert report.missing_axes == ("Fz",) and report.verdict == "not_assessable"
    assert set(report.worst_axis) == {"Fy"}
    np.testing.assert_allclose(report.axes[0].margin_db - report.margin_db, 20 * math.log10(2), atol=1e-12)
    assert report.worst_axis_overall == "Fy" and report.worst_speed_rad_s == hi
    assert report.worst_margin_db == pytest.approx(20 * math.log10(1.0 / (2 * C * hi**2)), abs=1e-12)
    summary = report.summary()
    assert summary["worst_speed_rpm"] == pytest.approx(3000.0) and summary["grid"]["n_uniform"] == 21


def test_a_speed_outside_the_model_range_is_refused() -> None:
    model = _harmonic(lo=100.0, hi=200.0)
    env = _envelope(PowerLawSegment(c=1.0, p=0.0, f_min_hz=1.0, f_max_hz=500.0))
    with pytest.raises(ValueError, match="above the model's range"):
        judge_over_speed(model, env, [150.0, 250.0])
