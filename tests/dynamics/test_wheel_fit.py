"""The ``wheel_fit`` job through the API on a synthetic 13-speed campaign uploaded like a supplier would:
the identified harmonic tables, static and dynamic imbalance against the truth the generator used, the
fitted model at a speed that was never measured, the stored arrays and figure, 422s naming the field and
supplier isolation."""

from __future__ import annotations

import csv
import io
import math
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from dmhub.analyses.defaults import format_bytes
from dmhub.dynamics.kinds.wheel_fit import wheel_fit_working_bytes
from dmhub.science.dynamics.wheel import HarmonicTable
from dmhub.science.synth import (
    BearingGeometry,
    BearingLine,
    StructuralMode,
    SynthWheelRun,
    WheelSynthSpec,
    synth_wheel_campaign,
)
from tests.dynamics.conftest import World, locs, memory_limit, refused, refused_for_memory, run_job

RPM = 2 * math.pi / 60
MODE_HZ = 150.0
FS = 3000.0
SPEEDS_RPM = np.linspace(1000.0, 4000.0, 13)  # h = 3 crosses the 150 Hz mode at 3000 rpm
U_S, U_D = 5e-6, 8e-7
RADIAL = (("Fx", "N"), ("Fy", "N"), ("Mx", "N m"), ("My", "N m"))


def _truth_spec() -> WheelSynthSpec:
    return WheelSynthSpec(
        harmonics=(
            HarmonicTable("Fx", "N", h=np.array([2.0, 3.0, 4.7]), coefficient=np.array([3e-7, 1.5e-7, 8e-8])),
            HarmonicTable("Fy", "N", h=np.array([2.0, 3.0, 4.7]), coefficient=np.array([3e-7, 1.5e-7, 8e-8])),
            HarmonicTable("Mx", "N m", h=np.array([2.0, 3.3]), coefficient=np.array([6e-8, 3e-8])),
            HarmonicTable("My", "N m", h=np.array([2.0, 3.3]), coefficient=np.array([6e-8, 3e-8])),
        ),
        static_imbalance_kg_m=U_S,
        dynamic_imbalance_kg_m2=U_D,
        bearing=BearingGeometry(7.144e-3, 35e-3, math.radians(15.0), 11),
        bearing_lines=(BearingLine("cage", {"Fx": 4e-7, "Fy": 4e-7, "Mx": 5e-8, "My": 5e-8}),),
        structural_modes=(StructuralMode(MODE_HZ, 0.005, peak_gain=5.0),),
        sensor_noise_rms=(1e-3, 1e-3, 1e-3, 1e-4, 1e-4, 1e-4),
        broadband_rms=(2e-3, 2e-3, 2e-3, 2e-4, 2e-4, 2e-4),
    )


def _npz(run: SynthWheelRun) -> bytes:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "run.npz"
        np.savez(
            path,
            data=run.data,
            channel_names=np.array(run.channels),
            units=np.array(run.units),
            fs_hz=np.array(run.fs_hz),
        )
        return path.read_bytes()


@pytest.fixture(scope="module")
def campaign(world: World) -> dict[str, Any]:
    """A wheel of supplier A with 13 constant-speed runs uploaded through the API, their waterfall analysis
    and the wheel_fit result made from it."""
    a = world.a
    eq = a.post(
        f"{world.base}/equipment",
        json={
            "kind": "reaction_wheel",
            "name": "Synthetic RW",
            "properties": {"kind": "wheel", "speed_min_rpm": -6000, "speed_max_rpm": 6000},
        },
    )
    assert eq.status_code == 201, eq.text
    camp = a.post(
        f"{world.base}/equipment/{eq.json()['id']}/campaigns",
        json={"name": "waterfall campaign", "date": "2026-12-01", "method": "dynamometer_6axis"},
    )
    assert camp.status_code == 201, camp.text
    runs = synth_wheel_campaign(_truth_spec(), SPEEDS_RPM * RPM, fs_hz=FS, duration_s=8.0, seed=7)
    run_ids = []
    for speed, run in zip(SPEEDS_RPM, runs, strict=True):
        r = a.post(
            f"{world.base}/campaigns/{camp.json()['id']}/runs",
            json={
                "name": f"{speed:.0f} rpm",
                "condition": {"speed_rpm": float(speed), "mode": "constant_speed"},
            },
        )
        assert r.status_code == 201, r.text
        run_ids.append(r.json()["id"])
        up = a.post(
            f"{world.base}/runs/{run_ids[-1]}/recordings",
            params={"filename": f"run-{speed:.0f}.npz"},
            content=_npz(run),
            headers={"content-type": "application/octet-stream"},
        )
        assert up.status_code == 201, up.text
    waterfall = run_job(
        a, world, "waterfall", {"run_ids": run_ids, "segment_s": 2.0, "window": "hanning", "overlap": 0.5}
    )
    fit = run_job(
        a,
        world,
        "wheel_fit",
        {
            "waterfall_analysis_id": waterfall["result"]["analysis_id"],
            "mode_freq_hz": [MODE_HZ],
            "mode_tolerance": 0.15,
        },
    )
    result = a.get(f"{world.base}/dynamics/results/{fit['result']['dynamics_result_id']}")
    assert result.status_code == 200, result.text
    return {
        "equipment_id": eq.json()["id"],
        "run_ids": run_ids,
        "runs": runs,
        "waterfall_id": waterfall["result"]["analysis_id"],
        "fit_job": fit,
        "result": result.json(),
    }


