"""Phases and cross spectra through the API (issue #20 item 4): a seeded waterfall campaign with known
harmonic phases gives a harmonic model with those phases (φ_h − h·φ_1) in every export; a spectrum with
``cross_spectra`` gives a continuous model carrying the cross-spectral matrix — Hermitian and positive
semi-definite per bin, its diagonal the model's PSDs, y = 2·x(t − τ) read back as |S_xy| = 2 S_xx and
phase −2πfτ — exported in JSON (import round trip bit-exact), CSV, MAT and HDF5."""

from __future__ import annotations

import csv
import io
import json
import math
from typing import Any

import h5py
import jsonschema_rs
import numpy as np
import pytest
import scipy.io

from dmhub.analyses.results import read_hdf5
from dmhub.science.lines import wrap_phase
from tests.disturbance_models.world import (
    World,
    add_equipment,
    add_recording,
    analyse,
    new_model,
    problem_locs,
)

FS = 3000.0
SPEEDS_RPM = (1200, 1800, 2400, 3000, 3600)
#: C_h [kg m] and phase φ_h [rad] of Fx = Σ C_h Ω² sin(h Ω t + φ_h); the runs start at random shaft angles
HARMONICS = {1: (2e-6, 0.7), 2: (1e-6, -1.2), 3: (0.5e-6, 2.5)}
#: the model's phases: φ_h − h·φ_1 (the 1N line is the reference)
EXPECTED = {h: float(wrap_phase(phi - h * HARMONICS[1][1])) for h, (_, phi) in HARMONICS.items()}
#: the actual speed differs from the runs' stated speed: the phase fit finds f_1 itself
SPEED_ERROR = 1.002


def _build(world: World, model_id: str, body: dict[str, Any]) -> dict[str, Any]:
    r = world.a.post(f"{world.base}/models/{model_id}/build-version", json=body)
    assert r.status_code == 201, r.text
    out: dict[str, Any] = r.json()
    return out


def _result(world: World, analysis_id: str) -> Any:
    r = world.a.get(f"{world.base}/analyses/{analysis_id}/data", params={"format": "h5"})
    assert r.status_code == 200
    return read_hdf5(io.BytesIO(r.content))


def _export(world: World, model_id: str, version_id: str, **params: str) -> bytes:
    r = world.a.get(f"{world.base}/models/{model_id}/versions/{version_id}/export", params=params)
    assert r.status_code == 200, r.text
    return r.content


# --- harmonic phases from a waterfall ----------------------------------------------------------------------


@pytest.fixture(scope="module")
def phase_campaign(world: World) -> dict[str, Any]:
    """Five constant-speed runs of 4 s at 3 kHz, each starting at a random shaft angle; Fx the three
    harmonics of HARMONICS plus white noise σ = 1 mN (phase σ per run ≈ 1e-3 rad), Fz noise only."""
    t = np.arange(int(4 * FS)) / FS
    eq = add_equipment(world, name="RW-P unit", serial="P-1")
    runs = []
    for rpm in SPEEDS_RPM:
        omega = rpm * 2 * math.pi / 60 * SPEED_ERROR
        rng = np.random.default_rng(rpm)
        start = rng.uniform(0, 2 * math.pi)  # shaft angle at the first sample
        fx = sum(c * omega**2 * np.sin(h * (omega * t + start) + phi) for h, (c, phi) in HARMONICS.items())
        fx = fx + rng.normal(scale=1e-3, size=t.size)
        fz = rng.normal(scale=1e-3, size=t.size)
        run, _ = add_recording(
            world,
            equipment_id=eq,
            run_name=f"P {rpm} rpm",
            data=np.stack([fx, fz]),
            names=["Fx", "Fz"],
            units=["N", "N"],
            fs_hz=FS,
            condition={"speed_rpm": rpm, "mode": "constant_speed", "temperature_c": 20.0},
        )
        runs.append(str(run))
    analysis = analyse(world, "waterfall", {"run_ids": runs, "resolution_hz": 1.0, "n_harmonics": 4})
    return {"analysis": analysis, "model": new_model(world, name="RW-P harmonics", equipment_id=eq)}


