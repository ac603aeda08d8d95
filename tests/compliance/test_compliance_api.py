"""Compliance through the API (job kind ``compliance``): the envelope maths (1 dB under passes with a
1.00 dB margin, 0.5 dB over fails with −0.50 dB), bins under the background threshold not assessable, a
report for the demo wheel at each measured speed against the demo TYPE-M requirement, mismatched
quantities refused with an error saying so, flight model vs model, the figure and the table, and who may
see and start what."""

from __future__ import annotations

import csv
import io
import itertools
import math
from typing import Any

import numpy as np
import pytest

from dmhub.demo.wheel_campaign import DEMO_SPEEDS_RPM
from dmhub.science.envelope import AxisEnvelope, EnvelopeLine, PowerLawSegment
from dmhub.science.representations import SpectralQuantity, SpeedSpectrum
from tests.disturbance_models.world import (
    World,
    add_equipment,
    add_recording,
    analyse,
    comply,
    new_model,
    new_version,
    problem_locs,
    start,
)

FS = 3000.0


def _refused(world: World, params: dict[str, Any], client: Any = None) -> dict[str, Any]:
    c = client or world.a
    r = c.post(f"{world.base}/jobs", json={"kind": "compliance", "params": params})
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    body: dict[str, Any] = r.json()
    return body


def _axes(report: dict[str, Any], line: int = 0) -> dict[str, dict[str, Any]]:
    return {a["axis"]: a for a in report["summary"]["lines"][line]["axes"]}


# --- the envelope maths through a model ---------------------------------------------------------------------


def test_one_db_under_passes_with_a_1_00_db_margin_and_half_a_db_over_fails(world: World) -> None:
    """Lines at 50 Hz against the TYPE-M force envelope 2e-4·f² N (0.5 N rms per 1 Hz bin at 50 Hz): Fx 1 dB
    under, Fy 0.5 dB over; Mx 1 dB under 4e-5·f² N m at 150 Hz (the 0.4 N m plateau)."""
    limit_fx = 2e-4 * 50.0**2
    reps = [
        {
            "kind": "line_spectrum",
            "axis": "Fx",
            "unit": "N",
            "freq_hz": [50.0],
            "amplitude": [limit_fx * 10 ** (-1 / 20)],
            "amplitude_meaning": "rms",
        },
        {
            "kind": "line_spectrum",
            "axis": "Fy",
            "unit": "N",
            "freq_hz": [50.0],
            "amplitude": [limit_fx * 10 ** (0.5 / 20)],
            "amplitude_meaning": "rms",
        },
        {
            "kind": "line_spectrum",
            "axis": "Mx",
            "unit": "N m",
            "freq_hz": [150.0],
            "amplitude": [0.4 * 10 ** (-1 / 20)],
            "amplitude_meaning": "rms",
        },
    ]
    model_id = new_model(world, name="margins by hand")
    version = new_version(world, model_id, {"representations": reps})
    report = comply(
        world, {"requirement_set_id": str(world.requirement_set_id), "model_version_id": version["id"]}
    )
    axes = _axes(report)
    assert axes["Fx"]["verdict"] == "pass" and round(axes["Fx"]["worst_margin_db"], 2) == 1.00
    assert (
        axes["Fx"]["worst_margin_db"] == pytest.approx(1.0, abs=1e-12) and axes["Fx"]["worst_freq_hz"] == 50.0
    )
    assert axes["Fy"]["verdict"] == "fail" and axes["Fy"]["worst_margin_db"] == pytest.approx(-0.5, abs=1e-12)
    assert axes["Fy"]["exceedances"] == [
        {
            "f_start_hz": 50.0,
            "f_end_hz": 50.0,
            "n_points": 1,
            "worst_margin_db": pytest.approx(-0.5, abs=1e-12),
            "worst_freq_hz": 50.0,
        }
    ]
    assert axes["Mx"]["verdict"] == "pass" and axes["Mx"]["worst_margin_db"] == pytest.approx(1.0, abs=1e-12)
    # a model has no background: every judged bin is assessable; the axes it lacks are not assessable
    assert axes["Fx"]["counts"]["not_assessable"] == 0 and axes["Fx"]["counts"]["pass"] == 191
    assert report["summary"]["lines"][0]["missing_axes"] == ["Fz", "My", "Mz"]
    assert report["verdict"] == "fail" and report["subject_kind"] == "model_version"
    assert report["requirement"]["lines"][0]["name"] == "specification"
    assert {i["kind"] for i in report["inputs"]} == {"requirement_set", "model_version"}
    rows = world.a.get(f"{world.base}/compliance/{report['id']}/table").json()
    fy = next(r for r in rows if r["axis"] == "Fy")
    assert fy["verdict"] == "fail" and fy["exceedances"] == "50–50 Hz (-0.50 dB)"
    assert [r["verdict"] for r in rows if r["axis"] == "Mz"] == ["not_assessable"]


