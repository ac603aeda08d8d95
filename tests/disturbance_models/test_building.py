"""Building versions from analyses through the API: a line model evaluated to a time series and analysed
back recovers its lines; variation across three synthetic units gives the hand-computed worst case, margin
and mean + 3σ (calculator and build-from-analyses); statistics and speed-dependent harmonic models from
the demo wheel's analyses."""

from __future__ import annotations

import io
import math
from typing import Any

import numpy as np
import pytest

from dmhub.analyses.results import read_hdf5
from dmhub.demo.wheel_campaign import demo_spec as type_m_like_spec
from tests.disturbance_models.world import (
    World,
    add_equipment,
    add_recording,
    analyse,
    new_model,
    new_version,
    problem_locs,
)

FS = 3000.0


def _build(world: World, model_id: str, body: dict[str, Any]) -> dict[str, Any]:
    r = world.a.post(f"{world.base}/models/{model_id}/build-version", json=body)
    assert r.status_code == 201, r.text
    out: dict[str, Any] = r.json()
    return out


def _arrays(world: World, analysis_id: str) -> Any:
    r = world.a.get(f"{world.base}/analyses/{analysis_id}/data", params={"format": "h5"})
    assert r.status_code == 200
    return read_hdf5(io.BytesIO(r.content))


def test_a_line_model_to_a_time_series_and_back_to_a_line_table_recovers_the_lines(world: World) -> None:
    lines = {
        "Fx": {"unit": "N", "freq_hz": [37.5, 112.25, 260.0], "amplitude": [0.2, 0.05, 0.01]},
        "Mz": {"unit": "N m", "freq_hz": [50.0, 150.0], "amplitude": [0.02, 0.004]},
    }
    reps = [
        {"kind": "line_spectrum", "axis": axis, "amplitude_meaning": "rms", **spec}
        for axis, spec in lines.items()
    ]
    model_id = new_model(world, name="lines there and back")
    version = new_version(world, model_id, {"representations": reps})
    r = world.a.get(
        f"{world.base}/models/{model_id}/versions/{version['id']}/time-series",
        params={"fs_hz": FS, "duration_s": 8.0, "phase_seed": 11},
    )
    assert r.status_code == 200, r.text
    series = r.json()["axes"]
    assert [s["phase_seed"] for s in series] == [11, 12] and all(s["n_samples"] == 24000 for s in series)
    noise = np.random.default_rng(5).normal(scale=1e-5, size=(2, 24000))
    data = np.array([s["data"] for s in series]) + noise
    eq = add_equipment(world, name="line model check", serial="LM-1")
    _, recording = add_recording(
        world,
        equipment_id=eq,
        run_name="model replay",
        data=data,
        names=["Fx", "Mz"],
        units=["N", "N m"],
        fs_hz=FS,
    )
    analysis = analyse(
        world, "lines", {"recording_id": str(recording), "resolution_hz": 0.5, "f_min_hz": 5.0}
    )
    back = new_model(world, name="recovered", equipment_id=eq)
    rebuilt = _build(world, back, {"source": "lines", "analysis_ids": [analysis]})
    assert rebuilt["provenance"]["method"] == "lines"
    assert rebuilt["provenance"]["sources"][0] == {
        "kind": "analysis",
        "id": analysis,
        "sha256": rebuilt["provenance"]["sources"][0]["sha256"],
        "analysis_kind": "lines",
    }
    assert any(
        s["kind"] == "recording" and s["id"] == str(recording) for s in rebuilt["provenance"]["sources"]
    )
    for rep in rebuilt["representations"]:
        want = lines[rep["axis"]]
        assert (
            rep["kind"] == "line_spectrum"
            and rep["amplitude_meaning"] == "rms"
            and rep["unit"] == want["unit"]
        )
        assert len(rep["freq_hz"]) == len(want["freq_hz"]), rep
        assert rep["freq_hz"] == pytest.approx(want["freq_hz"], abs=0.02)
        assert rep["amplitude"] == pytest.approx(want["amplitude"], rel=0.01)


