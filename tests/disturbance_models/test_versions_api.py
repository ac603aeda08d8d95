"""Disturbance models through the API: every representation round-trips exactly (through the version API and
the JSON export / import), bad content is refused naming the field, evaluation to spectra and time series,
the export formats, supplier isolation and who may write."""

from __future__ import annotations

import csv
import io
import json
import math
from typing import Any

import h5py
import numpy as np
import pytest
import scipy.io

from dmhub.science.representations import (
    ContinuousSpectrum,
    FourierSeries,
    HarmonicModel,
    IdealWaveformModel,
    LineSpectrum,
    MeasuredWaveform,
    SineSeries,
    StatisticsModel,
    VariationRecord,
    representation_from_dict,
)
from tests.disturbance_models.world import World, new_model, new_version, problem_locs

RPM = 2 * math.pi / 60


def examples() -> list[Any]:
    """One of every representation kind (with awkward numbers: subnormals, 0.1 + 0.2, non-ASCII labels),
    each on its own axis name so that they fit in one version."""
    rng = np.random.default_rng(20261213)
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
        LineSpectrum(axis="Mz-empty", unit="N m", freq_hz=(), amplitude=(), amplitude_meaning="rms"),
        ContinuousSpectrum(
            axis="Fy", unit="N", form="psd", freq_hz=(1.0, 2.5, 10.0), values=(1e-9, 0.1 + 0.2, 1.0)
        ),
        ContinuousSpectrum(
            axis="Fy-amp",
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
            axis="Mx-sine", unit="N m", omega_rad_s=(2 * math.pi * 7.1,), amplitude=(1.5,), phase_rad=(1.0,)
        ),
        FourierSeries(
            axis="Fz", unit="N", period_s=0.0468, a0=0.1, a_n=(1.0, 0.0, 1 / 7), b_n=(0.0, -0.5, 0.2)
        ),
        IdealWaveformModel(
            axis="Mz-impulse", unit="N m", shape="impulse", amplitude=0.25, onset_s=0.01, pulse_width_s=2e-3
        ),
        IdealWaveformModel(
            axis="Mz", unit="N m", shape="trapezoidal", h_m=1e-3, tau_m_s=0.01, tau_0_s=0.002, period_s=0.0468
        ),
        MeasuredWaveform(axis="Fx-record", unit="N", fs_hz=3000.0, samples=tuple(record), t0_s=-0.5),
        StatisticsModel.from_samples(record, 3000.0, axis="Fx-stats", unit="N", sigma_form="set"),
        HarmonicModel(
            axis="Fx-harmonic",
            unit="N",
            h=(1.0, 2.0, 4.87),
            coefficient=(2.5e-6, 1.5e-7, 3e-8),
            labels=("1N", "2N", "cage"),
            speed_min_rad_s=0.0,
            speed_max_rad_s=628.3,
        ),
    ]


@pytest.fixture(scope="module")
def all_kinds(world: World) -> dict[str, Any]:
    model_id = new_model(world, name="every representation")
    body = {
        "representations": [m.to_dict() for m in examples()],
        "conditions": {
            "speed_min_rpm": 500,
            "speed_max_rpm": 4000,
            "mode": "constant speed",
            "temperature_min_c": 22,
        },
        "variation": VariationRecord(method="worst-case", n_inputs=3).to_dict(),
        "notes": "all kinds",
    }
    version = new_version(world, model_id, body)
    return {"model_id": model_id, "version": version}


def test_every_representation_round_trips_through_the_api_exactly(
    world: World, all_kinds: dict[str, Any]
) -> None:
    version = all_kinds["version"]
    assert version["state"] == "draft" and version["number"] == 1
    r = world.a.get(f"{world.base}/models/{all_kinds['model_id']}/versions/{version['id']}")
    assert r.status_code == 200
    got = r.json()["representations"]
    for sent, back in zip(examples(), got, strict=True):
        assert back == sent.to_dict(), sent.kind
        assert json.dumps(back, allow_nan=False) == json.dumps(sent.to_dict(), allow_nan=False)
        assert representation_from_dict(back) == sent  # bit for bit, every float
    assert {k for k in version["kinds"]} == {m.kind for m in examples()}
    assert (
        version["conditions"]["speed_max_rpm"] == 4000 and version["conditions"]["temperature_max_c"] is None
    )
    assert version["variation"]["record"]["method"] == "worst-case"
    assert len(version["content_sha256"]) == 64 and version["software_version"].startswith("dmhub")


