"""Measured spectra through the API (issue #14 item 1): a UFF of PSDs uploaded to a run is a recording of kind
``spectrum``; the spectrum analysis uses the PSD as measured, a continuous-spectrum model is built from it and
judged by compliance as any model; an FRF recording gives the same jig correction Q as the same file uploaded
to the jig route; consumers that need time samples refuse spectra with a 422 naming the recording."""

from __future__ import annotations

import io
import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest
import pyuff

from dmhub.analyses.results import read_hdf5
from tests.disturbance_models.world import World, analyse, comply, new_model, new_version, world  # noqa: F401
from tests.ingest.conftest import SHARED_UFF, uff58
from tests.measurements.test_jig import FREQ, POINTS, frf_matrix

G = 9.80665


def _run(w: World, name: str) -> str:
    r = w.a.post(
        f"{w.base}/campaigns/{w.campaign.campaign_id}/runs",
        json={"name": name, "condition": {"speed_rpm": 3000, "mode": "constant_speed"}},
    )
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


def _upload(w: World, run_id: str, filename: str, content: bytes) -> Any:
    return w.a.post(f"{w.base}/runs/{run_id}/recordings", params={"filename": filename}, content=content)


def _uff(tmp_path: Path, name: str, sets: list[dict[str, Any]]) -> bytes:
    path = tmp_path / name
    path.unlink(missing_ok=True)
    pyuff.UFF(str(path)).write_sets(sets, mode="add")
    return path.read_bytes()


def _arrays(w: World, analysis_id: str) -> Any:
    r = w.a.get(f"{w.base}/analyses/{analysis_id}/data", params={"format": "h5"})
    assert r.status_code == 200, r.text
    return read_hdf5(io.BytesIO(r.content))


def _build(w: World, model_id: str, body: dict[str, Any]) -> dict[str, Any]:
    r = w.a.post(f"{w.base}/models/{model_id}/build-version", json=body)
    assert r.status_code == 201, r.text
    out: dict[str, Any] = r.json()
    return out


def _psd_sets(f: np.ndarray, shapes: dict[str, np.ndarray]) -> list[dict[str, Any]]:
    return [
        uff58(
            func_type=9,
            rsp_ent_name=name,
            abscissa_spec_data_type=18,
            abscissa_axis_lab="Frequency",
            abscissa_axis_units_lab="Hz",
            abscissa_inc=float(f[1] - f[0]),
            ordinate_spec_data_type=9,
            ordinate_axis_units_lab="N^2/Hz",
            data=values,
        )
        for name, values in shapes.items()
    ]