# --- variation across three units ----------------------------------------------------------------------------

UNITS = {"U1": (1.0, 0.5), "U2": (2.0, 0.5), "U3": (4.0, 0.8)}  # 0-p amplitudes at 50 Hz and 100 Hz, per unit


def test_the_variation_calculator_gives_the_hand_computed_values(world: World) -> None:
    # rms amplitudes of the 50 Hz and 100 Hz lines of three units (table 6.3.5-1)
    inputs = [{"freq_hz": [50.0, 100.0], "values": [a, b], "name": n} for n, (a, b) in UNITS.items()]

    def combine(**variation: Any) -> dict[str, Any]:
        body = {
            "basis": "lines",
            "quantity": "line_rms",
            "unit": "N",
            "axis": "Fx",
            "inputs": inputs,
            "variation": variation,
            "tolerance_hz": 0.5,
        }
        r = world.a.post(f"{world.base}/variation", json=body)
        assert r.status_code == 200, r.text
        out: dict[str, Any] = r.json()
        return out

    worst = combine(method="worst-case")
    assert worst["value"] == [4.0, 0.8] and worst["family"] == "worst-case"
    margin = combine(method="margin", factor=1.5, nominal="mean")
    assert margin["value"] == pytest.approx([7 / 3 * 1.5, 0.6 * 1.5], rel=1e-15)
    stat = combine(method="mean+k-sigma", k_sigma=3)
    # σ with 1/(N−1): [1, 2, 4] → sqrt(((4/3)² + (1/3)² + (5/3)²)/2) = sqrt(7/3); [0.5, 0.5, 0.8] → sqrt(0.03)
    assert stat["value"] == pytest.approx(
        [7 / 3 + 3 * math.sqrt(7 / 3), 0.6 + 3 * math.sqrt(0.03)], rel=1e-14
    )
    assert (
        stat["family"] == "statistical" and stat["record"]["k_sigma"] == 3 and stat["record"]["n_inputs"] == 3
    )
    bins = world.a.post(
        f"{world.base}/variation",
        json={
            "basis": "bins",
            "quantity": "psd",
            "unit": "N",
            "inputs": [{"freq_hz": [1.0, 2.0], "values": [a, b]} for a, b in UNITS.values()],
            "variation": {"method": "margin", "percent": 10, "nominal": "worst-case"},
        },
    ).json()
    assert bins["value"] == pytest.approx([4.4, 0.88], rel=1e-15)
    r = world.a.post(
        f"{world.base}/variation",
        json={
            "basis": "lines",
            "quantity": "psd",
            "unit": "N",
            "inputs": inputs,
            "variation": {"method": "worst-case"},
        },
    )
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "quantity"]]
    r = world.a.post(
        f"{world.base}/variation",
        json={
            "basis": "lines",
            "quantity": "line_rms",
            "unit": "N",
            "inputs": inputs[:1],
            "variation": {"method": "mean+k-sigma", "k_sigma": 3},
        },
    )
    assert r.status_code == 422 and "at least 2 inputs" in r.json()["detail"]


@pytest.fixture(scope="module")
def three_units(world: World) -> dict[str, Any]:
    """Three units of one design (serials U1–U3), each run at 3000 rpm: sines at 50 Hz and 100 Hz on Fx
    with the amplitudes of UNITS plus unit-specific noise; a spectrum and a lines analysis of each."""
    t = np.arange(int(8 * FS)) / FS
    spectra, lines, equipment = [], [], []
    for k, (serial, (a50, a100)) in enumerate(UNITS.items()):
        eq = add_equipment(world, name="RW-M unit", serial=serial)
        x = a50 * np.sin(2 * np.pi * 50 * t) + a100 * np.sin(2 * np.pi * 100 * t + 1.0)
        x = x + np.random.default_rng(100 + k).normal(scale=1e-3, size=t.size)
        _, rec = add_recording(
            world,
            equipment_id=eq,
            run_name=f"{serial} 3000 rpm",
            data=x[None, :],
            names=["Fx"],
            units=["N"],
            fs_hz=FS,
            condition={"speed_rpm": 3000, "mode": "constant_speed", "temperature_c": 21.0 + k},
        )
        spectra.append(analyse(world, "spectrum", {"recording_id": str(rec), "phase": False}))
        lines.append(analyse(world, "lines", {"recording_id": str(rec), "f_min_hz": 5.0}))
        equipment.append(eq)
    return {
        "spectra": spectra,
        "lines": lines,
        "model": new_model(world, name="RW-M fleet", equipment_id=equipment[0]),
    }