def test_the_json_export_reimports_exactly(world: World, all_kinds: dict[str, Any]) -> None:
    model_id, version = all_kinds["model_id"], all_kinds["version"]
    r = world.a.get(
        f"{world.base}/models/{model_id}/versions/{version['id']}/export", params={"format": "json"}
    )
    assert r.status_code == 200 and r.headers["content-type"].startswith("application/json")
    assert "attachment" in r.headers["content-disposition"]
    doc = r.json()
    assert doc["schema"] == "dmhub.disturbance-model/1"
    assert doc["model"]["item"] == "disturbance_vibration" and doc["version"]["number"] == 1
    target = new_model(world, name="re-imported")
    r2 = world.a.post(f"{world.base}/models/{target}/import-version", json=doc)
    assert r2.status_code == 201, r2.text
    imported = r2.json()
    assert imported["representations"] == doc["representations"]
    assert imported["conditions"] == doc["conditions"] and imported["variation"] == doc["variation"]
    assert imported["content_sha256"] == doc["content_sha256"] == version["content_sha256"]
    assert imported["provenance"]["method"] == "import"
    assert imported["provenance"]["document"]["version"]["id"] == version["id"]
    again = world.a.get(f"{world.base}/models/{target}/versions/{imported['id']}/export").json()
    for key in ("schema", "conditions", "representations", "variation", "content_sha256"):
        assert again[key] == doc[key]
    for sent, back in zip(examples(), again["representations"], strict=True):
        assert representation_from_dict(back) == sent


def test_an_altered_document_or_another_item_is_refused(world: World, all_kinds: dict[str, Any]) -> None:
    model_id, version = all_kinds["model_id"], all_kinds["version"]
    doc = world.a.get(f"{world.base}/models/{model_id}/versions/{version['id']}/export").json()
    doc["representations"][0]["amplitude"][1] = 0.7
    r = world.a.post(f"{world.base}/models/{model_id}/import-version", json=doc)
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "content_sha256"]]
    assert "changed after it was exported" in r.json()["detail"]
    del doc["content_sha256"]  # edited content is imported when it does not claim to be the original
    assert world.a.post(f"{world.base}/models/{model_id}/import-version", json=doc).status_code == 201
    ripple = new_model(world, name="ripple model", item="ripple")
    r = world.a.post(f"{world.base}/models/{ripple}/import-version", json=doc)
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "model", "item"]]


@pytest.mark.parametrize(
    ("change", "loc", "text"),
    [
        ({"freq_hz": [2.0, 1.0]}, ["freq_hz"], "strictly increasing"),
        ({"amplitude_meaning": "peak"}, ["amplitude_meaning"], "amplitude_meaning='peak'"),
        ({"amplitude": [1.0]}, ["amplitude"], "amplitude has 1 values but freq_hz has 2"),
        ({"frequency_hz": [1.0, 2.0]}, ["frequency_hz"], "not a field of a line_spectrum"),
        ({"kind": "gyro"}, ["kind"], "kind='gyro' is not one of"),
        ({"amplitude_meaning": None, "version": 1}, ["amplitude_meaning"], "amplitude_meaning=None"),
    ],
)
def test_bad_content_is_refused_naming_the_field(
    world: World, all_kinds: dict[str, Any], change: dict[str, Any], loc: list[str], text: str
) -> None:
    good = {
        "kind": "line_spectrum",
        "axis": "Fx",
        "unit": "N",
        "freq_hz": [1.0, 2.0],
        "amplitude": [1.0, 2.0],
        "amplitude_meaning": "rms",
    }
    bad = {**good, **change}
    r = world.a.post(
        f"{world.base}/models/{all_kinds['model_id']}/versions", json={"representations": [good, bad]}
    )
    assert r.status_code == 422, r.text
    body = r.json()
    assert body["errors"][0]["loc"] == ["body", "representations", 1, *loc]
    assert text in body["errors"][0]["msg"], body
    assert r.headers["content-type"].startswith("application/problem+json")