def test_a_speed_spectrum_model_is_judged_at_a_speed(world: World) -> None:
    """A spectrum per speed (1000, 2000, 3000 rpm) of Fx against the TYPE-M force envelope: every bin at a
    tenth of the limit but 50 Hz, 1 dB under at 2000 rpm and 0.5 dB over at 3000 rpm; at 2500 rpm the bin
    is the power average of the two rows."""
    rpm = 2 * math.pi / 60
    f = np.arange(0.0, 251.0)
    limit = np.where(f <= 100.0, 2e-4 * f**2, 2.0)
    rows = []
    for over_db in (-3.0, -1.0, 0.5):
        row = 0.1 * limit
        row[50] = limit[50] * 10 ** (over_db / 20)
        rows.append(row)
    rep = SpeedSpectrum(
        axis="Fx",
        unit="N",
        form="narrowband_rms",
        speeds_rad_s=(1000 * rpm, 2000 * rpm, 3000 * rpm),
        freq_hz=tuple(f.tolist()),
        values=np.array(rows),
        delta_f_hz=1.0,
        sources=("run 1000", "run 2000", "run 3000"),
    )
    model_id = new_model(world, name="per-speed model judged")
    version = new_version(world, model_id, {"representations": [rep.to_dict()]})
    base = {"requirement_set_id": str(world.requirement_set_id), "model_version_id": version["id"]}
    # without speed_rpm a speed spectrum is judged over its measured speeds (default since issue #20;
    # it used to be refused): the worst speed is the 3000 rpm row, 0.5 dB over at 50 Hz
    swept = comply(world, base)
    sweep = swept["summary"]["speed_sweep"]["lines"][0]
    assert swept["verdict"] == "fail" and swept["summary"]["speed_range_rpm"] == pytest.approx([1000, 3000])
    assert sweep["worst_speed_rpm"] == pytest.approx(3000) and sweep["worst_freq_hz"] == 50.0
    assert sweep["worst_margin_db"] == pytest.approx(-0.5, abs=1e-12) and sweep["worst_axis"] == "Fx"
    assert _axes(swept)["Fx"]["worst_margin_db"] == pytest.approx(-0.5, abs=1e-12)
    body = _refused(world, {**base, "speed_rpm": 4000})
    assert problem_locs(body) == [["body", "params", "speed_rpm"]]
    assert "outside the measured speeds" in body["detail"] and "(1000 … 3000 rpm)" in body["detail"]
    at_2000 = _axes(comply(world, {**base, "speed_rpm": 2000}))["Fx"]
    assert at_2000["verdict"] == "pass" and at_2000["worst_freq_hz"] == 50.0
    assert at_2000["worst_margin_db"] == pytest.approx(1.0, abs=1e-12)
    assert at_2000["counts"]["not_assessable"] == 0 and at_2000["counts"]["pass"] == 191
    at_3000 = comply(world, {**base, "speed_rpm": 3000})
    fx = _axes(at_3000)["Fx"]
    assert fx["verdict"] == "fail" and fx["worst_margin_db"] == pytest.approx(-0.5, abs=1e-12)
    assert at_3000["summary"]["speed_rpm"] == pytest.approx(3000)
    between = _axes(comply(world, {**base, "speed_rpm": 2500}))["Fx"]
    value = math.sqrt(0.5 * (10 ** (-1 / 10) + 10 ** (0.5 / 10))) * limit[50]
    assert between["worst_freq_hz"] == 50.0
    assert between["worst_margin_db"] == pytest.approx(20 * math.log10(limit[50] / value), abs=1e-9)