@pytest.mark.parametrize(
    ("variation", "expected"),
    [
        ({"method": "worst-case"}, lambda x: x.max(axis=0)),
        ({"method": "margin", "factor": 2.0, "nominal": "median"}, lambda x: 2.0 * np.median(x, axis=0)),
        ({"method": "mean+k-sigma", "k_sigma": 3}, lambda x: x.mean(axis=0) + 3 * x.std(axis=0, ddof=1)),
    ],
    ids=["worst-case", "margin", "mean+3sigma"],
)
def test_a_spectrum_envelope_of_three_units_is_the_hand_computed_combination(
    world: World, three_units: dict[str, Any], variation: dict[str, Any], expected: Any
) -> None:
    body = {
        "source": "spectrum",
        "analysis_ids": three_units["spectra"],
        "quantity": "narrowband_rms",
        "variation": variation,
        "f_min_hz": 10,
        "f_max_hz": 200,
    }
    version = _build(world, three_units["model"], body)
    (rep,) = version["representations"]
    assert (
        rep["kind"] == "continuous_spectrum" and rep["form"] == "narrowband_rms" and rep["delta_f_hz"] == 1.0
    )
    assert rep["variation"]["method"] == variation["method"] and rep["variation"]["n_inputs"] == 3
    by_hand = []
    for analysis_id in three_units["spectra"]:
        result = _arrays(world, analysis_id)
        freq = result.axes["freq_hz"].values
        keep = (freq >= 10) & (freq <= 200)
        by_hand.append(result.table("spectrum").array("narrowband_rms").data[0][keep])
    assert rep["freq_hz"] == list(freq[keep])
    assert np.allclose(rep["values"], expected(np.array(by_hand)), rtol=1e-12, atol=0)
    assert version["variation"]["record"]["method"] == variation["method"]
    assert [i["analysis_id"] for i in version["variation"]["inputs"]] == three_units["spectra"]
    assert (
        version["conditions"]["speed_min_rpm"] == 3000 and version["conditions"]["temperature_max_c"] == 23.0
    )


def test_lines_of_three_units_combine_line_by_line(world: World, three_units: dict[str, Any]) -> None:
    body = {"source": "lines", "analysis_ids": three_units["lines"], "variation": {"method": "worst-case"}}
    version = _build(world, three_units["model"], body)
    (rep,) = version["representations"]
    assert rep["freq_hz"] == pytest.approx([50.0, 100.0], abs=0.05)
    # worst-case of the units' rms: 4/√2 and 0.8/√2 (band power of the line, within the estimate's 1 %)
    assert rep["amplitude"] == pytest.approx([4.0 / math.sqrt(2), 0.8 / math.sqrt(2)], rel=0.01)
    assert rep["variation"]["basis"] == "lines" and rep["variation"]["match_tolerance_hz"] == 0.5
    r = world.a.post(
        f"{world.base}/models/{three_units['model']}/build-version",
        json={"source": "lines", "analysis_ids": three_units["lines"]},
    )
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "variation"]]


def test_a_source_of_the_wrong_kind_or_of_another_supplier_is_refused(
    world: World, three_units: dict[str, Any]
) -> None:
    url = f"{world.base}/models/{three_units['model']}/build-version"
    r = world.a.post(url, json={"source": "lines", "analysis_ids": three_units["spectra"][:1]})
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "analysis_ids", 0]]
    assert "is a spectrum result" in r.json()["detail"]
    b = world.clients["supplier_b"]
    assert b.post(url, json={"source": "lines", "analysis_ids": three_units["lines"][:1]}).status_code == 404