def _component(result: dict[str, Any], name: str) -> dict[str, Any]:
    return next(c for c in result["summary"]["components"] if c["name"] == name)


@pytest.mark.parametrize(("component", "unit"), RADIAL)
def test_wheel_fit_recovers_the_generators_harmonic_tables(
    campaign: dict[str, Any], component: str, unit: str
) -> None:
    truth = campaign["runs"][0].truth_for(component)  # imbalance (h = 1), harmonics and the cage line
    fitted = _component(campaign["result"], component)
    assert fitted["unit"] == unit
    assert fitted["coefficient_unit"] == ("kg m" if unit == "N" else "kg m^2")
    assert fitted["coefficient_unit_hz"] == ("N/Hz^2" if unit == "N" else "N m/Hz^2")
    harmonics = fitted["harmonics"]
    assert len(harmonics) == truth.h.size, [h["h"] for h in harmonics]  # nothing missed, nothing spurious
    h_fit = np.array([h["h"] for h in harmonics])
    for h_true, c_true in zip(truth.h, truth.coefficient, strict=True):
        entry = harmonics[int(np.argmin(np.abs(h_fit - h_true)))]
        assert abs(entry["h"] - h_true) < 0.005
        assert entry["coefficient"]["value"] == pytest.approx(c_true, rel=0.03)
        assert entry["coefficient"]["unit"] == fitted["coefficient_unit"]
        # the same C for the speed in Hz is (2π)² larger (Masterson's thesis convention)
        assert entry["coefficient_per_hz2"]["value"] == pytest.approx(
            entry["coefficient"]["value"] * (2 * math.pi) ** 2
        )
    if unit == "N":  # h = 3 sits on the 150 Hz mode at 3000 rpm: that run is left out of its amplitude fit
        third = harmonics[int(np.argmin(np.abs(h_fit - 3.0)))]
        assert any(abs(s - 3000.0) < 1e-6 for s in third["excluded_speeds_rpm"])
        near = np.abs(3.0 * SPEEDS_RPM / 60.0 - MODE_HZ) <= 0.15 * MODE_HZ  # 2750, 3000, 3250 rpm
        assert third["excluded_speeds_rpm"] == pytest.approx(list(SPEEDS_RPM[near]))
        assert len(third["fit_speeds_rpm"]) == len(SPEEDS_RPM) - int(np.count_nonzero(near))
    rep = fitted["representation"]
    assert rep["kind"] == "harmonic_model" and rep["coefficient_unit"] == fitted["coefficient_unit"]
    assert rep["speed_min_rad_s"] == pytest.approx(1000.0 * RPM) and rep["speed_max_rad_s"] == pytest.approx(
        4000.0 * RPM
    )


def test_wheel_fit_imbalance_in_si_and_g_cm(campaign: dict[str, Any]) -> None:
    imbalance = campaign["result"]["summary"]["imbalance"]
    static, dynamic = imbalance["static"], imbalance["dynamic"]
    assert static["kg_m"] == pytest.approx(U_S, rel=0.02)
    assert static["g_cm"] == pytest.approx(static["kg_m"] * 1e5, rel=1e-12)  # 0.5 g·cm
    assert dynamic["kg_m2"] == pytest.approx(U_D, rel=0.02)
    assert dynamic["g_cm2"] == pytest.approx(dynamic["kg_m2"] * 1e7, rel=1e-12)  # 8 g·cm²
    assert static["components"] == ["Fx", "Fy"] and dynamic["components"] == ["Mx", "My"]
    assert static["n_points"] == 2 * len(SPEEDS_RPM)  # the 1N line never meets the 150 Hz mode here
    for name in ("Fx", "Fy"):
        assert static["per_component"][name]["kg_m"] == pytest.approx(U_S, rel=0.03)