def test_a_harmonic_model_is_judged_over_its_speed_range_with_the_worst_speed_and_the_figure(
    world: World,
) -> None:
    """Fx = C·Ω² at 1N (C = 2.5e-6 kg m) over 6000 … 9000 rpm: the line 100 … 150 Hz lies on the 2 N rms
    plateau of the TYPE-M force envelope, so the margin 20·log10(2/(C·Ω²/√2)) falls with speed and the
    worst case is the top of the range, 150 Hz (closed form). The model states no speed range: without
    speed_range_rpm it is refused; the grid holds the crossing of the 1N line with the 100 Hz breakpoint."""
    rpm = 2 * math.pi / 60
    model_id = new_model(world, name="harmonic over speed")
    rep = {"kind": "harmonic_model", "axis": "Fx", "unit": "N", "h": [1.0], "coefficient": [2.5e-6]}
    version = new_version(world, model_id, {"representations": [rep]})
    base = {"requirement_set_id": str(world.requirement_set_id), "model_version_id": version["id"]}
    body = _refused(world, base)
    assert problem_locs(body) == [["body", "params", "speed_rpm"]] and "speed_range_rpm" in body["detail"]
    body = _refused(world, {**base, "speed_rpm": 3000, "speed_range_rpm": [6000, 9000]})
    assert problem_locs(body) == [["body", "params"]]
    report = comply(world, {**base, "speed_range_rpm": [6000, 9000], "speed_points": 31})
    sweep = report["summary"]["speed_sweep"]["lines"][0]
    top = 9000 * rpm
    expected = 20 * math.log10(2.0 / (2.5e-6 * top**2 / math.sqrt(2)))
    assert sweep["worst_speed_rpm"] == pytest.approx(9000) and sweep["worst_freq_hz"] == 150.0
    assert (
        sweep["worst_margin_db"] == pytest.approx(expected, abs=1e-9) and sweep["verdict"] == "not_assessable"
    )
    assert [c["speed_rpm"] for c in sweep["grid"]["crossings"]] == [pytest.approx(6000.0)]
    fx = _axes(report)["Fx"]
    assert fx["worst_margin_db"] == pytest.approx(expected, abs=1e-9) and fx["worst_freq_hz"] == 150.0
    url = f"{world.base}/compliance/{report['id']}"
    rows = world.a.get(f"{url}/speed-sweep").json()
    assert len(rows) == 31 and rows[-1]["speed_rpm"] == pytest.approx(9000)
    assert rows[-1]["margin_db"] == pytest.approx(expected, abs=1e-9) and rows[-1]["worst_axis"] == "Fx"
    margins = [r["margin_db"] for r in rows]
    assert all(a > b for a, b in itertools.pairwise(margins))
    text = world.a.get(f"{url}/speed-sweep", params={"format": "csv"}).text
    table = list(csv.DictReader(io.StringIO(text)))
    assert len(table) == 31 and float(table[-1]["margin_db_Fx"]) == pytest.approx(expected, abs=1e-9)
    fig = world.a.get(f"{url}/speed-figure").json()
    assert fig["layout"]["meta"]["kind"] == "margin-vs-speed" and fig["layout"]["meta"]["has_sweep"] is True
    worst = next(t for t in fig["data"] if t["meta"]["role"] == "worst-case")
    assert worst["x"] == [pytest.approx(9000)] and worst["meta"]["axis"] == "Fx"
    assert world.a.get(f"{url}/speed-figure", params={"line": "nope"}).status_code == 422
    # a model with its own range is judged over it by default
    ranged = new_version(
        world, model_id, {"representations": [{**rep, "speed_min_rad_s": 6000 * rpm, "speed_max_rad_s": top}]}
    )
    again = comply(world, {**base, "model_version_id": ranged["id"], "speed_points": 31})
    assert again["summary"]["speed_sweep"]["lines"][0]["worst_margin_db"] == pytest.approx(expected, abs=1e-9)
    body = _refused(world, {**base, "model_version_id": ranged["id"], "speed_range_rpm": [6000, 9500]})
    assert problem_locs(body) == [["body", "params", "speed_range_rpm"]] and "above" in body["detail"]


