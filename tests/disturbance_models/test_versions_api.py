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
    SpeedSpectrum,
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
        SpeedSpectrum(
            axis="Fz-speed",
            unit="N",
            form="narrowband_rms",
            speeds_rad_s=(500 * RPM, 1000 * RPM, 0.1 + 0.2 + 400),
            freq_hz=(0.0, 1 / 3, 2.0),
            values=((1e-300, 0.1 + 0.2, 5e-324), (0.0, 1.0, 2 / 3), (3e-3, 1e-9, 7.0)),
            delta_f_hz=1 / 3,
            sources=("run-a", "run-ç", "bin 3"),
            variation=VariationRecord(method="rms", n_inputs=2),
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
    # the export adds the speeds in rad/s and the units (derived); the version keeps the stored fields
    derived = {"speed_min_rad_s", "speed_max_rad_s", "units"}
    assert imported["conditions"] == {k: v for k, v in doc["conditions"].items() if k not in derived}
    assert (
        doc["conditions"]["speed_min_rad_s"] == 500 * RPM
        and doc["conditions"]["units"]["speed_min_rad_s"] == "rad/s"
    )
    assert imported["variation"] == doc["variation"]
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
    before = world.a.get(url).json()["items"]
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
    r = world.a.get(url, params={"format": "csv"})  # without axis: one CSV of every axis (an axis column)
    assert r.status_code == 200 and r.text.startswith("axis,axis_index,kind,")
    assert {row.split(",")[0] for row in r.text.splitlines()[1:]} == {"Fx", "Mz"}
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


# --- a spectrum per speed ------------------------------------------------------------------------------------

SPEED_RPM = (1000.0, 2000.0, 3000.0)
SPEED_FREQ = tuple(float(f) for f in range(0, 21))


def _speed_rows() -> list[list[float]]:
    f = np.array(SPEED_FREQ)
    return [list(0.01 * (k + 1) * (1.0 + np.cos(f / (k + 2)))) for k in range(len(SPEED_RPM))]


SPEED_FX = SpeedSpectrum(
    axis="Fx",
    unit="N",
    form="narrowband_rms",
    speeds_rad_s=tuple(v * RPM for v in SPEED_RPM),
    freq_hz=SPEED_FREQ,
    values=tuple(tuple(r) for r in _speed_rows()),
    delta_f_hz=1.0,
    sources=("run 1000", "run 2000", "run 3000"),
)
SPEED_MZ = SpeedSpectrum(
    axis="Mz",
    unit="N m",
    form="psd",
    speeds_rad_s=tuple(v * RPM for v in SPEED_RPM),
    freq_hz=SPEED_FREQ,
    values=tuple(tuple(1e-6 * v for v in r) for r in _speed_rows()),
)


@pytest.fixture(scope="module")
def speed_model(world: World) -> dict[str, str]:
    model_id = new_model(world, name="spectrum per speed")
    version = new_version(
        world,
        model_id,
        {
            "representations": [SPEED_FX.to_dict(), SPEED_MZ.to_dict()],
            "conditions": {"speed_min_rpm": 1000, "speed_max_rpm": 3000, "mode": "constant speed"},
        },
    )
    return {"model_id": model_id, "version_id": version["id"]}


def test_a_speed_spectrum_evaluates_at_a_measured_speed_between_them_and_nowhere_else(
    world: World, speed_model: dict[str, str]
) -> None:
    url = _url(world, speed_model, "spectrum")
    query = {"quantity": "narrowband_rms", "f_min_hz": 0, "f_max_hz": 20, "delta_f_hz": 1.0, "axis": "Fx"}
    r = world.a.get(url, params={**query})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "speed_rpm"]]
    assert "speed-dependent speed spectrum" in r.json()["detail"]
    rows = _speed_rows()
    for rpm, row in zip(SPEED_RPM, rows, strict=True):
        fx = world.a.get(url, params={**query, "speed_rpm": rpm}).json()["axes"][0]
        assert fx["value"] == row and fx["conversions"] == []  # the stored row, bit for bit
    fx = world.a.get(url, params={**query, "speed_rpm": 2500}).json()["axes"][0]
    expected = np.sqrt(0.5 * np.array(rows[1]) ** 2 + 0.5 * np.array(rows[2]) ** 2)
    assert np.allclose(fx["value"], expected, rtol=1e-14, atol=0)
    assert fx["speed_rad_s"] == pytest.approx(2500 * RPM) and fx["conversions"][0].startswith("speed: linear")
    r = world.a.get(url, params={**query, "speed_rpm": 3500})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "speed_rpm"]]
    assert "outside the measured speeds" in r.json()["detail"] and "(1000 … 3000 rpm)" in r.json()["detail"]
    mz = world.a.get(url, params={**query, "quantity": "psd", "axis": "Mz", "speed_rpm": 1500}).json()
    want = 0.5 * 1e-6 * (np.array(rows[0]) + np.array(rows[1]))
    assert np.allclose(mz["axes"][0]["value"], want, rtol=1e-14, atol=0)
    ts = world.a.get(
        _url(world, speed_model, "time-series"),
        params={"fs_hz": 100, "duration_s": 2, "speed_rpm": 2000, "phase_seed": 4, "axis": "Fx"},
    )
    assert ts.status_code == 200, ts.text
    series = ts.json()["axes"][0]
    assert series["phase_source"] == "random" and series["phase_seed"] == 4
    assert series["source_kind"] == "speed_spectrum" and series["speed_rad_s"] == pytest.approx(2000 * RPM)
    r = world.a.get(_url(world, speed_model, "time-series"), params={"fs_hz": 100, "duration_s": 2})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "speed_rpm"]]