def test_the_waterfall_stores_each_runs_phases_against_the_1n_line(
    world: World, phase_campaign: dict[str, Any]
) -> None:
    result = _result(world, phase_campaign["analysis"])
    table = result.table("harmonic_phases")
    assert list(result.axes["harmonic"].values) == [1.0, 2.0, 3.0, 4.0]
    fx = result.channel_index("Fx")
    rel = table.array("relative_phase_rad").data[fx]
    std = table.array("relative_phase_std_rad").data[fx]
    for h in (2, 3):
        error = wrap_phase(rel[:, h - 1] - EXPECTED[h])
        assert np.all(np.abs(error) <= 5 * std[:, h - 1] + 1e-3), (h, error, std[:, h - 1])
        assert np.all(std[:, h - 1] < 0.01)
    np.testing.assert_array_equal(rel[:, 0], 0.0)
    # the fitted f_1 is the actual speed, not the stated one
    f1 = result.table("rows").array("phase_fundamental_hz").data
    np.testing.assert_allclose(f1, np.array(SPEEDS_RPM) / 60 * SPEED_ERROR, rtol=2e-5)
    # 4N is not in the signal: no phase; Fz is noise: no phase at all
    assert np.all(np.isnan(rel[:, 3]))
    assert np.all(np.isnan(table.array("relative_phase_rad").data[result.channel_index("Fz")]))


def test_a_harmonic_model_from_the_waterfall_carries_the_phases_in_every_export(
    world: World, phase_campaign: dict[str, Any]
) -> None:
    version = _build(
        world, phase_campaign["model"], {"source": "waterfall", "analysis_ids": [phase_campaign["analysis"]]}
    )
    (fx,) = [r for r in version["representations"] if r["axis"] == "Fx"]
    assert [round(h) for h in fx["h"]] == [1, 2, 3]
    expected = [EXPECTED[round(h)] for h in fx["h"]]
    # tolerance 0.01 rad: the per-run σ is ≈ 1e-3 rad, the mean over five speeds ≈ 5e-4 rad
    assert np.max(np.abs(wrap_phase(np.array(fx["phase_rad"]) - expected))) < 0.01
    details = version["provenance"]["details"]["phases"]["Fx"]
    assert details["stored"] is True
    assert all(d["n_speeds"] == 5 and d["spread_rad"] < 0.01 for d in details["harmonics"])
    model_id, version_id = phase_campaign["model"], version["id"]
    doc = json.loads(_export(world, model_id, version_id, format="json"))
    assert next(r for r in doc["representations"] if r["axis"] == "Fx")["phase_rad"] == fx["phase_rad"]
    # the document says what the phases are relative to, and validates against the published schema
    phases = {p["axis"]: p for p in doc["phases"]}
    assert phases["Fx"]["phase"] == "given" and "1N" in phases["Fx"]["reference"]
    schema = world.a.get("/api/v1/schemas/disturbance-model-1.json").json()
    assert jsonschema_rs.Draft202012Validator(schema).is_valid(doc)
    # the one CSV carries them in its phase_rad column; NASTRAN's TP tables as φ − 90° (checked there)
    table = np.genfromtxt(
        io.BytesIO(_export(world, model_id, version_id, format="csv")), names=True, delimiter=","
    )
    index = [r["axis"] for r in doc["representations"]].index("Fx")
    mine = table[(table["axis_index"] == index) & np.isfinite(table["h"])]
    assert mine["phase_rad"].tolist() == fx["phase_rad"]
    rows = list(
        csv.reader(io.StringIO(_export(world, model_id, version_id, format="csv", axis="Fx").decode()))
    )
    header = next(r for r in rows if r and not r[0].startswith("#"))
    body = rows[rows.index(header) + 1 :]
    assert [float(r[header.index("phase_rad")]) for r in body] == fx["phase_rad"]
    mat = scipy.io.loadmat(io.BytesIO(_export(world, model_id, version_id, format="mat")))
    reps = mat["representations"].ravel()
    fx_mat = next(r for r in reps if str(r["axis"][0, 0][0]) == "Fx")
    np.testing.assert_array_equal(fx_mat["phase_rad"][0, 0].ravel(), fx["phase_rad"])
    with h5py.File(io.BytesIO(_export(world, model_id, version_id, format="h5")), "r") as f:
        group = next(g for name, g in f["representations"].items() if name.endswith("_Fx"))
        np.testing.assert_array_equal(group["phase_rad"][()], fx["phase_rad"])