# --- the demo wheel at each measured speed -------------------------------------------------------------------


@pytest.fixture(scope="module")
def demo_spectra(world: World) -> dict[int, str]:
    """Spectrum analyses (1 Hz, Hanning) of the demo runs with the linked background runs (S/N 6 dB)."""
    out = {}
    for rpm in DEMO_SPEEDS_RPM:
        out[rpm] = analyse(
            world,
            "spectrum",
            {
                "recording_id": world.rec(f"{rpm} rpm"),
                "phase": False,
                "use_linked_backgrounds": True,
                "snr_threshold_db": 6.0,
            },
        )
    return out


@pytest.fixture(scope="module")
def demo_reports(world: World, demo_spectra: dict[int, str]) -> dict[int, dict[str, Any]]:
    return {
        rpm: comply(world, {"requirement_set_id": str(world.requirement_set_id), "analysis_id": analysis})
        for rpm, analysis in demo_spectra.items()
    }


def test_a_compliance_report_for_the_demo_wheel_at_each_measured_speed(
    world: World, demo_reports: dict[int, dict[str, Any]], capsys: pytest.CaptureFixture[str]
) -> None:
    table = []
    for rpm, report in demo_reports.items():
        s = report["summary"]
        assert s["subject"]["run"] == f"{rpm} rpm" and s["background_used"] is True
        assert s["requirement"]["name"] == "TYPE-M reaction wheel disturbance"
        (line,) = s["lines"]
        assert line["missing_axes"] == [] and [a["axis"] for a in line["axes"]] == [
            "Fx",
            "Fy",
            "Fz",
            "Mx",
            "My",
            "Mz",
        ]
        for a in line["axes"]:
            assert a["quantity"] == {
                "kind": "narrowband_rms",
                "unit": a["quantity"]["unit"],
                "delta_f_hz": 1.0,
                "band": None,
            }
            assert a["band_hz"] == [10.0, 200.0] and a["margin_factor_db"] == 20.0
            judged = a["counts"]["pass"] + a["counts"]["fail"] + a["counts"]["not_assessable"]
            assert judged == 191  # the 1 Hz bins 10 … 200 Hz
            assert a["verdict"] in ("pass", "fail", "not_assessable")
            if a["verdict"] != "not_assessable":
                assert math.isfinite(a["worst_margin_db"]) and 10 <= a["worst_freq_hz"] <= 200
            if a["verdict"] == "fail":
                assert a["exceedances"] and a["worst_margin_db"] < 0
            else:
                assert a["exceedances"] == []
            table.append(
                (
                    rpm,
                    a["axis"],
                    a["verdict"],
                    a["worst_margin_db"],
                    a["worst_freq_hz"],
                    a["counts"]["not_assessable"],
                )
            )
        assert report["verdict"] == line["verdict"]
    with capsys.disabled():
        print("\n rpm  axis verdict          worst margin [dB] at [Hz]  not assessable bins")
        for rpm, axis, verdict, margin, freq, na in table:
            m = "—" if margin is None else f"{margin:7.2f}"
            print(f"{rpm:5d}  {axis:4s} {verdict:15s}  {m:>8s} at {freq if freq is not None else '—'}  {na}")
    listed = world.a.get(
        f"{world.base}/compliance", params={"requirement_set_id": str(world.requirement_set_id)}
    )
    assert {r["id"] for r in demo_reports.values()} <= {r["id"] for r in listed.json()["items"]}