def test_the_fitted_model_predicts_an_unmeasured_speed(world: World, campaign: dict[str, Any]) -> None:
    result_id = campaign["result"]["id"]
    speed_rpm = 2777.0  # between the 2750 and 3000 rpm runs
    for component, _ in RADIAL:
        r = world.a.get(
            f"{world.base}/dynamics/results/{result_id}/lines",
            params={"component": component, "speed_rpm": speed_rpm},
        )
        assert r.status_code == 200, r.text
        body = r.json()
        assert body["speed_rpm"] == pytest.approx(speed_rpm) and body["quantity"] == "line_0p"
        truth = (
            campaign["runs"][0].truth_for(component).line_spectrum(speed_rpm * RPM)
        )  # the generator's lines
        got_f = np.array([line["freq_hz"] for line in body["lines"]])
        got_a = np.array([line["amplitude"] for line in body["lines"]])
        assert got_f.size == truth.freq_hz.size
        for f_true, a_true in zip(truth.freq_hz, truth.amplitude, strict=True):
            i = int(np.argmin(np.abs(got_f - f_true)))
            assert got_f[i] == pytest.approx(f_true, abs=0.005 * speed_rpm / 60)  # |Δh| < 0.005
            assert got_a[i] == pytest.approx(a_true, rel=0.03)
    # outside the measured range only on request
    far = world.a.get(
        f"{world.base}/dynamics/results/{result_id}/lines", params={"component": "Fx", "speed_rpm": 5000}
    )
    assert far.status_code == 422 and far.json()["errors"][0]["loc"] == ["query", "speed_rpm"]
    ok = world.a.get(
        f"{world.base}/dynamics/results/{result_id}/lines",
        params={"component": "Fx", "speed_rpm": 5000, "extrapolate": "true", "quantity": "line_rms"},
    )
    assert ok.status_code == 200 and ok.json()["unit"] == "N rms"
    bad = world.a.get(
        f"{world.base}/dynamics/results/{result_id}/lines", params={"component": "Tx", "speed_rpm": 2000}
    )
    assert bad.status_code == 422 and bad.json()["errors"][0]["loc"] == ["query", "component"]


def test_wheel_fit_provenance_arrays_and_figure(world: World, campaign: dict[str, Any]) -> None:
    result = campaign["result"]
    assert result["kind"] == "wheel_fit" and result["equipment_id"] == campaign["equipment_id"]
    assert result["inputs"][0]["kind"] == "analysis" and result["inputs"][0]["id"] == campaign["waterfall_id"]
    assert result["job_id"] == campaign["fit_job"]["id"]
    assert set(result["tables"]) == {"harmonics", "fit_points", "imbalance_lines"}
    assert result["resolved"]["speeds_rpm"] == pytest.approx(list(SPEEDS_RPM))
    r = world.a.get(
        f"{world.base}/dynamics/results/{result['id']}/data", params={"format": "csv", "table": "harmonics"}
    )
    assert r.status_code == 200, r.text
    rows = list(csv.DictReader(io.StringIO(r.text)))
    fx = [row for row in rows if row["component"] == "Fx"]
    assert len(fx) == len(_component(result, "Fx")["harmonics"])
    assert {row["coefficient_unit"] for row in fx} == {"kg m"}
    h5 = world.a.get(f"{world.base}/dynamics/results/{result['id']}/data")
    assert h5.status_code == 200 and h5.headers["etag"] == f'"{result["result_sha256"]}"'
    fig = world.a.get(f"{world.base}/dynamics/results/{result['id']}/figure", params={"component": "Mx"})
    assert fig.status_code == 200, fig.text
    figure = fig.json()
    assert figure["layout"]["meta"]["kind"] == "wheel-fit" and figure["layout"]["yaxis"]["type"] == "log"
    roles = [t["meta"]["role"] for t in figure["data"]]
    assert roles.count("fit-curve") == len(_component(result, "Mx")["harmonics"])
    listed = world.a.get(f"{world.base}/dynamics/results", params={"kind": "wheel_fit"})
    assert listed.status_code == 200 and result["id"] in [x["id"] for x in listed.json()["items"]]


def test_wheel_fit_from_the_runs_computes_the_same_waterfall(world: World, campaign: dict[str, Any]) -> None:
    job = run_job(
        world.a,
        world,
        "wheel_fit",
        {
            "run_ids": campaign["run_ids"],
            "components": ["Fx", "Mx"],
            "segment_s": 2.0,
            "window": "hanning",
            "overlap": 0.5,
            "mode_freq_hz": [MODE_HZ],
            "mode_tolerance": 0.15,
        },
    )
    result = world.a.get(f"{world.base}/dynamics/results/{job['result']['dynamics_result_id']}").json()
    assert [c["name"] for c in result["summary"]["components"]] == ["Fx", "Mx"]
    assert {i["kind"] for i in result["inputs"]} == {"recording"} and len(result["inputs"]) == len(SPEEDS_RPM)
    for name in ("Fx", "Mx"):
        same = _component(campaign["result"], name)["harmonics"]
        again = _component(result, name)["harmonics"]
        assert [h["h"] for h in again] == pytest.approx([h["h"] for h in same], rel=1e-12)
        assert [h["coefficient"]["value"] for h in again] == pytest.approx(
            [h["coefficient"]["value"] for h in same], rel=1e-9
        )
    assert result["summary"]["imbalance"]["static"]["components"] == ["Fx"]