def test_a_speed_spectrum_is_drawn_at_a_speed_and_as_a_heatmap_of_its_rows(
    world: World, speed_model: dict[str, str], line_model: dict[str, str]
) -> None:
    fig = world.a.get(
        _url(world, speed_model, "figure"), params={"speed_rpm": 2000, "f_max_hz": 20, "axis": "Fx"}
    ).json()
    assert fig["layout"]["meta"]["speed_rpm"] == 2000
    heat = world.clients["viewer"].get(_url(world, speed_model, "speed-figure"))
    assert heat.status_code == 200, heat.text
    meta = heat.json()["layout"]["meta"]
    assert meta["kind"] == "speed_spectrum" and meta["channel"] == "Fx" and meta["n_speeds"] == 3
    assert meta["speeds"] == pytest.approx(list(SPEED_RPM)) and meta["sources"] == list(SPEED_FX.sources)
    assert meta["units"]["x"] == "Hz" and meta["units"]["y"] == "rpm" and meta["quantity"] == "narrowband_rms"
    mz = world.a.get(
        _url(world, speed_model, "speed-figure"), params={"axis": "Mz", "colour_scale": "linear"}
    )
    assert mz.json()["layout"]["meta"]["form"] == "psd"
    r = world.a.get(_url(world, line_model, "speed-figure"))  # a figure that says there is nothing to draw
    assert r.status_code == 200 and r.json()["data"] == []
    assert "no speed spectrum" in r.json()["layout"]["annotations"][0]["text"]
    r = world.a.get(_url(world, line_model, "speed-figure"), params={"axis": "Fx"})
    assert r.status_code == 422 and "is a line_spectrum, not a speed spectrum" in r.json()["detail"]