def test_a_missing_field_and_a_repeated_axis_are_named(world: World, all_kinds: dict[str, Any]) -> None:
    url = f"{world.base}/models/{all_kinds['model_id']}/versions"
    r = world.a.post(url, json={"representations": [{"kind": "line_spectrum", "axis": "Fx", "unit": "N"}]})
    assert r.status_code == 422 and problem_locs(r.json())[0][:3] == ["body", "representations", 0]
    assert problem_locs(r.json())[0][3] in ("freq_hz", "amplitude", "amplitude_meaning")
    line = LineSpectrum(
        axis="Fx", unit="N", freq_hz=(1.0,), amplitude=(1.0,), amplitude_meaning="rms"
    ).to_dict()
    r = world.a.post(url, json={"representations": [line, line]})
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "representations", 1, "axis"]]
    before = world.a.get(url).json()
    assert [v["number"] for v in before] == list(range(1, len(before) + 1))  # nothing half-saved


# --- evaluation --------------------------------------------------------------------------------------------

LINES_FX = LineSpectrum(
    axis="Fx",
    unit="N",
    freq_hz=(37.5, 112.25, 260.0),
    amplitude=(0.2, 0.05, 0.01),
    amplitude_meaning="rms",
    phase_rad=(0.0, 1.0, -2.0),
    labels=("a", "b", "c"),
)
LINES_MZ = LineSpectrum(
    axis="Mz", unit="N m", freq_hz=(50.0, 150.0), amplitude=(0.02, 0.004), amplitude_meaning="rms"
)


@pytest.fixture(scope="module")
def line_model(world: World) -> dict[str, str]:
    model_id = new_model(world, name="line model")
    version = new_version(world, model_id, {"representations": [LINES_FX.to_dict(), LINES_MZ.to_dict()]})
    return {"model_id": model_id, "version_id": version["id"]}


def _url(world: World, ids: dict[str, str], what: str) -> str:
    return f"{world.base}/models/{ids['model_id']}/versions/{ids['version_id']}/{what}"


def test_a_line_model_evaluates_to_its_lines_and_to_narrowband_bins(
    world: World, line_model: dict[str, str]
) -> None:
    r = world.a.get(_url(world, line_model, "spectrum"), params={"quantity": "line_0p", "f_max_hz": 200})
    assert r.status_code == 200, r.text
    fx = r.json()["axes"][0]
    assert fx["basis"] == "lines" and fx["freq_hz"] == [37.5, 112.25]  # 260 Hz is above f_max_hz
    assert fx["value"] == pytest.approx([0.2 * math.sqrt(2), 0.05 * math.sqrt(2)], rel=1e-15)
    assert fx["labels"] == ["a", "b"] and fx["conversions"] == ["line_rms -> line_0p (×√2)"]
    r = world.a.get(
        _url(world, line_model, "spectrum"),
        params={"quantity": "narrowband_rms", "delta_f_hz": 0.5, "f_max_hz": 300, "axis": "Fx"},
    )
    fx = r.json()["axes"][0]
    freq, value = np.array(fx["freq_hz"]), np.array(fx["value"], dtype=float)
    assert freq[1] - freq[0] == 0.5 and fx["quantity"]["delta_f_hz"] == 0.5
    for f, a in zip(LINES_FX.freq_hz, LINES_FX.amplitude, strict=True):
        k = int(np.flatnonzero(np.isclose(freq, math.floor(f / 0.5 + 0.5) * 0.5))[0])  # its cell [f_k ± Δf/2)
        assert value[k] == pytest.approx(a, rel=1e-15)  # a line's rms in its bin
    assert np.count_nonzero(value) == 3


def test_quantities_that_are_not_defined_are_refused(world: World, line_model: dict[str, str]) -> None:
    r = world.a.get(_url(world, line_model, "spectrum"), params={"quantity": "psd"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "quantity"]]
    assert "has no psd" in r.json()["detail"]
    r = world.a.get(_url(world, line_model, "spectrum"), params={"axis": "My"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "axis"]]