def test_phases_inconsistent_over_the_speeds_are_not_stored(
    world: World, phase_campaign: dict[str, Any]
) -> None:
    # a spread limit below the measured scatter: the harmonics are refused, so the table has no phases
    version = _build(
        world,
        phase_campaign["model"],
        {"source": "waterfall", "analysis_ids": [phase_campaign["analysis"]], "phase_max_spread_rad": 1e-9},
    )
    (fx,) = [r for r in version["representations"] if r["axis"] == "Fx"]
    assert fx["phase_rad"] is None
    details = version["provenance"]["details"]["phases"]["Fx"]
    assert details["stored"] is False and "inconsistent" in details["harmonics"][1]["reason"]
    # the export says why there is none: the build's own reason
    doc = json.loads(_export(world, phase_campaign["model"], version["id"], format="json"))
    entry = next(p for p in doc["phases"] if p["axis"] == "Fx")
    assert entry["phase"] == "none" and entry["reason"] == details["reason"]


# --- cross-spectral matrix ----------------------------------------------------------------------------------

DELAY = 3  # samples


@pytest.fixture(scope="module")
def cross_units(world: World) -> dict[str, Any]:
    """Two units, 8 s at 3 kHz: Fx white noise, Fy = 2·Fx delayed by 3 samples, Fz independent noise;
    unit 2 is 1.5 × unit 1. One spectrum analysis (1 Hz, cross_spectra) per unit."""
    out: dict[str, Any] = {"analyses": [], "equipment": []}
    n = int(8 * FS)
    for k, scale in enumerate((1.0, 1.5)):
        eq = add_equipment(world, name="CS unit", serial=f"CS-{k + 1}")
        rng = np.random.default_rng(40 + k)
        x = rng.normal(scale=0.01, size=n + DELAY)
        fx = scale * x[DELAY:]
        fy = 2 * scale * x[:n]  # y(t) = 2 x(t − τ)
        fz = rng.normal(scale=0.02, size=n)
        _, rec = add_recording(
            world,
            equipment_id=eq,
            run_name=f"CS-{k + 1} operating",
            data=np.stack([fx, fy, fz]),
            names=["Fx", "Fy", "Fz"],
            units=["N", "N", "N"],
            fs_hz=FS,
            condition={"mode": "operating"},
        )
        out["analyses"].append(
            analyse(
                world, "spectrum", {"recording_id": str(rec), "resolution_hz": 1.0, "cross_spectra": True}
            )
        )
        out["equipment"].append(eq)
    out["model"] = new_model(world, name="CS continuous", equipment_id=out["equipment"][0])
    return out


def _matrix(raw: dict[str, Any]) -> np.ndarray:
    return np.asarray(raw["real"]) + 1j * np.asarray(raw["imag"])


def _stored(world: World, model_id: str, version_id: str) -> dict[str, Any]:
    doc = json.loads(_export(world, model_id, version_id, format="json"))
    out: dict[str, Any] = doc["cross_spectra"]
    return out


def test_the_spectrum_result_holds_the_matrix_whose_diagonal_is_the_psd(
    world: World, cross_units: dict[str, Any]
) -> None:
    result = _result(world, cross_units["analyses"][0])
    csd = result.table("cross_spectra").array("csd").data
    psd = result.table("spectrum").array("psd").data
    assert csd.shape == (psd.shape[1], 3, 3)
    np.testing.assert_allclose(np.real(np.diagonal(csd, axis1=1, axis2=2)).T, psd, rtol=1e-12, atol=0)