# --- statistics and harmonic models of the demo wheel -----------------------------------------------------------


def test_a_statistics_model_holds_the_analysis_values(world: World) -> None:
    analysis = analyse(world, "statistics", {"recording_id": world.rec("2000 rpm"), "moving_window_s": None})
    model_id = new_model(world, name="loss torque variation", item="torque_variation")
    version = _build(
        world, model_id, {"source": "statistics", "analysis_ids": [analysis], "channels": ["Mz"]}
    )
    (rep,) = version["representations"]
    summary = world.a.get(f"{world.base}/analyses/{analysis}").json()["summary"]
    mz = next(c for c in summary["channels"] if c["name"] == "Mz")
    assert rep["kind"] == "statistics" and rep["axis"] == "Mz" and rep["unit"] == "N m"
    for name in ("mean", "three_sigma", "rms", "time_rate_value", "zero_to_peak", "peak_to_peak"):
        assert rep[name] == mz[name]["value"], name
    assert rep["sigma"] == mz["sigma_time"]["value"] and rep["sigma_form"] == "time-series"
    assert version["conditions"]["speed_min_rpm"] == version["conditions"]["speed_max_rpm"] == 2000
    r = world.a.get(f"{world.base}/models/{model_id}/versions/{version['id']}/spectrum")
    assert r.status_code == 422 and "no spectrum" in r.json()["detail"]


def test_a_speed_dependent_harmonic_model_from_the_demo_waterfall(world: World) -> None:
    runs = [world.run_id(f"{rpm} rpm") for rpm in (500, 1000, 1500, 2000, 2500, 3000, 3500, 4000)]
    analysis = analyse(world, "waterfall", {"run_ids": runs, "channels": ["Fx", "Fz"]})
    model_id = new_model(world, name="harmonic model")
    version = _build(
        world, model_id, {"source": "waterfall", "analysis_ids": [analysis], "mode_freq_hz": [140.0, 260.0]}
    )
    reps = {r["axis"]: r for r in version["representations"]}
    assert version["conditions"]["speed_min_rpm"] == pytest.approx(500) and version["conditions"][
        "speed_max_rpm"
    ] == pytest.approx(4000)
    spec = type_m_like_spec()
    fz = reps["Fz"]
    assert fz["kind"] == "harmonic_model" and fz["speed_unit"] == "rad/s" and fz["coefficient_unit"] == "kg m"
    assert fz["speed_min_rad_s"] == pytest.approx(500 * 2 * math.pi / 60)
    table = next(t for t in spec.harmonics if t.component == "Fz")
    # the synthetic wheel's Fz harmonics 1N, 2N, 3N (coefficients 4e-7, 1e-7, 5e-8 kg m) are identified
    for h, c in zip(table.h, table.coefficient, strict=True):
        i = int(np.argmin(np.abs(np.array(fz["h"]) - h)))
        assert fz["h"][i] == pytest.approx(h, abs=0.01)
        assert fz["coefficient"][i] == pytest.approx(c, rel=0.05)
    # the 1N line of Fx is the static imbalance U_s (kg m)
    fx = reps["Fx"]
    i = int(np.argmin(np.abs(np.array(fx["h"]) - 1.0)))
    assert fx["h"][i] == pytest.approx(1.0, abs=0.01)
    assert fx["coefficient"][i] == pytest.approx(spec.static_imbalance_kg_m, rel=0.05)
    details = version["provenance"]["details"]["harmonics"]["Fx"]
    assert all(d["fit_speeds_rpm"] for d in details)
    r = world.a.get(
        f"{world.base}/models/{model_id}/versions/{version['id']}/spectrum",
        params={"quantity": "line_0p", "speed_rpm": 3000, "axis": "Fx"},
    )
    assert r.status_code == 200
    one_n = r.json()["axes"][0]
    k = int(np.argmin(np.abs(np.array(one_n["freq_hz"]) - 50.0)))
    assert one_n["value"][k] == pytest.approx(
        fx["coefficient"][i] * (3000 * 2 * math.pi / 60) ** 2, rel=1e-12
    )