def test_bins_under_the_background_threshold_are_not_assessable(
    world: World, demo_spectra: dict[int, str], demo_reports: dict[int, dict[str, Any]]
) -> None:
    import h5py

    from dmhub.analyses.results import read_hdf5

    rpm = 3000
    result = read_hdf5(io.BytesIO(world.a.get(f"{world.base}/analyses/{demo_spectra[rpm]}/data").content))
    freq = result.axes["freq_hz"].values
    band = (freq >= 10) & (freq <= 200)
    report = demo_reports[rpm]
    raw = world.app.state.blobs.path_for(report["result_sha256"])
    with h5py.File(raw, "r") as f:
        for j, name in enumerate(result.channels):
            assessable = result.table("spectrum").array("assessable").data[j].astype(bool)
            a = _axes(report)[name]
            assert a["counts"]["not_assessable"] == int(np.count_nonzero(band & ~assessable)), name
            g = f["lines/0"][str(j)]
            code = g["verdict_code"][()]
            assert np.all(code[band & ~assessable] == 3)  # never a pass, whatever the value
            assert np.all(np.isin(code[band & assessable], (1, 2)))
            assert np.all(code[~band] == 0)
            margins = g["margin_db"][()]
            if a["worst_margin_db"] is not None:
                assert a["worst_margin_db"] == pytest.approx(np.min(margins[band & assessable]), abs=1e-12)
    assert sum(a["counts"]["not_assessable"] for a in _axes(report).values()) > 0


def test_the_figure_shows_the_verdicts(world: World, demo_reports: dict[int, dict[str, Any]]) -> None:
    report = demo_reports[4000]
    r = world.clients["viewer"].get(
        f"{world.base}/compliance/{report['id']}/figure", params={"max_points": 500}
    )
    assert r.status_code == 200, r.text
    fig = r.json()
    meta = fig["layout"]["meta"]
    assert (
        meta["kind"] == "compliance"
        and meta["line"] == "specification"
        and meta["compliance_id"] == report["id"]
    )
    assert [a["name"] for a in meta["axes"]] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    assert [a["verdict"] for a in meta["axes"]] == [a["verdict"] for a in _axes(report).values()]
    roles = {t["meta"]["role"] for t in fig["data"]}
    assert {"measured", "envelope", "background"} <= roles
    assert "not-assessable" in roles
    r = world.a.get(f"{world.base}/compliance/{report['id']}/figure", params={"line": "nope"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "line"]]
    text = world.a.get(f"{world.base}/compliance/{report['id']}/table", params={"format": "csv"}).text
    rows = list(csv.DictReader(io.StringIO(text)))
    assert [r["axis"] for r in rows] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]


# --- refusals ---------------------------------------------------------------------------------------------------


def test_comparing_mismatched_quantities_is_refused_saying_so(
    world: World, demo_spectra: dict[int, str]
) -> None:
    base = {"requirement_set_id": str(world.requirement_set_id)}
    body = _refused(world, {**base, "analysis_id": demo_spectra[2000], "measured_quantity": "psd"})
    assert problem_locs(body) == [["body", "params", "measured_quantity"]]
    assert (
        "the measurement is psd" in body["detail"]
        and "the envelope bounds narrowband_rms (Δf = 1 Hz)" in body["detail"]
    )
    assert "compare like with like" in body["detail"]
    fine = analyse(
        world, "spectrum", {"recording_id": world.rec("2000 rpm"), "phase": False, "resolution_hz": 0.5}
    )
    body = _refused(world, {**base, "analysis_id": fine})
    assert "narrowband_rms (Δf = 0.5 Hz)" in body["detail"] and "(Δf = 1 Hz)" in body["detail"]
    lines = analyse(world, "lines", {"recording_id": world.rec("2000 rpm")})
    body = _refused(world, {**base, "analysis_id": lines})
    assert "lines cannot be judged against a binned envelope" in body["detail"]
    psd_model = new_model(world, name="psd model")
    version = new_version(
        world,
        psd_model,
        {
            "representations": [
                {
                    "kind": "continuous_spectrum",
                    "axis": "Fx",
                    "unit": "N",
                    "form": "psd",
                    "freq_hz": [1.0, 500.0],
                    "values": [1e-6, 1e-6],
                }
            ]
        },
    )
    ok = comply(
        world, {**base, "model_version_id": version["id"]}
    )  # a PSD model evaluates to narrowband bins
    assert _axes(ok)["Fx"]["worst_margin_db"] is not None
    harmonic = new_version(
        world,
        psd_model,
        {
            "representations": [
                {"kind": "harmonic_model", "axis": "Fx", "unit": "N", "h": [1.0], "coefficient": [2.5e-6]}
            ]
        },
    )
    body = _refused(world, {**base, "model_version_id": harmonic["id"]})
    assert problem_locs(body) == [["body", "params", "speed_rpm"]]
    at_speed = comply(world, {**base, "model_version_id": harmonic["id"], "speed_rpm": 3000})
    fx = _axes(at_speed)["Fx"]
    omega = 3000 * 2 * math.pi / 60
    limit = 2e-4 * 50.0**2
    assert fx["worst_freq_hz"] == 50.0 and fx["worst_margin_db"] == pytest.approx(
        20 * math.log10(limit / (2.5e-6 * omega**2 / math.sqrt(2))), abs=1e-9
    )
    body = _refused(world, {**base, "analysis_id": demo_spectra[2000], "model_version_id": version["id"]})
    assert problem_locs(body) == [["body", "params"]]
    body = _refused(world, {**base, "analysis_id": demo_spectra[2000], "lines": ["after environment"]})
    assert problem_locs(body) == [["body", "params", "lines"]]