def test_a_continuous_model_stores_the_matrix_on_its_own_psds(
    world: World, cross_units: dict[str, Any]
) -> None:
    version = _build(
        world,
        cross_units["model"],
        {"source": "spectrum", "analysis_ids": cross_units["analyses"][:1], "f_min_hz": 1, "f_max_hz": 1400},
    )
    summary = version["cross_spectra"]
    assert summary["channels"] == ["Fx", "Fy", "Fz"] and summary["units"] == ["N", "N", "N"]
    raw = _stored(world, cross_units["model"], version["id"])
    s = _matrix(raw)
    freq = np.asarray(raw["freq_hz"])
    assert summary["n_freq"] == freq.size and summary["f_min_hz"] == 1.0
    # Hermitian and positive semi-definite in every bin
    np.testing.assert_allclose(s, np.conj(np.swapaxes(s, 1, 2)), rtol=0, atol=1e-15 * np.abs(s).max())
    eig = np.linalg.eigvalsh(s)
    assert np.all(eig[:, 0] >= -1e-12 * eig[:, -1])
    # the diagonal is the model's PSD
    for i, rep in enumerate(version["representations"]):
        np.testing.assert_allclose(np.real(s[:, i, i]), rep["values"], rtol=1e-12, atol=0)
    # y = 2·x(t − τ): |S_xy| = 2 S_xx and arg S_xy = −2π f τ (Hann leakage across the delay: O(τ/n) = 0.1 %)
    band = freq <= 1000
    ratio = np.abs(s[band, 0, 1]) / np.real(s[band, 0, 0])
    np.testing.assert_allclose(ratio, 2.0, rtol=5e-3)
    phase = np.angle(s[band, 0, 1])
    np.testing.assert_allclose(wrap_phase(phase + 2 * np.pi * freq[band] * DELAY / FS), 0.0, atol=5e-3)


def test_two_units_give_the_mean_matrix_rescaled_to_the_worst_case_psds(
    world: World, cross_units: dict[str, Any]
) -> None:
    version = _build(
        world,
        cross_units["model"],
        {
            "source": "spectrum",
            "analysis_ids": cross_units["analyses"],
            "variation": {"method": "worst-case"},
            "cross_spectra": True,
        },
    )
    raw = _stored(world, cross_units["model"], version["id"])
    s = _matrix(raw)
    assert raw["n_averaged"] == 2 and "mean over 2 analyses" in raw["rule"]
    for i, rep in enumerate(version["representations"]):
        np.testing.assert_allclose(np.real(s[:, i, i]), rep["values"], rtol=1e-12, atol=0)
    # the coherence is the mean matrix's: Fx–Fy fully coherent, Fz not
    d = np.real(np.diagonal(s, axis1=1, axis2=2))
    coherence = np.abs(s[1:, 0, 1]) ** 2 / (d[1:, 0] * d[1:, 1])
    assert np.median(coherence) > 0.99
    assert np.median(np.abs(s[1:, 0, 2]) ** 2 / (d[1:, 0] * d[1:, 2])) < 0.1