# --- a spectrum per speed from waterfalls of a small synthetic world -------------------------------------------

PER_SPEED_RPM = (1200, 2400, 3600)
PER_SPEED_UNITS = {"PS-1": 1.0, "PS-2": 1.5}  # imbalance scale of each unit


@pytest.fixture(scope="module")
def per_speed_waterfalls(world: World) -> dict[str, Any]:
    """Two units of one design, each run at 1200, 2400 and 3600 rpm for 4 s at 3 kHz: Fx a 1N line of
    amplitude scale·U·Ω² plus noise, Fz noise only; one waterfall analysis per unit."""
    t = np.arange(int(4 * FS)) / FS
    out: dict[str, Any] = {"analyses": [], "runs": [], "equipment": []}
    for k, (serial, scale) in enumerate(PER_SPEED_UNITS.items()):
        eq = add_equipment(world, name="RW-S unit", serial=serial)
        runs = []
        for rpm in PER_SPEED_RPM:
            omega = rpm * 2 * math.pi / 60
            rng = np.random.default_rng(1000 * k + rpm)
            fx = scale * 2e-6 * omega**2 * np.sin(omega * t) + rng.normal(scale=1e-3, size=t.size)
            fz = rng.normal(scale=2e-3, size=t.size)
            run, _ = add_recording(
                world,
                equipment_id=eq,
                run_name=f"{serial} {rpm} rpm",
                data=np.stack([fx, fz]),
                names=["Fx", "Fz"],
                units=["N", "N"],
                fs_hz=FS,
                condition={"speed_rpm": rpm, "mode": "constant_speed", "temperature_c": 20.0},
            )
            runs.append(str(run))
        out["analyses"].append(analyse(world, "waterfall", {"run_ids": runs, "resolution_hz": 1.0}))
        out["runs"].append(runs)
        out["equipment"].append(eq)
    out["model"] = new_model(world, name="RW-S per speed", equipment_id=out["equipment"][0])
    return out