def test_suppliers_see_and_judge_only_their_own(
    world: World, demo_spectra: dict[int, str], demo_reports: dict[int, dict[str, Any]]
) -> None:
    b = world.clients["supplier_b"]
    report = demo_reports[1000]
    assert b.get(f"{world.base}/compliance/{report['id']}").status_code == 404
    assert b.get(f"{world.base}/compliance/{report['id']}/figure").status_code == 404
    assert report["id"] not in {r["id"] for r in b.get(f"{world.base}/compliance").json()["items"]}
    body = _refused(
        world, {"requirement_set_id": str(world.requirement_set_id), "analysis_id": demo_spectra[1000]}, b
    )
    assert problem_locs(body) == [["body", "params", "analysis_id"]]
    job = start(
        world.reviewer,
        world,
        "compliance",
        {"requirement_set_id": str(world.requirement_set_id), "analysis_id": demo_spectra[1000]},
    )
    assert job["organisation_id"] == str(world.demo.organisation_ids["supplier_a"])
    assert (
        world.clients["viewer"]
        .post(f"{world.base}/jobs", json={"kind": "compliance", "params": {}})
        .status_code
        == 403
    )


# --- flight model vs model ------------------------------------------------------------------------------------


def test_flight_model_against_the_model_flags_what_is_above_it(world: World) -> None:
    """A flight unit with lines at 50 Hz (0-p 1 N) and 100 Hz (0-p 0.5 N) against a model of 1 N rms and
    0.1 N rms: the 100 Hz line is above the model; a line-amplitude requirement judges both lines."""
    eq = add_equipment(world, name="RW-M FM", serial="FM-1")
    t = np.arange(int(8 * FS)) / FS
    x = np.sin(2 * np.pi * 50 * t) + 0.5 * np.sin(2 * np.pi * 100 * t)
    x = x + np.random.default_rng(3).normal(scale=1e-3, size=t.size)
    _, rec = add_recording(
        world,
        equipment_id=eq,
        run_name="FM 3000 rpm",
        data=x[None, :],
        names=["Fx"],
        units=["N"],
        fs_hz=FS,
        condition={"speed_rpm": 3000},
    )
    lines = analyse(world, "lines", {"recording_id": str(rec), "f_min_hz": 5.0})
    model_id = new_model(world, name="FM model", equipment_id=eq)
    model = new_version(
        world,
        model_id,
        {
            "representations": [
                {
                    "kind": "line_spectrum",
                    "axis": "Fx",
                    "unit": "N",
                    "freq_hz": [50.0, 100.0],
                    "amplitude": [1.0, 0.1],
                    "amplitude_meaning": "rms",
                }
            ]
        },
    )
    line = EnvelopeLine(
        name="line limit",
        axes=(
            AxisEnvelope(
                "Fx",
                SpectralQuantity("line_rms", "N"),
                (PowerLawSegment(c=0.5, p=0.0, f_min_hz=10.0, f_max_hz=200.0),),
            ),
        ),
    )
    r = world.reviewer.post(
        f"{world.base}/requirement-sets",
        json={"item": "disturbance_vibration", "name": "FM lines", "lines": [line.to_dict()]},
    )
    assert r.status_code == 201, r.text
    report = comply(
        world,
        {"requirement_set_id": r.json()["id"], "analysis_id": lines, "compare_model_version_id": model["id"]},
    )
    fx = _axes(report)["Fx"]
    assert fx["basis"] == "lines" and fx["verdict"] == "fail"  # 1/√2 N rms at 50 Hz is above 0.5 N rms
    assert fx["worst_margin_db"] == pytest.approx(20 * math.log10(0.5 / (1 / math.sqrt(2))), abs=0.1)
    (cmp,) = report["summary"]["model_comparison"]["axes"]
    assert cmp["basis"] == "lines" and cmp["n_flagged"] == 1
    assert cmp["worst_freq_hz"] == pytest.approx(100.0, abs=0.05)
    assert cmp["worst_margin_db"] == pytest.approx(20 * math.log10(0.1 / (0.5 / math.sqrt(2))), abs=0.1)
    assert cmp["flagged_ranges"][0]["f_start_hz"] == pytest.approx(100.0, abs=0.05)
    assert "every line is counted as assessable" in " ".join(report["summary"]["notes"])
    row = world.a.get(f"{world.base}/compliance/{report['id']}/table").json()[0]
    assert row["model_flagged"] == 1