def test_wheel_fit_422s_name_the_field(world: World, campaign: dict[str, Any]) -> None:
    wid = campaign["waterfall_id"]
    p = refused(world.a, world, "wheel_fit", {"waterfall_analysis_id": wid, "components": ["Fx", "Tx"]})
    assert locs(p) == [["body", "params", "components", 1]]
    p = refused(world.a, world, "wheel_fit", {"waterfall_analysis_id": wid, "mode_tolerance": 1.5})
    assert locs(p) == [["body", "params", "mode_tolerance"]]
    p = refused(world.a, world, "wheel_fit", {"waterfall_analysis_id": wid, "min_runs": 20})
    assert locs(p) == [["body", "params", "min_runs"]]
    p = refused(world.a, world, "wheel_fit", {"waterfall_analysis_id": wid, "segment_s": 2.0})
    assert "apply to run_ids only" in p["errors"][0]["msg"]
    p = refused(world.a, world, "wheel_fit", {"waterfall_analysis_id": wid, "run_ids": campaign["run_ids"]})
    assert "give waterfall_analysis_id" in p["errors"][0]["msg"]
    p = refused(world.a, world, "wheel_fit", {"waterfall_analysis_id": wid, "line_half_width_bins": 30})
    assert "floor_half_width_bins=25 must exceed" in p["errors"][0]["msg"]
    p = refused(world.a, world, "wheel_fit", {"waterfall_analysis_id": wid, "sneaky": 1})
    assert locs(p) == [["body", "params", "sneaky"]]
    ids = campaign["run_ids"]
    p = refused(world.a, world, "wheel_fit", {"run_ids": [ids[0], ids[1], ids[2], ids[0]]})
    assert locs(p) == [["body", "params", "run_ids", 3]]
    p = refused(world.a, world, "wheel_fit", {"run_ids": ids[:3], "segment_samples": 10**7})
    assert locs(p) == [["body", "params", "segment_samples"]]


def test_suppliers_see_only_their_own_fits(world: World, campaign: dict[str, Any]) -> None:
    b = world.clients["supplier_b"]
    result_id = campaign["result"]["id"]
    assert b.get(f"{world.base}/dynamics/results/{result_id}").status_code == 404
    assert (
        b.get(
            f"{world.base}/dynamics/results/{result_id}/lines", params={"component": "Fx", "speed_rpm": 2000}
        ).status_code
        == 404
    )
    assert result_id not in [x["id"] for x in b.get(f"{world.base}/dynamics/results").json()["items"]]
    # another organisation's waterfall is refused exactly like one that does not exist
    p = refused(b, world, "wheel_fit", {"waterfall_analysis_id": campaign["waterfall_id"]})
    assert locs(p) == [["body", "params", "waterfall_analysis_id"]]
    p = refused(b, world, "wheel_fit", {"run_ids": campaign["run_ids"][:3]})
    assert locs(p) == [
        ["body", "params", "run_ids", 0],
        ["body", "params", "run_ids", 1],
        ["body", "params", "run_ids", 2],
    ]
    reviewer = world.clients["reviewer"]
    assert reviewer.get(f"{world.base}/dynamics/results/{result_id}").status_code == 200


def test_a_fit_beyond_the_memory_limit_is_refused_and_one_within_runs(
    world: World, campaign: dict[str, Any]
) -> None:
    """Issue #15: a fit of a stored waterfall needs its PSD and narrowband RMS of every channel read, the
    fitted components' PSD and the fit's matrices (wheel_fit_working_bytes); one byte below that the
    request is refused naming the analysis, the size and the limit, at that limit it runs."""
    wid = campaign["waterfall_id"]
    analysis = world.a.get(f"{world.base}/analyses/{wid}").json()
    n_freq = analysis["summary"]["grid"]["nfft"] // 2 + 1
    estimate = wheel_fit_working_bytes(
        n_read=len(analysis["resolved"]["channels"]),
        n_components=2,
        n_speeds=analysis["summary"]["n_rows"],
        n_freq=n_freq,
    )
    params = {"waterfall_analysis_id": wid, "components": ["Fx", "Mx"], "mode_freq_hz": [MODE_HZ]}
    with memory_limit(world, estimate - 1):
        p = refused(world.a, world, "wheel_fit", params)
        msg = refused_for_memory(p, ["waterfall_analysis_id"], format_bytes(estimate - 1))
        assert (
            f"needs ≈ {format_bytes(estimate)} of working memory" in msg and f"× {n_freq} frequencies" in msg
        )
    with memory_limit(world, estimate):
        run_job(world.a, world, "wheel_fit", params)