def test_a_measured_psd_becomes_a_model_judged_by_compliance(world: World, tmp_path: Path) -> None:  # noqa: F811
    f = np.arange(1001) * 0.5  # 0 … 500 Hz, Δf = 0.5 Hz
    rng = np.random.default_rng(1214)
    shapes = {
        "Fx": 1e-4 / (1 + (f / 80.0) ** 2) * (1 + 0.1 * rng.random(f.size)),
        "Fy": np.full(f.size, 4e-6),
    }
    content = _uff(tmp_path, "psd.uff", _psd_sets(f, shapes))
    run_id = _run(world, "measured PSD 3000 rpm")
    r = _upload(world, run_id, "supplier psd.uff", content)
    assert r.status_code == 201, r.text
    rec = r.json()
    assert rec["kind"] == "spectrum" and rec["n_samples"] == 1001 and rec["fs_hz"] == 1000.0
    assert rec["spectrum"]["kind"] == "psd" and rec["spectrum"]["df_hz"] == 0.5 and rec["spectrum"]["uniform"]
    assert [(c["name"], c["unit"], c["quantity"]) for c in rec["channels"]] == [
        ("Fx", "N^2/Hz", "force"),
        ("Fy", "N^2/Hz", "force"),
    ]
    reference = [np.asarray(pyuff.UFF(str(tmp_path / "psd.uff")).read_sets(i)["data"]) for i in range(2)]

    # time-series consumers refuse it, naming the recording and what it holds
    for path in ("preview", "figure"):
        bad = world.a.get(f"{world.base}/recordings/{rec['id']}/{path}")
        assert bad.status_code == 422 and rec["id"] in bad.json()["detail"], bad.text
        assert "measured power spectral densities (1001 lines, 0–500 Hz)" in bad.json()["detail"]
    stats = world.a.post(
        f"{world.base}/jobs", json={"kind": "statistics", "params": {"recording_id": rec["id"]}}
    )
    assert stats.status_code == 422 and "not time series" in stats.json()["detail"], stats.text
    welch = world.a.post(
        f"{world.base}/jobs",
        json={"kind": "spectrum", "params": {"recording_id": rec["id"], "window": "hanning"}},
    )
    assert welch.status_code == 422 and ["body", "params", "window"] in [
        e["loc"] for e in welch.json()["errors"]
    ]

    # the spectrum analysis: the file's PSD as it is, narrowband RMS from its Δf
    analysis_id = analyse(world, "spectrum", {"recording_id": rec["id"]})
    result = _arrays(world, analysis_id)
    table = result.table("spectrum")
    psd = table.array("psd").data
    for i in range(2):
        np.testing.assert_allclose(psd[i], reference[i], rtol=1e-12, atol=0)
    np.testing.assert_allclose(table.array("narrowband_rms").data, np.sqrt(psd * 0.5), rtol=1e-12, atol=0)
    np.testing.assert_array_equal(result.axes["freq_hz"].values, f)
    meta = world.a.get(f"{world.base}/analyses/{analysis_id}").json()
    assert meta["resolved"]["source"].startswith("measured PSD imported from supplier psd.uff")
    rms = meta["summary"]["channels"][1]["rms_total"]["value"]
    assert rms == pytest.approx(np.sqrt(4e-6 * 0.5 * f.size), rel=1e-5)

    # a continuous-spectrum model built from it holds the file's values; compliance judges it exactly
    # as a model written by hand from pyuff's reading of the file
    model_id = new_model(world, name="measured PSD model")
    built = _build(
        world,
        model_id,
        {"source": "spectrum", "analysis_ids": [analysis_id], "quantity": "psd", "f_min_hz": 1.0},
    )
    reps = {rep["axis"]: rep for rep in built["representations"]}
    keep = f >= 1.0
    for i, axis in enumerate(("Fx", "Fy")):
        assert reps[axis]["freq_hz"] == list(f[keep]) and reps[axis]["form"] == "psd"
        np.testing.assert_allclose(reps[axis]["values"], reference[i][keep], rtol=1e-12, atol=0)
    by_hand = [
        {
            "kind": "continuous_spectrum",
            "axis": axis,
            "unit": reps[axis]["unit"],
            "form": "psd",
            "freq_hz": list(f[keep]),
            "values": [float(v) for v in reference[i][keep]],
            "delta_f_hz": reps[axis]["delta_f_hz"],
        }
        for i, axis in enumerate(("Fx", "Fy"))
    ]
    hand = new_version(world, new_model(world, name="the same PSD by hand"), {"representations": by_hand})
    reports = [
        comply(world, {"requirement_set_id": str(world.requirement_set_id), "model_version_id": v["id"]})
        for v in (built, hand)
    ]

    def axes(report: dict[str, Any]) -> list[Any]:
        return [
            {k: a.get(k) for k in ("axis", "verdict", "worst_margin_db", "worst_freq_hz", "counts")}
            for line in report["summary"]["lines"]
            for a in line["axes"]
        ]

    assert axes(reports[0]) == axes(reports[1]) and reports[0]["verdict"] == reports[1]["verdict"]
    assert {a["axis"] for a in axes(reports[0]) if a["verdict"] != "not_assessable"} == {"Fx", "Fy"}


def test_the_real_controller_psd_is_analysed_in_si(world: World) -> None:  # noqa: F811
    path = SHARED_UFF / "sample_dataset58_psd.uff"
    if not path.is_file():
        pytest.skip(f"the shared UFF files are not available at {SHARED_UFF}")
    r = _upload(world, _run(world, "controller PSD"), path.name, path.read_bytes())
    assert r.status_code == 201, r.text
    rec = r.json()
    assert rec["kind"] == "spectrum" and rec["channels"][0]["original_unit"] == "g²/Hz"
    reference = np.asarray(pyuff.UFF(str(path)).read_sets(0)["data"]).real * G**2
    analysis_id = analyse(world, "spectrum", {"recording_id": rec["id"], "phase": False})
    psd = _arrays(world, analysis_id).table("spectrum").array("psd").data[0]
    np.testing.assert_allclose(psd, reference, rtol=1e-12, atol=0)
    model_id = new_model(world, name="controller PSD model")
    built = _build(world, model_id, {"source": "spectrum", "analysis_ids": [analysis_id], "quantity": "psd"})
    (rep,) = built["representations"]
    assert rep["axis"] == "Pilot 1"
    np.testing.assert_allclose(rep["values"], reference, rtol=1e-12, atol=0)
    # the canonical blob is the documented spectrum HDF5
    can = world.a.get(f"{world.base}/recordings/{rec['id']}/canonical")
    with h5py.File(io.BytesIO(can.content)) as h:
        assert h.attrs["dmhub_format"] == "dmhub.spectrum" and h.attrs["kind"] == "psd"
        np.testing.assert_array_equal(h["values"][0], psd)