def test_an_explicit_conversion_is_applied_and_recorded(
    world: World, demo_spectra: dict[int, str], demo_reports: dict[int, dict[str, Any]]
) -> None:
    """``convert`` turns the PSD into sqrt(PSD·Δf) on the estimate's own bins: the same verdicts and margins as
    the analysis's narrowband RMS, with the conversion in the report."""
    params = {"requirement_set_id": str(world.requirement_set_id), "analysis_id": demo_spectra[3000]}
    converted = comply(world, {**params, "measured_quantity": "psd", "convert": True})
    plain = _axes(demo_reports[3000])
    for axis, a in _axes(converted).items():
        assert a["conversions"] == ["psd -> narrowband_rms (sqrt(PSD·Δf), Δf = 1 Hz)"]
        assert a["verdict"] == plain[axis]["verdict"] and a["counts"] == plain[axis]["counts"]
        assert a["worst_margin_db"] == pytest.approx(plain[axis]["worst_margin_db"], abs=1e-9)


def test_a_check_beyond_the_memory_limit_is_refused_and_one_within_runs(
    world: World, demo_spectra: dict[int, str]
) -> None:
    """Issue #15: a measured subject needs its result blob read and decoded and the per-bin arrays of every
    judged axis (compliance_working_bytes); one byte below that the request is refused naming the
    analysis, the size and the limit, at that limit it runs."""
    from dmhub.analyses.defaults import format_bytes
    from dmhub.compliance import service
    from dmhub.compliance.kinds import compliance_working_bytes
    from dmhub.compliance.schemas import ComplianceParams

    params = {
        "requirement_set_id": str(world.requirement_set_id),
        "analysis_id": demo_spectra[DEMO_SPEEDS_RPM[0]],
    }
    p = ComplianceParams.model_validate(params)
    with world.app.state.db.session() as session:
        estimate = compliance_working_bytes(service.resolve(session, None, p), p)
    assert estimate > 0
    original = world.app.state.settings
    try:
        world.app.state.settings = original.model_copy(update={"job_max_memory_bytes": estimate - 1})
        body = _refused(world, params)
        assert problem_locs(body) == [["body", "params", "analysis_id"]]
        msg = body["errors"][0]["msg"]
        assert f"needs ≈ {format_bytes(estimate)} of working memory" in msg
        assert f"the limit is {format_bytes(estimate - 1)} (DMHUB_JOB_MAX_MEMORY_BYTES)" in msg
        world.app.state.settings = original.model_copy(update={"job_max_memory_bytes": estimate})
        assert comply(world, params)["verdict"] in ("pass", "fail", "not_assessable")
    finally:
        world.app.state.settings = original