def test_a_harmonic_model_needs_a_speed_and_scales_with_its_square(
    world: World, all_kinds: dict[str, Any]
) -> None:
    url = f"{world.base}/models/{all_kinds['model_id']}/versions/{all_kinds['version']['id']}/spectrum"
    r = world.a.get(url, params={"axis": "Fx-harmonic", "quantity": "line_0p"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "speed_rpm"]]
    r = world.a.get(
        url, params={"axis": "Fx-harmonic", "quantity": "line_0p", "speed_rpm": 3000, "f_max_hz": 1000}
    )
    assert r.status_code == 200, r.text
    lines = r.json()["axes"][0]
    omega = 3000 * RPM
    assert lines["freq_hz"] == pytest.approx(
        [omega / (2 * math.pi), 2 * omega / (2 * math.pi), 4.87 * omega / (2 * math.pi)]
    )
    assert lines["value"] == pytest.approx([2.5e-6 * omega**2, 1.5e-7 * omega**2, 3e-8 * omega**2], rel=1e-12)
    r = world.a.get(url, params={"axis": "Fx-harmonic", "quantity": "line_0p", "speed_rpm": 7000})
    assert r.status_code == 422 and "above the model's range" in r.json()["detail"]


def test_time_series_phases_are_given_or_drawn_from_a_recorded_seed(
    world: World, line_model: dict[str, str]
) -> None:
    url = _url(world, line_model, "time-series")
    r = world.a.get(url, params={"fs_hz": 1000, "duration_s": 0.5, "axis": "Mz"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "phase_seed"]]
    given = world.a.get(url, params={"fs_hz": 1000, "duration_s": 0.5, "axis": "Fx"}).json()["axes"][0]
    assert (
        given["phase_source"] == "given"
        and given["phase_rad"] == [0.0, 1.0, -2.0]
        and given["n_samples"] == 500
    )
    t = np.arange(500) / 1000
    expected = sum(
        a * math.sqrt(2) * np.sin(2 * np.pi * f * t + p)
        for f, a, p in zip(LINES_FX.freq_hz[:2], LINES_FX.amplitude[:2], LINES_FX.phase_rad[:2], strict=True)
    )
    # the 260 Hz line too (below Nyquist at 1 kHz)
    expected = expected + 0.01 * math.sqrt(2) * np.sin(2 * np.pi * 260 * t - 2.0)
    assert np.allclose(given["data"], expected, rtol=0, atol=1e-12)
    a = world.a.get(url, params={"fs_hz": 1000, "duration_s": 0.5, "phase_seed": 7}).json()
    b = world.a.get(url, params={"fs_hz": 1000, "duration_s": 0.5, "phase_seed": 7}).json()
    assert a == b and a["phase_seed"] == 7
    assert [x["phase_seed"] for x in a["axes"]] == [7, 8] and a["axes"][0]["phase_source"] == "random"
    r = world.a.get(url, params={"fs_hz": 400, "duration_s": 0.5})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "fs_hz"]]  # 260 Hz would alias


# --- export formats -----------------------------------------------------------------------------------------


