"""Exports a system analysis can load (issue #17 item 5): the equipment's interface frame, reference point
and mass properties (validated on the equipment record, eq. II.1-38 written out by hand in the export), the
conditions in SI with their units, the units of every representation field, a phase statement per axis,
the 6×6 cross-spectral matrix, and the published JSON Schema (draft 2020-12) that every export — each
representation kind, the demo's models, a continuous model with its matrix — validates against (with the
independent validator ``jsonschema_rs``), and that the import accepts back."""

from __future__ import annotations

import json
import math
from typing import Any

import jsonschema_rs
import numpy as np
import pytest

from dmhub.demo.models import load_demo_models
from dmhub.science.cross_spectra import cross_spectral_matrix
from dmhub.science.representations import ContinuousSpectrum, LineSpectrum
from tests.disturbance_models.test_versions_api import examples
from tests.disturbance_models.world import World, new_model, new_version, problem_locs

RPM = 2 * math.pi / 60
SCHEMA_URL = "/api/v1/schemas/disturbance-model-1.json"

#: a wheel with its centre of mass off the reference point and products of inertia (tensor about the cg)
MASS = {
    "mass_kg": 4.2,
    "cg_m": [0.01, -0.02, 0.065],
    "inertia_kgm2": [[0.041, 0.001, 0.0], [0.001, 0.043, -0.002], [0.0, -0.002, 0.06]],
    "inertia_about": "cg",
}
#: the interface axes are the mechanical axes turned 90° about Z, origin 50 mm below the mechanical origin
INTERFACE = {
    "reference_point": "centre of the mounting plane",
    "axes": "Z along the spin axis, X towards connector J1",
    "mechanical_frame": "drawing RW-M-001 frame",
    "origin_m": [0.0, 0.0, -0.05],
    "axes_in_mechanical_frame": [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
}


def eq_ii_1_38(props: dict[str, Any]) -> np.ndarray:
    """Eq. II.1-38 written out (DOMAIN.md §4), the tensor moved from the cg to P by the parallel-axis rule."""
    m = props["mass_kg"]
    x, y, z = props["cg_m"]
    c = np.array([x, y, z])
    tensor = np.array(props["inertia_kgm2"]) + m * (c @ c * np.eye(3) - np.outer(c, c))
    return np.array(
        [
            [m, 0, 0, 0, m * z, -m * y],
            [0, m, 0, -m * z, 0, m * x],
            [0, 0, m, m * y, -m * x, 0],
            [0, -m * z, m * y, *tensor[0]],
            [m * z, 0, -m * x, *tensor[1]],
            [-m * y, m * x, 0, *tensor[2]],
        ]
    )


@pytest.fixture(scope="module")
def schema(world: World) -> dict[str, Any]:
    r = world.clients["supplier_a"].get(SCHEMA_URL)
    out: dict[str, Any] = r.json()
    return out


@pytest.fixture(scope="module")
def validator(schema: dict[str, Any]) -> Any:
    return jsonschema_rs.Draft202012Validator(schema)


def _export(world: World, model_id: str, version_id: str, **params: Any) -> Any:
    r = world.a.get(f"{world.base}/models/{model_id}/versions/{version_id}/export", params=params)
    assert r.status_code == 200, r.text
    return r


def _errors(validator: Any, doc: Any) -> list[str]:
    return [f"{'/'.join(str(p) for p in e.instance_path)}: {e.message}" for e in validator.iter_errors(doc)]


@pytest.fixture(scope="module")
def wheel(world: World) -> dict[str, Any]:
    """A wheel with mass properties and a numeric interface frame, and a line model on it."""
    r = world.a.post(
        f"{world.base}/equipment",
        json={
            "kind": "reaction_wheel",
            "name": "RW-S system unit",
            "mass_properties": MASS,
            "interface": INTERFACE,
        },
    )
    assert r.status_code == 201, r.text
    equipment_id = r.json()["id"]
    model_id = new_model(world, name="lines for the system", equipment_id=equipment_id)
    lines = [
        LineSpectrum(
            axis="Fx",
            unit="N",
            freq_hz=(50.0, 100.0),
            amplitude=(0.01, 0.002),
            amplitude_meaning="0-p worst window",
            phase_rad=(0.3, -1.0),
        ).to_dict(),
        LineSpectrum(
            axis="Mz", unit="N m", freq_hz=(50.0,), amplitude=(1e-4,), amplitude_meaning="rms"
        ).to_dict(),
    ]
    version = new_version(
        world,
        model_id,
        {
            "representations": lines,
            "conditions": {"speed_min_rpm": 1000, "speed_max_rpm": 3000, "temperature_max_c": 45},
        },
    )
    return {"equipment_id": equipment_id, "model_id": model_id, "version_id": version["id"]}


# --- the equipment record ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("patch", "loc_end", "text"),
    [
        ({"mass_properties": {**MASS, "mass_kg": 0}}, "mass_kg", "greater than 0"),
        ({"mass_properties": {**MASS, "cg_m": [0, 0, math.inf]}}, "cg_m", "finite"),
        # symmetric and a positive diagonal, but an eigenvalue below zero (diagonal checks miss it)
        (
            {"mass_properties": {**MASS, "inertia_kgm2": [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}},
            "inertia_kgm2",
            "positive semi-definite",
        ),
        (
            {"mass_properties": {**MASS, "inertia_kgm2": [[1, 0, 0], [0, 1, 0], [0, 0, 3]]}},
            "inertia_kgm2",
            "triangle inequality",
        ),
        ({"interface": {**INTERFACE, "origin_m": [0, "x", 0]}}, "origin_m", "number"),
        (
            {"interface": {**INTERFACE, "axes_in_mechanical_frame": [[1, 0, 0], [0, 1, 0], [0, 1, 0]]}},
            "axes_in_mechanical_frame",
            "orthonormal",
        ),
        (
            {"interface": {**INTERFACE, "axes_in_mechanical_frame": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}},
            "axes_in_mechanical_frame",
            "right-handed",
        ),
    ],
)
def test_bad_mass_properties_or_frame_are_a_422_naming_the_field(
    world: World, wheel: dict[str, Any], patch: dict[str, Any], loc_end: str, text: str
) -> None:
    r = world.a.patch(
        f"{world.base}/equipment/{wheel['equipment_id']}",
        content=json.dumps(patch),  # Infinity is not JSON, but a careless client sends it
        headers={"content-type": "application/json"},
    )
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert any(loc_end in [str(p) for p in loc] for loc in problem_locs(r.json())), r.json()
    assert text in json.dumps(r.json()), r.json()


def test_the_frame_and_mass_properties_are_editable_and_in_the_export(
    world: World, wheel: dict[str, Any]
) -> None:
    r = world.a.get(f"{world.base}/equipment/{wheel['equipment_id']}")
    assert r.json()["interface"] == INTERFACE and r.json()["mass_properties"] == MASS
    doc = _export(world, wheel["model_id"], wheel["version_id"]).json()
    eq = doc["model"]["equipment"]
    frame = eq["interface_frame"]
    assert frame["origin_m"] == INTERFACE["origin_m"] and frame["components"] == [
        "Fx",
        "Fy",
        "Fz",
        "Mx",
        "My",
        "Mz",
    ]
    assert frame["axes_in_mechanical_frame"] == INTERFACE["axes_in_mechanical_frame"]
    mp = eq["mass_properties"]
    assert mp["frame"] == "interface" and mp["mass_kg"] == 4.2 and mp["units"]["mass_kg"] == "kg"
    assert np.allclose(mp["static_mass_matrix"], eq_ii_1_38(MASS), rtol=1e-13, atol=1e-16)
    c = np.array(MASS["cg_m"])
    expected_p = np.array(MASS["inertia_kgm2"]) + 4.2 * (c @ c * np.eye(3) - np.outer(c, c))
    assert np.allclose(mp["inertia_about_reference_point_kg_m2"], expected_p, rtol=1e-13)
    assert np.allclose(mp["inertia_about_centre_of_mass_kg_m2"], MASS["inertia_kgm2"], rtol=1e-13)
    # the matrix is symmetric positive definite, as a rigid body's must be
    matrix = np.array(mp["static_mass_matrix"])
    assert np.array_equal(matrix, matrix.T) and np.all(np.linalg.eigvalsh(matrix) > 0)
    # equipment without mass properties: null, and the document says why
    bare = world.a.post(
        f"{world.base}/equipment", json={"kind": "reaction_wheel", "name": "RW-S bare"}
    ).json()
    model_id = new_model(world, name="bare", equipment_id=bare["id"])
    v = new_version(
        world,
        model_id,
        {
            "representations": [
                LineSpectrum(
                    axis="Fx", unit="N", freq_hz=(1.0,), amplitude=(1.0,), amplitude_meaning="rms"
                ).to_dict()
            ]
        },
    )
    bare_doc = _export(world, model_id, v["id"]).json()
    assert bare_doc["model"]["equipment"]["mass_properties"] is None
    assert "no mass properties" in bare_doc["model"]["equipment"]["mass_properties_missing"]


def test_the_nastran_deck_states_the_frame_and_mass_properties(world: World, wheel: dict[str, Any]) -> None:
    text = _export(world, wheel["model_id"], wheel["version_id"], format="bdf").text
    comments = [line for line in text.splitlines() if line.startswith("$")]
    assert "$ mass [kg] 4.2; centre of mass [m] [0.01, -0.02, 0.065]" in comments
    assert any("origin in the mechanical frame [m]: [0.0, 0.0, -0.05]" in c for c in comments)


def test_mass_properties_travel_in_mat_and_hdf5(world: World, wheel: dict[str, Any]) -> None:
    import io

    import h5py
    import scipy.io

    mat = scipy.io.loadmat(
        io.BytesIO(_export(world, wheel["model_id"], wheel["version_id"], format="mat").content),
        simplify_cells=True,
    )
    assert np.allclose(
        mat["equipment"]["mass_properties"]["static_mass_matrix"], eq_ii_1_38(MASS), rtol=1e-13
    )
    assert np.isclose(mat["conditions"]["speed_max_rad_s"], 3000 * RPM)
    with h5py.File(
        io.BytesIO(_export(world, wheel["model_id"], wheel["version_id"], format="h5").content), "r"
    ) as f:
        ds = f["equipment/static_mass_matrix"]
        assert ds.attrs["unit"].startswith("rows Fx") and np.allclose(ds[()], eq_ii_1_38(MASS), rtol=1e-13)
        assert f["equipment"].attrs["mass_kg"] == 4.2
        assert np.array_equal(f["equipment/origin_m"][()], INTERFACE["origin_m"])


# --- units, conditions, phases ----------------------------------------------------------------------------


def test_conditions_are_si_and_every_field_names_its_unit(world: World, wheel: dict[str, Any]) -> None:
    doc = _export(world, wheel["model_id"], wheel["version_id"]).json()
    cond = doc["conditions"]
    assert cond["speed_min_rad_s"] == 1000 * RPM and cond["speed_max_rad_s"] == 3000 * RPM
    assert cond["speed_min_rpm"] == 1000  # kept as the display value
    assert cond["temperature_max_c"] == 45 and cond["units"]["temperature_max_c"] == "degC"
    numeric = [k for k, v in cond.items() if k != "units" and (v is None or isinstance(v, (int, float)))]
    assert set(numeric) <= set(cond["units"])
    units = doc["units"]["representations"]
    assert units[0] == {"freq_hz": "Hz", "amplitude": "N 0-p worst window", "phase_rad": "rad"}
    assert units[1]["amplitude"] == "N m rms"


def test_every_numeric_field_of_every_kind_has_a_unit(world: World) -> None:
    model_id = new_model(world, name="units of every kind")
    v = new_version(world, model_id, {"representations": [m.to_dict() for m in examples()]})
    doc = _export(world, model_id, v["id"]).json()
    for rep, units in zip(doc["representations"], doc["units"]["representations"], strict=True):
        for key, value in rep.items():
            numbers = isinstance(value, (int, float)) and not isinstance(value, bool)
            numbers = numbers or (isinstance(value, list) and value and not isinstance(value[0], str))
            if numbers and key != "version":
                assert key in units, (rep["kind"], key)
    by_axis = {
        r["axis"]: u for r, u in zip(doc["representations"], doc["units"]["representations"], strict=True)
    }
    assert by_axis["Fy"]["values"] == "N^2/Hz" and by_axis["Mx"]["values"] == "N m rms"
    assert by_axis["Fx-harmonic"]["coefficient"] == "kg m" and by_axis["Mz-impulse"]["amplitude"] == "N m s"


def test_phases_say_given_relative_or_why_not(world: World, wheel: dict[str, Any]) -> None:
    doc = _export(world, wheel["model_id"], wheel["version_id"]).json()
    fx, mz = doc["phases"]
    assert fx["phase"] == "given" and fx["field"] == "phase_rad" and "t = 0" in fx["reference"]
    assert mz["phase"] == "none" and mz["reason"] == "entered without phases"


# --- the cross-spectral matrix ---------------------------------------------------------------------------

AXES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
UNITS = ("N", "N", "N", "N m", "N m", "N m")


@pytest.fixture(scope="module")
def continuous(world: World) -> dict[str, Any]:
    """Six correlated channels (a shared source, delayed and scaled per axis, plus independent noise): a
    continuous PSD model with its 6×6 matrix, imported from a document."""
    rng = np.random.default_rng(17)
    fs, n = 256.0, 4096
    common = rng.standard_normal(n + 16)
    x = np.stack(
        [0.5 * (k + 1) * common[16 - k : 16 - k + n] + 0.1 * rng.standard_normal(n) for k in range(6)]
    )
    matrix = cross_spectral_matrix(x, fs, channels=AXES, units=UNITS, segment_samples=256)
    reps = [
        ContinuousSpectrum(
            axis=a,
            unit=u,
            form="psd",
            freq_hz=tuple(float(f) for f in matrix.freq_hz),
            values=tuple(float(v) for v in matrix.psd[i]),
        ).to_dict()
        for i, (a, u) in enumerate(zip(AXES, UNITS, strict=True))
    ]
    model_id = new_model(world, name="continuous with its matrix")
    body = {"schema": "dmhub.disturbance-model/1", "representations": reps, "cross_spectra": matrix.to_dict()}
    r = world.a.post(f"{world.base}/models/{model_id}/import-version", json=body)
    assert r.status_code == 201, r.text
    return {"model_id": model_id, "version_id": r.json()["id"], "matrix": matrix}


def test_the_cross_spectral_matrix_is_exported_hermitian_with_its_grid_and_units(
    world: World, continuous: dict[str, Any]
) -> None:
    doc = _export(world, continuous["model_id"], continuous["version_id"]).json()
    cs = doc["cross_spectra"]
    csd = np.array(cs["real"]) + 1j * np.array(cs["imag"])
    assert csd.shape == (len(cs["freq_hz"]), 6, 6)
    assert np.allclose(csd, np.conj(np.swapaxes(csd, 1, 2)), rtol=0, atol=1e-15 * np.abs(csd).max())
    assert np.all(np.linalg.eigvalsh(csd)[:, 0] > -1e-12 * np.abs(csd).max())  # PSD per bin
    assert np.allclose(
        np.diagonal(csd, axis1=1, axis2=2).real.T, [r["values"] for r in doc["representations"]]
    )
    assert (
        doc["units"]["cross_spectra"]["csd"][0][3] == "N·N m/Hz"
        and doc["units"]["cross_spectra"]["freq_hz"] == "Hz"
    )
    assert doc["units"]["cross_spectra"]["csd"][3][3] == "(N m)^2/Hz"
    phases = {p["axis"]: p for p in doc["phases"]}
    assert phases["Fy"]["phase"] == "relative" and phases["Fy"]["field"] == "cross_spectra"
    # y_k = (k+1)/2·s(t − k/fs) + noise: arg S_0k = −2π f k/fs where the coherence is high
    f = np.array(cs["freq_hz"])
    band = (f > 5) & (f < 60)
    expected = np.angle(np.exp(-2j * np.pi * f[band] * 3 / 256.0))
    assert np.allclose(np.angle(csd[band, 0, 3] * np.exp(-1j * expected)), 0, atol=0.1)


def test_a_psd_without_a_matrix_says_why_it_has_no_phase(world: World) -> None:
    model_id = new_model(world, name="psd alone")
    rep = ContinuousSpectrum(axis="Fx", unit="N", form="psd", freq_hz=(1.0, 2.0), values=(1.0, 2.0)).to_dict()
    v = new_version(world, model_id, {"representations": [rep]})
    (entry,) = _export(world, model_id, v["id"]).json()["phases"]
    assert entry["phase"] == "none" and "no cross-spectral matrix" in entry["reason"]


# --- the JSON Schema --------------------------------------------------------------------------------------


def test_the_schema_is_public_cacheable_draft_2020_12_and_named_by_the_document(
    world: World, wheel: dict[str, Any]
) -> None:
    from fastapi.testclient import TestClient

    anonymous = TestClient(world.app, base_url="http://127.0.0.1")
    r = anonymous.get(SCHEMA_URL)
    assert r.status_code == 200 and r.headers["content-type"].startswith("application/schema+json")
    assert "max-age" in r.headers["cache-control"] and r.headers["etag"]
    schema = r.json()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert schema["$id"] == f"http://127.0.0.1{SCHEMA_URL}"
    jsonschema_rs.meta.validate(schema) if hasattr(jsonschema_rs, "meta") else None
    doc = _export(world, wheel["model_id"], wheel["version_id"]).json()
    assert doc["schema_url"] == schema["$id"]


def test_every_export_validates_and_the_schema_refuses_what_is_wrong(
    world: World, validator: Any, wheel: dict[str, Any], continuous: dict[str, Any]
) -> None:
    model_id = new_model(world, name="schema: every kind")
    v = new_version(world, model_id, {"representations": [m.to_dict() for m in examples()]})
    docs = [
        _export(world, model_id, v["id"]).json(),
        _export(world, wheel["model_id"], wheel["version_id"]).json(),
        _export(world, continuous["model_id"], continuous["version_id"]).json(),
    ]
    assert {r["kind"] for r in docs[0]["representations"]} >= {
        "line_spectrum",
        "continuous_spectrum",
        "sine_series",
        "fourier_series",
        "ideal_waveform",
        "measured_waveform",
        "statistics",
        "harmonic_model",
        "speed_spectrum",
    }
    for doc in docs:
        assert _errors(validator, doc) == []
    bad = json.loads(json.dumps(docs[1]))
    bad["representations"][0]["frequency_hz"] = [1.0]  # not a field of a line spectrum
    bad["model"]["equipment"]["mass_properties"]["mass_kg"] = -1.0
    bad["phases"][1]["reason"] = None
    errors = _errors(validator, bad)
    assert any("representations/0" in e for e in errors)
    assert any("mass_kg" in e for e in errors) and any("phases/1" in e for e in errors)


def test_the_demo_models_validate_and_reimport(world: World, validator: Any) -> None:
    with world.app.state.db.session() as s:
        demo = load_demo_models(
            s,
            settings=world.app.state.settings,
            project_id=world.demo.project_id,
            campaign=world.campaign,
            supplier_id=world.demo.user_ids["supplier_a"],
            reviewer_id=world.demo.user_ids["reviewer"],
            requirement_set_id=world.requirement_set_id,
        )
    versions = world.a.get(f"{world.base}/models/{demo.model_id}/versions").json()
    items = versions["items"] if isinstance(versions, dict) else versions
    assert len(items) >= 2
    target = new_model(world, name="demo re-imported")
    for v in items:
        doc = _export(world, str(demo.model_id), v["id"]).json()
        assert _errors(validator, doc) == []
        r = world.a.post(f"{world.base}/models/{target}/import-version", json=doc)
        assert r.status_code == 201, r.text
        assert r.json()["content_sha256"] == doc["content_sha256"]


def test_the_import_accepts_what_the_export_writes_and_checks_the_derived_speeds(
    world: World, wheel: dict[str, Any], continuous: dict[str, Any]
) -> None:
    for ids in (wheel, continuous):
        doc = _export(world, ids["model_id"], ids["version_id"]).json()
        target = new_model(world, name=f"re-import {ids['version_id'][:8]}")
        r = world.a.post(f"{world.base}/models/{target}/import-version", json=doc)
        assert r.status_code == 201, r.text
        assert r.json()["content_sha256"] == doc["content_sha256"]
    doc = _export(world, wheel["model_id"], wheel["version_id"]).json()
    doc["conditions"]["speed_min_rad_s"] = 1.0  # not 1000 rpm
    r = world.a.post(f"{world.base}/models/{wheel['model_id']}/import-version", json=doc)
    assert r.status_code == 422 and problem_locs(r.json()) == [["body", "conditions", "speed_min_rad_s"]]
    # rad/s alone is enough (converted to the stored rpm)
    del doc["conditions"]["speed_min_rpm"], doc["content_sha256"]
    doc["conditions"]["speed_min_rad_s"] = 1000 * RPM
    r = world.a.post(f"{world.base}/models/{wheel['model_id']}/import-version", json=doc)
    assert r.status_code == 201 and r.json()["conditions"]["speed_min_rpm"] == 1000