def _frf_uff(tmp_path: Path, frf: np.ndarray) -> bytes:
    """The FRF set of test_jig, with the unit labels a measured recording needs (N/N, N m/N)."""
    sets = []
    for node in range(4):
        for ref in range(3):
            for out in range(6):
                sets.append(
                    pyuff.prepare_58(
                        func_type=4,
                        rsp_node=100,
                        rsp_dir=out + 1,
                        ref_node=node + 1,
                        ref_dir=ref + 1,
                        x=FREQ,
                        data=frf[:, out, 3 * node + ref],
                        abscissa_spacing=0,
                        abscissa_axis_units_lab="Hz",
                        ordinate_axis_units_lab="N" if out < 3 else "N m",
                        orddenom_axis_units_lab="N",
                        orddenom_spec_data_type=13,
                        id1=f"FRF {out + 1}/{node + 1}:{ref + 1}",
                    )
                )
    path = tmp_path / "frf.uff"
    path.unlink(missing_ok=True)
    pyuff.UFF(str(path)).write_sets(sets, mode="add")
    return path.read_bytes()


def test_an_frf_recording_gives_the_same_jig_correction_as_the_file(world: World, tmp_path: Path) -> None:  # noqa: F811
    frf, d = frf_matrix()
    content = _frf_uff(tmp_path, frf)
    points = json.dumps({str(i + 1): POINTS[i].tolist() for i in range(4)})
    route = f"{world.base}/campaigns/{world.campaign.campaign_id}/jig-corrections"
    from_file = world.a.post(route, params={"filename": "hammer.uff", "points": points}, content=content)
    assert from_file.status_code == 201, from_file.text
    r = _upload(world, _run(world, "hammer test"), "hammer.uff", content)
    assert r.status_code == 201, r.text
    rec = r.json()
    assert rec["kind"] == "frf" and len(rec["channels"]) == 72
    assert rec["channels"][0]["name"] == "FRF 1/1:1" and rec["channels"][3]["unit"] == "N m/N"
    from_rec = world.a.post(route, params={"recording_id": rec["id"], "points": points})
    assert from_rec.status_code == 201, from_rec.text
    assert from_rec.json()["provenance"]["recording_id"] == rec["id"]

    def q(jig: dict[str, Any]) -> np.ndarray:
        data = world.a.get(f"{world.base}/jig-corrections/{jig['id']}/data").content
        with h5py.File(io.BytesIO(data)) as h:
            return np.asarray(h["q"][()])

    np.testing.assert_array_equal(q(from_rec.json()), q(from_file.json()))
    np.testing.assert_allclose(q(from_rec.json()), np.linalg.inv(d), rtol=1e-6, atol=1e-9)
    for key in ("n_points", "n_freq", "f_min_hz", "f_max_hz", "summary", "frf_sha256"):
        assert from_rec.json()[key] == from_file.json()[key], key
    # a time recording or a missing body/recording is refused naming what is wrong
    time_rec = world.rec("3000 rpm")
    bad = world.a.post(route, params={"recording_id": time_rec, "points": points})
    assert bad.status_code == 422 and "holds time series" in bad.json()["detail"], bad.text
    both = world.a.post(route, params={"recording_id": rec["id"], "points": points}, content=content)
    assert both.status_code == 422 and "not both" in both.json()["detail"]
    neither = world.a.post(route, params={"points": points})
    assert neither.status_code == 422 and "filename" in neither.json()["detail"]
    interface = world.a.post(f"{world.base}/recordings/{rec['id']}/interface", json={"method": "kistler"})
    assert interface.status_code == 422
