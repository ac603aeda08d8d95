"""Compliance figure (dmhub.figures.compliance): verdict colours, exceedances, badges, worst margin."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures.compliance import ComplianceAxis, compliance_figure, overall_verdict
from dmhub.figures.spectrum import EnvelopeLine
from dmhub.figures.style import VERDICT_COLOURS, VERDICT_FILLS

FREQ = np.arange(1, 20_001) * 0.1  # 0.1 … 2000 Hz: 20 000 bins


def _wheel_force_limit(freq: np.ndarray) -> np.ndarray:
    """TYPE-M force requirement: 2e-4·f² N (10–100 Hz), 2 N (100–200 Hz), none elsewhere."""
    limit = np.full(freq.shape, np.nan)
    low = (freq >= 10) & (freq <= 100)
    limit[low] = 2e-4 * freq[low] ** 2
    limit[(freq > 100) & (freq <= 200)] = 2.0
    return limit


def _axis(name: str, measured: np.ndarray, *, snr_ok: np.ndarray | None = None, **kw: Any) -> ComplianceAxis:
    limit = _wheel_force_limit(FREQ)
    verdict = np.where(measured > limit, "fail", "pass").astype("<U16")
    if snr_ok is not None:
        verdict[~snr_ok] = "not_assessable"
    return ComplianceAxis(name, FREQ, measured, limit, verdict, unit="N rms", **kw)


@pytest.fixture(scope="module")
def axes() -> list[ComplianceAxis]:
    base = 1e-3 * np.ones(FREQ.size)
    fx = base.copy()
    fx[np.abs(FREQ - 150.0) < 0.25] = 3.0  # a 5-bin exceedance at 150 Hz (limit 2 N): margin −3.52 dB
    fx[12_345] = 2.5  # one isolated failing bin at 1234.6 Hz — outside the bands, not judged
    fy = base.copy()
    fy[900] = 0.5  # 90.1 Hz, limit 1.624 N: passes with +10.2 dB
    snr = np.ones(FREQ.size, dtype=bool)
    snr[(FREQ > 20) & (FREQ < 30)] = False
    fz = base.copy()
    fz[(FREQ > 20) & (FREQ < 30)] = 1.0  # above the limit but below the background: not assessable
    return [_axis("Fx", fx), _axis("Fy", fy), _axis("Fz", fz, snr_ok=snr)]


def test_verdict_colours_and_badges(axes: list[ComplianceAxis], as_json: Any, by_role: Any) -> None:
    fig = as_json(compliance_figure(axes))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "compliance" and layout["meta"]["verdict"] == "fail"
    summary = {a["name"]: a for a in layout["meta"]["axes"]}
    assert {k: v["verdict"] for k, v in summary.items()} == {"Fx": "fail", "Fy": "pass", "Fz": "pass"}

    limits = {t["meta"]["axis"]: t for t in by_role(fig, "envelope")}
    assert limits["Fx"]["line"]["color"] == VERDICT_COLOURS["fail"] == "#d62728"
    assert limits["Fy"]["line"]["color"] == VERDICT_COLOURS["pass"] == "#2ca02c"
    assert limits["Fx"]["meta"]["verdict"] == "fail"

    badges = {a["name"]: a for a in layout["annotations"]}
    assert badges["verdict:Fx"]["bgcolor"] == VERDICT_COLOURS["fail"]
    assert badges["verdict:Fx"]["text"].startswith("<b>Fx: FAIL</b>")
    assert badges["verdict:Fy"]["bgcolor"] == VERDICT_COLOURS["pass"]
    assert "PASS" in badges["verdict:Fy"]["text"]
    assert "bins not assessable" in badges["verdict:Fz"]["text"]
    assert badges["verdict:Fx"]["xref"] == "x domain" and badges["verdict:Fz"]["yref"] == "y3 domain"

    for r in ("", "2", "3"):
        assert layout[f"xaxis{r}"]["type"] == "log" and layout[f"yaxis{r}"]["type"] == "log"
        assert layout[f"yaxis{r}"]["title"]["text"] == "Narrowband RMS [N rms]"
    assert layout["xaxis3"]["title"]["text"] == "Frequency [Hz]"
    assert all(len(t["x"]) <= 2000 for t in fig["data"])


def test_exceedance_is_red_and_holds_exactly_the_failing_bins(
    axes: list[ComplianceAxis], as_json: Any, by_role: Any
) -> None:
    fig = as_json(compliance_figure(axes))
    ex = {t["meta"]["axis"]: t for t in by_role(fig, "exceedance")}
    fx = ex["Fx"]
    assert fx["line"]["color"] == fx["marker"]["color"] == VERDICT_COLOURS["fail"]
    points = {(x, y) for x, y in zip(fx["x"], fx["y"], strict=True) if y is not None}
    failing = np.flatnonzero(axes[0].verdict == "fail")
    failing = failing[np.isfinite(axes[0].limit[failing])]
    assert points == {(float(FREQ[k]), 3.0) for k in failing}
    assert len(failing) == 5
    assert all(y is None for y in ex["Fy"]["y"])  # nothing fails on Fy: only a gap
    assert fx["meta"]["n_bins"] == 5
    # exceeding range shaded red in the Fx row only
    red = [s for s in fig["layout"]["shapes"] if s["fillcolor"] == VERDICT_FILLS["fail"]]
    assert len(red) == 1 and red[0]["xref"] == "x"
    assert red[0]["x0"] < 149.8 and red[0]["x1"] > 150.2
    grey = [s for s in fig["layout"]["shapes"] if s["fillcolor"] == VERDICT_FILLS["not_assessable"]]
    assert len(grey) == 1 and grey[0]["xref"] == "x3"
    (na_fz,) = [t for t in by_role(fig, "not-assessable") if t["meta"]["axis"] == "Fz"]
    assert na_fz["line"]["color"] == VERDICT_COLOURS["not_assessable"]
    assert {y for y in na_fz["y"] if y is not None} == {1.0}


def test_worst_margin_marker(axes: list[ComplianceAxis], as_json: Any, by_role: Any) -> None:
    fig = as_json(compliance_figure(axes))
    worst = {t["meta"]["axis"]: t for t in by_role(fig, "worst-margin")}
    fx = worst["Fx"]
    assert fx["meta"]["margin_db"] == pytest.approx(20 * math.log10(2.0 / 3.0), rel=1e-12)
    assert 149.75 < fx["x"][0] < 150.25 and fx["y"] == [3.0]
    assert fx["marker"]["color"] == VERDICT_COLOURS["fail"]
    fy = worst["Fy"]
    assert fy["x"] == [pytest.approx(90.1)]
    assert fy["meta"]["margin_db"] == pytest.approx(20 * math.log10(2e-4 * 90.1**2 / 0.5), rel=1e-12)
    assert fy["marker"]["color"] == VERDICT_COLOURS["pass"]
    # Fz: the not-assessable bins are skipped when looking for the worst margin
    summary = {a["name"]: a for a in fig["layout"]["meta"]["axes"]}
    assert not 20 < summary["Fz"]["worst_freq_hz"] < 30
    assert summary["Fx"]["worst_margin_db"] == pytest.approx(-3.5218, abs=1e-4)
    assert summary["Fz"]["counts"]["not_assessable"] == np.count_nonzero((FREQ > 20) & (FREQ < 30))


def test_power_quantity_margin_all_not_assessable_and_other_limits(as_json: Any, by_role: Any) -> None:
    freq = np.array([10.0, 20.0, 40.0])
    psd_axis = ComplianceAxis(
        "Mz",
        freq,
        np.array([1e-6, 4e-6, 1e-6]),
        np.array([1e-5, 1e-5, 1e-5]),
        np.array(["pass", "pass", "pass"]),
        quantity="PSD",
        unit="(N m)²/Hz",
        power_quantity=True,
        other_limits=(EnvelopeLine("manufacturing target", freq, np.full(3, 5e-6), dash="dot"),),
    )
    assert psd_axis.worst() == (1, pytest.approx(10 * math.log10(2.5)))
    na_axis = ComplianceAxis("Mx", freq, np.ones(3), np.ones(3), ["not_assessable"] * 3, unit="N m rms")
    assert na_axis.verdict_overall == "not_assessable" and na_axis.worst() is None
    fig = as_json(compliance_figure([psd_axis, na_axis], x_log=False, y_log=False))
    assert fig["layout"]["yaxis"]["title"]["text"] == "PSD [(N m)²/Hz]"
    assert fig["layout"]["xaxis"]["type"] == "linear"
    limits = by_role(fig, "envelope")
    judged = [t for t in limits if t["meta"].get("judged")]
    assert [t["line"]["color"] for t in judged] == [
        VERDICT_COLOURS["pass"],
        VERDICT_COLOURS["not_assessable"],
    ]
    (target,) = [t for t in limits if t["name"] == "manufacturing target"]
    assert target["line"]["dash"] == "dot"
    assert fig["layout"]["meta"]["verdict"] == "pass"
    assert overall_verdict(["not_assessable", "not_assessable"]) == "not_assessable"


def test_a_single_failing_bin_survives_decimation(as_json: Any, by_role: Any) -> None:
    freq = np.arange(1, 200_001) * 0.01
    measured = np.full(freq.size, 1e-3)
    measured[123_456] = 10.0
    limit = np.ones(freq.size)
    verdict = np.where(measured > limit, "fail", "pass")
    fig = as_json(compliance_figure(ComplianceAxis("Fx", freq, measured, limit, verdict), max_points=500))
    (ex,) = by_role(fig, "exceedance")
    assert [(x, y) for x, y in zip(ex["x"], ex["y"], strict=True) if y is not None] == [(freq[123_456], 10.0)]
    (meas,) = by_role(fig, "measured")
    assert len(meas["x"]) <= 500 and max(meas["y"]) == 10.0


def test_validation() -> None:
    f = np.array([1.0, 2.0])
    with pytest.raises(ValueError, match=r"verdicts \['ok'\]"):
        ComplianceAxis("Fx", f, np.ones(2), np.ones(2), ["ok", "pass"])
    with pytest.raises(ValueError, match="limit has 3 bins"):
        ComplianceAxis("Fx", f, np.ones(2), np.ones(3), ["pass", "pass"])
    with pytest.raises(ValueError, match="strictly increasing"):
        ComplianceAxis("Fx", f[::-1], np.ones(2), np.ones(2), ["pass", "pass"])
    a = ComplianceAxis("Fx", f, np.ones(2), np.ones(2), ["pass", "pass"])
    with pytest.raises(ValueError, match="unique"):
        compliance_figure([a, a])