def test_csv_mat_and_hdf5_exports_carry_the_numbers(world: World, line_model: dict[str, str]) -> None:
    url = _url(world, line_model, "export")
    r = world.a.get(url, params={"format": "csv"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "axis"]]  # two axes: say which
    text = world.a.get(url, params={"format": "csv", "axis": "Fx"}).text
    comments = [line for line in text.splitlines() if line.startswith("#")]
    assert '# schema: "dmhub.disturbance-model/1"' in comments and '# amplitude_meaning: "rms"' in comments
    rows = list(csv.reader(line for line in text.splitlines() if not line.startswith("#")))
    assert rows[0] == ["frequency_hz", "amplitude [N rms]", "phase_rad", "label"]
    assert [[float(x) for x in row[:3]] for row in rows[1:]] == [
        [f, a, p] for f, a, p in zip(LINES_FX.freq_hz, LINES_FX.amplitude, LINES_FX.phase_rad, strict=True)
    ]
    mat = scipy.io.loadmat(
        io.BytesIO(world.a.get(url, params={"format": "mat"}).content), simplify_cells=True
    )
    assert mat["schema"] == "dmhub.disturbance-model/1" and list(mat["axes"]) == ["Fx", "Mz"]
    fx = mat["representations"][0]
    assert fx["kind"] == "line_spectrum" and np.array_equal(fx["freq_hz"], LINES_FX.freq_hz)
    assert np.array_equal(fx["amplitude"], LINES_FX.amplitude)
    assert json.loads(mat["document_json"])["representations"][1] == LINES_MZ.to_dict()
    with h5py.File(io.BytesIO(world.a.get(url, params={"format": "h5"}).content), "r") as f:
        assert f.attrs["schema"] == "dmhub.disturbance-model/1"
        g = f["representations/1_Mz"]
        assert g.attrs["unit"] == "N m" and g.attrs["amplitude_meaning"] == "rms"
        assert np.array_equal(g["freq_hz"][()], LINES_MZ.freq_hz) and np.array_equal(
            g["amplitude"][()], LINES_MZ.amplitude
        )
        assert json.loads(f.attrs["document_json"])["content_sha256"] == f.attrs["content_sha256"]


# --- permissions ---------------------------------------------------------------------------------------------


def test_suppliers_see_only_their_own_models_and_reviewers_cannot_write_them(
    world: World, line_model: dict[str, str]
) -> None:
    b, reviewer, viewer = world.clients["supplier_b"], world.clients["reviewer"], world.clients["viewer"]
    model_url = f"{world.base}/models/{line_model['model_id']}"
    assert b.get(model_url).status_code == 404
    assert b.get(_url(world, line_model, "export")).status_code == 404
    assert line_model["model_id"] not in [m["id"] for m in b.get(f"{world.base}/models").json()]
    assert line_model["model_id"] in [m["id"] for m in reviewer.get(f"{world.base}/models").json()]
    body = {"representations": [LINES_FX.to_dict()]}
    assert b.post(f"{model_url}/versions", json=body).status_code == 404
    assert reviewer.get(model_url).status_code == 200
    assert reviewer.post(f"{model_url}/versions", json=body).status_code == 403
    assert viewer.post(f"{model_url}/versions", json=body).status_code == 403
    eq = world.campaign.equipment_id
    assert (
        reviewer.post(f"{world.base}/equipment/{eq}/models", json={"item": "other", "name": "x"}).status_code
        == 403
    )
    assert (
        b.post(f"{world.base}/equipment/{eq}/models", json={"item": "other", "name": "x"}).status_code == 404
    )
    listed = world.a.get(f"{world.base}/models", params={"equipment_id": str(eq)}).json()
    assert all(m["equipment_id"] == str(eq) for m in listed) and listed


def test_model_names_are_unique_per_equipment_and_item(world: World) -> None:
    eq = world.campaign.equipment_id
    url = f"{world.base}/equipment/{eq}/models"
    assert world.a.post(url, json={"item": "imbalance", "name": "SB/DB"}).status_code == 201
    r = world.a.post(url, json={"item": "imbalance", "name": "SB/DB"})
    assert r.status_code == 409
    assert world.a.post(url, json={"item": "ripple", "name": "SB/DB"}).status_code == 201


def test_the_version_figure_draws_the_evaluation_and_the_requirement(
    world: World, line_model: dict[str, str]
) -> None:
    url = _url(world, line_model, "figure")
    r = world.clients["viewer"].get(
        url, params={"requirement_set_id": str(world.requirement_set_id), "f_min_hz": 1, "f_max_hz": 300}
    )
    assert r.status_code == 200, r.text
    fig = r.json()
    roles = [t["meta"]["role"] for t in fig["data"]]
    assert roles.count("envelope") == 2 and "spectrum" in roles  # the TYPE-M line of Fx and of Mz
    assert fig["layout"]["meta"]["version_id"] == line_model["version_id"]
    stems = world.a.get(url, params={"quantity": "line_0p"}).json()
    assert stems["layout"]["meta"]["quantity"] == "line_0p"
    r = world.a.get(url, params={"requirement_set_id": "00000000-0000-0000-0000-000000000000"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "requirement_set_id"]]