def test_the_matrix_round_trips_through_every_export(world: World, cross_units: dict[str, Any]) -> None:
    model_id = cross_units["model"]
    version = _build(
        world, model_id, {"source": "spectrum", "analysis_ids": cross_units["analyses"][:1], "f_max_hz": 40}
    )
    vid = version["id"]
    raw = _stored(world, model_id, vid)
    s = _matrix(raw)
    # JSON: import → the same matrix, bit for bit, and the same content hash
    doc = json.loads(_export(world, model_id, vid, format="json"))
    r = world.a.post(f"{world.base}/models/{model_id}/import-version", json=doc)
    assert r.status_code == 201, r.text
    again = r.json()
    assert again["content_sha256"] == version["content_sha256"]
    assert _stored(world, model_id, again["id"]) == raw
    # the PSD axes' phases are relative, in the matrix
    assert {p["axis"]: p["phase"] for p in doc["phases"]} == {a: "relative" for a in raw["channels"]}
    # CSV: long, every (f, i, j), floats that read back exactly, with the unit and the derived phase
    text = _export(world, model_id, vid, format="csv", table="cross_spectra").decode()
    rows = list(csv.reader(io.StringIO(text)))
    header = next(r for r in rows if r and not r[0].startswith("#"))
    assert header == ["frequency_hz", "axis_i", "axis_j", "re", "im", "unit", "phase_rad", "coherence"]
    body = rows[rows.index(header) + 1 :]
    assert len(body) == len(raw["freq_hz"]) * 9
    names = raw["channels"]
    back = np.zeros_like(s)
    for row in body:
        k = raw["freq_hz"].index(float(row[0]))
        back[k, names.index(row[1]), names.index(row[2])] = float(row[3]) + 1j * float(row[4])
        assert row[5] == "N^2/Hz"
    np.testing.assert_array_equal(back, s)
    phase_col = np.array([float(row[6]) for row in body]).reshape(s.shape)
    np.testing.assert_array_equal(phase_col, np.angle(s))
    # MAT: complex n_freq × n × n with the units
    mat = scipy.io.loadmat(io.BytesIO(_export(world, model_id, vid, format="mat")))
    cs = mat["cross_spectra"][0, 0]
    np.testing.assert_array_equal(cs["csd"], s)
    np.testing.assert_array_equal(cs["freq_hz"].ravel(), raw["freq_hz"])
    assert str(cs["csd_unit"][0, 1][0]) == "N^2/Hz"
    # HDF5: complex dataset with its unit, the derived relative phase
    with h5py.File(io.BytesIO(_export(world, model_id, vid, format="h5")), "r") as f:
        g = f["cross_spectra"]
        np.testing.assert_array_equal(g["csd"][()], s)
        np.testing.assert_array_equal(g["relative_phase_rad"][()], np.angle(s))
        assert g["freq_hz"].attrs["unit"] == "Hz" and json.loads(g["csd"].attrs["unit"])[0][0] == "N^2/Hz"
    # an edited matrix is refused by the hash; a non-Hermitian one by the check
    tampered = json.loads(json.dumps(doc))
    tampered["cross_spectra"]["imag"][3][0][1] += 1e-3
    r = world.a.post(f"{world.base}/models/{model_id}/import-version", json=tampered)
    assert r.status_code == 422 and ["body", "cross_spectra", "imag"] in problem_locs(r.json())


def test_cross_spectra_requests_that_cannot_be_met_are_refused(
    world: World, cross_units: dict[str, Any], phase_campaign: dict[str, Any]
) -> None:
    result = _result(world, cross_units["analyses"][0])
    rec = result.metadata["resolved"]["recording_id"]
    r = world.a.post(
        f"{world.base}/jobs",
        json={
            "kind": "spectrum",
            "params": {"recording_id": rec, "cross_spectra": True, "average": "median"},
        },
    )
    assert r.status_code == 422 and ["cross_spectra"] in [e["loc"][-1:] for e in r.json()["errors"]]
    plain = analyse(world, "spectrum", {"recording_id": rec, "resolution_hz": 1.0})
    url = f"{world.base}/models/{cross_units['model']}/build-version"
    r = world.a.post(url, json={"source": "spectrum", "analysis_ids": [plain], "cross_spectra": True})
    assert r.status_code == 422 and ["body", "analysis_ids", 0] in problem_locs(r.json())
    version = _build(world, cross_units["model"], {"source": "spectrum", "analysis_ids": [plain]})
    assert version["cross_spectra"] is None
    r = world.a.get(
        f"{world.base}/models/{cross_units['model']}/versions/{version['id']}/export",
        params={"format": "csv", "table": "cross_spectra"},
    )
    assert r.status_code == 422