def test_a_speed_spectrum_round_trips_through_the_json_export_and_is_in_csv_mat_and_hdf5(
    world: World, speed_model: dict[str, str]
) -> None:
    url = _url(world, speed_model, "export")
    doc = world.a.get(url, params={"format": "json"}).json()
    assert doc["representations"] == [SPEED_FX.to_dict(), SPEED_MZ.to_dict()]
    target = new_model(world, name="speed spectra re-imported")
    r = world.a.post(f"{world.base}/models/{target}/import-version", json=doc)
    assert r.status_code == 201, r.text
    assert r.json()["representations"] == doc["representations"]
    assert r.json()["content_sha256"] == doc["content_sha256"]
    assert [representation_from_dict(d) for d in r.json()["representations"]] == [SPEED_FX, SPEED_MZ]
    text = world.a.get(url, params={"format": "csv", "axis": "Fx"}).text
    comments = [line for line in text.splitlines() if line.startswith("#")]
    assert '# form: "narrowband_rms"' in comments and "# delta_f_hz: 1.0" in comments
    assert not any(line.startswith("# values") or line.startswith("# speeds_rad_s") for line in comments)
    rows = list(csv.reader(line for line in text.splitlines() if not line.startswith("#")))
    assert rows[0] == ["speed_rad_s", "speed_rpm", "frequency_hz", "value [N rms per 1.0 Hz]", "source"]
    assert len(rows) == 1 + len(SPEED_RPM) * len(SPEED_FREQ)
    table = rows[1:]
    for j, (speed, row) in enumerate(zip(SPEED_FX.speeds_rad_s, SPEED_FX.values, strict=True)):
        block = table[j * len(SPEED_FREQ) : (j + 1) * len(SPEED_FREQ)]
        assert {float(b[0]) for b in block} == {speed} and {b[4] for b in block} == {SPEED_FX.sources[j]}
        assert float(block[0][1]) == pytest.approx(SPEED_RPM[j], rel=1e-12)
        assert [float(b[2]) for b in block] == list(SPEED_FREQ) and [float(b[3]) for b in block] == list(row)
    mz_text = world.a.get(url, params={"format": "csv", "axis": "Mz"}).text
    header = next(line for line in mz_text.splitlines() if not line.startswith("#"))
    assert header == "speed_rad_s,speed_rpm,frequency_hz,value [(N m)^2/Hz]"
    mat = scipy.io.loadmat(
        io.BytesIO(world.a.get(url, params={"format": "mat"}).content), simplify_cells=True
    )
    fx = mat["representations"][0]
    assert fx["kind"] == "speed_spectrum" and fx["values"].shape == (3, len(SPEED_FREQ))
    assert np.array_equal(fx["values"], np.array(SPEED_FX.values)) and np.array_equal(
        fx["speeds_rad_s"], SPEED_FX.speeds_rad_s
    )
    assert list(fx["sources"]) == list(SPEED_FX.sources)
    with h5py.File(io.BytesIO(world.a.get(url, params={"format": "h5"}).content), "r") as f:
        g = f["representations/0_Fx"]
        assert g["values"].shape == (3, len(SPEED_FREQ)) and g["values"].dtype == np.float64
        assert np.array_equal(g["values"][()], np.array(SPEED_FX.values))
        assert np.array_equal(g["speeds_rad_s"][()], SPEED_FX.speeds_rad_s)
        assert [s.decode() for s in g["sources"][()]] == list(SPEED_FX.sources)
        assert g.attrs["form"] == "narrowband_rms" and g.attrs["delta_f_hz"] == 1.0
        assert f["representations/1_Mz"].attrs["delta_f_hz"] == "null"


# --- permissions ---------------------------------------------------------------------------------------------


def test_suppliers_see_only_their_own_models_and_reviewers_cannot_write_them(
    world: World, line_model: dict[str, str]
) -> None:
    b, reviewer, viewer = world.clients["supplier_b"], world.clients["reviewer"], world.clients["viewer"]
    model_url = f"{world.base}/models/{line_model['model_id']}"
    assert b.get(model_url).status_code == 404
    assert b.get(_url(world, line_model, "export")).status_code == 404
    assert line_model["model_id"] not in [m["id"] for m in b.get(f"{world.base}/models").json()["items"]]
    assert line_model["model_id"] in [m["id"] for m in reviewer.get(f"{world.base}/models").json()["items"]]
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
    listed = world.a.get(f"{world.base}/models", params={"equipment_id": str(eq)}).json()["items"]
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


@pytest.mark.parametrize("axis", ["軸", "Fx\r\nSet-Cookie: a=b", "\x1b"])
def test_export_etag_is_a_hash_whatever_the_axis(world: World, line_model: dict[str, str], axis: str) -> None:
    """Issue #15: the raw ``axis`` went into the ETag (a 500 for non-Latin-1; CR/LF dropped the
    connection)."""
    url = f"{world.base}/models/{line_model['model_id']}/versions/{line_model['version_id']}/export"
    r = world.a.get(url, params={"format": "json", "axis": axis})
    assert r.status_code == 200, r.text
    assert r.headers["etag"].isascii() and len(r.headers["etag"]) == 42
    assert r.headers["etag"] != world.a.get(url, params={"format": "json"}).headers["etag"]
    bad_csv = world.a.get(url, params={"format": "csv", "axis": axis})
    assert bad_csv.status_code == 422 and bad_csv.json()["errors"][0]["loc"] == ["query", "axis"]