def test_a_per_speed_model_from_a_waterfall_holds_its_rows_exactly(
    world: World, per_speed_waterfalls: dict[str, Any]
) -> None:
    analysis = per_speed_waterfalls["analyses"][0]
    model_id = per_speed_waterfalls["model"]
    version = _build(
        world,
        model_id,
        {"source": "waterfall", "mode": "per_speed", "analysis_ids": [analysis], "f_max_hz": 200},
    )
    reps = {r["axis"]: r for r in version["representations"]}
    assert set(reps) == {"Fx", "Fz"}
    fx = reps["Fx"]
    assert fx["kind"] == "speed_spectrum" and fx["form"] == "narrowband_rms" and fx["delta_f_hz"] == 1.0
    assert fx["unit"] == "N" and fx["sources"] == per_speed_waterfalls["runs"][0] and fx["variation"] is None
    result = _arrays(world, analysis)
    speeds = result.axes["speed_rad_s"].values
    freq = result.axes["freq_hz"].values
    keep = freq <= 200
    nb = result.table("waterfall").array("narrowband_rms").data[result.channel_index("Fx")]
    assert fx["speeds_rad_s"] == list(speeds) and fx["freq_hz"] == list(freq[keep])
    assert fx["values"] == nb[:, keep].tolist()
    # conditions of use: the measured speed range; provenance: the analysis, its recordings and each row's run
    assert version["conditions"]["speed_min_rpm"] == pytest.approx(1200)
    assert version["conditions"]["speed_max_rpm"] == pytest.approx(3600)
    provenance = version["provenance"]
    assert provenance["method"] == "waterfall" and provenance["parameters"]["mode"] == "per_speed"
    assert "detection_snr" not in provenance["parameters"]
    assert provenance["sources"][0]["id"] == analysis
    assert sum(s["kind"] == "recording" for s in provenance["sources"]) == 3
    rows = provenance["details"]["rows"]
    assert [r["speed_rpm"] for r in rows] == pytest.approx(list(PER_SPEED_RPM))
    assert [r["sources"] for r in rows] == [[run] for run in per_speed_waterfalls["runs"][0]]
    # evaluated at a measured speed the model is that waterfall row, bit for bit (through the API)
    url = f"{world.base}/models/{model_id}/versions/{version['id']}/spectrum"
    query = {"quantity": "narrowband_rms", "f_min_hz": 0, "f_max_hz": 200, "delta_f_hz": 1.0, "axis": "Fx"}
    for j, rpm in enumerate(PER_SPEED_RPM):
        got = world.a.get(url, params={**query, "speed_rpm": rpm}).json()["axes"][0]
        assert got["freq_hz"] == list(freq[keep]) and got["value"] == nb[j, keep].tolist()
    # between two speeds: the power average of the neighbouring rows
    got = world.a.get(url, params={**query, "speed_rpm": 3000}).json()["axes"][0]
    w = (3000 - 2400) / 1200
    assert np.allclose(got["value"], np.sqrt((1 - w) * nb[1, keep] ** 2 + w * nb[2, keep] ** 2), rtol=1e-13)
    # the 1N line at 40 Hz (2400 rpm) holds the imbalance force's rms (its power over the window's bins)
    omega = 2400 * 2 * math.pi / 60
    assert math.sqrt(float(np.sum(nb[1, 36:45] ** 2))) == pytest.approx(
        2e-6 * omega**2 / math.sqrt(2), rel=0.02
    )
    r = world.a.get(url, params={**query, "speed_rpm": 600})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "speed_rpm"]]
    assert "(1200 … 3600 rpm)" in r.json()["detail"]
    psd = _build(
        world,
        model_id,
        {
            "source": "waterfall",
            "mode": "per_speed",
            "analysis_ids": [analysis],
            "quantity": "psd",
            "channels": ["Fz"],
        },
    )
    (fz,) = psd["representations"]
    wf_psd = result.table("waterfall").array("psd").data[result.channel_index("Fz")]
    assert fz["form"] == "psd" and fz["delta_f_hz"] is None and fz["values"] == wf_psd.tolist()


def test_per_speed_models_of_two_units_combine_per_speed_and_bin(
    world: World, per_speed_waterfalls: dict[str, Any]
) -> None:
    analyses = per_speed_waterfalls["analyses"]
    body = {
        "source": "waterfall",
        "mode": "per_speed",
        "analysis_ids": analyses,
        "channels": ["Fx"],
        "f_min_hz": 10,
        "f_max_hz": 100,
        "variation": {"method": "worst-case"},
    }
    version = _build(world, per_speed_waterfalls["model"], body)
    (fx,) = version["representations"]
    by_hand = []
    for analysis in analyses:
        result = _arrays(world, analysis)
        freq = result.axes["freq_hz"].values
        keep = (freq >= 10) & (freq <= 100)
        by_hand.append(result.table("waterfall").array("narrowband_rms").data[0][:, keep])
    assert np.array_equal(np.array(fx["values"]), np.maximum(by_hand[0], by_hand[1]))
    assert fx["variation"]["method"] == "worst-case" and fx["variation"]["n_inputs"] == 2
    assert fx["sources"] == [f"{a}; {b}" for a, b in zip(*per_speed_waterfalls["runs"], strict=True)]
    assert [i["analysis_id"] for i in version["variation"]["inputs"]] == analyses
    url = f"{world.base}/models/{per_speed_waterfalls['model']}/build-version"
    r = world.a.post(url, json={k: v for k, v in body.items() if k != "variation"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "variation"]]
    r = world.a.post(url, json={"source": "waterfall", "analysis_ids": analyses})
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "analysis_ids"]]
    assert "mode='per_speed' combines several" in r.json()["detail"]
    r = world.a.post(url, json={**body, "detection_snr": 5.0})
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "detection_snr"]]
    r = world.a.post(url, json={"source": "waterfall", "analysis_ids": analyses[:1], "quantity": "psd"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "quantity"]]
