"""Every dynamics representation kind (wheel analytical model, isolated gyro lines, cryocooler opposed pair,
stepper drive) in a disturbance-model version exports in every format — JSON, CSV, MAT, HDF5 — with the
layouts of :mod:`dmhub.disturbance_models.document`, values compared exactly (read back with json, csv,
scipy.io.loadmat and h5py), and the JSON document and the ``document_json`` inside MAT and HDF5 re-import
to the same representations, bit for bit."""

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

from dmhub.disturbance_models.document_fields import DYNAMICS_FIELD_UNITS, field_unit
from dmhub.science.dynamics.representations import (
    CryocoolerPairModel,
    IsolatedGyroLines,
    StepperDriveModel,
    WheelAnalyticalModel,
)
from dmhub.science.representations import representation_from_dict
from tests.dynamics.conftest import World

STRUCTURE = {
    "rotor_mass_kg": 3.2,
    "radial_stiffness_n_m": 2.0e7,
    "radial_damping_n_s_m": 350.0,
    "i_rr_kg_m2": 0.011,
    "i_zz_kg_m2": 0.0195,
    "rocking_stiffness_n_m_rad": 9.0e3,
    "rocking_damping_n_m_s_rad": 0.6,
}


def examples() -> list[Any]:
    """One of every dynamics kind (two wheel models: with and without phases and labels), awkward
    numbers included (0.1 + 0.2, 1/3, a subnormal), each on its own axis."""
    return [
        WheelAnalyticalModel(
            axis="Fx",
            unit="N",
            **STRUCTURE,
            h=(1.0, 2.0, 4.87),
            coefficient=(2.5e-6, 1.5e-7, 5e-324),
            speed_min_rad_s=0.0,
            speed_max_rad_s=628.3,
        ),
        WheelAnalyticalModel(
            axis="My",
            unit="N m",
            **STRUCTURE,
            h=(1.0, 1 / 3),
            coefficient=(0.1 + 0.2, 7e-9),
            speed_unit="Hz",
            phase_rad=(-math.pi, 1e-17),
            labels=("1N", "ç cage"),
            sense="backward",
            transmitted="spring_only",
        ),
        IsolatedGyroLines(
            axis="Fz",
            unit="N",
            spin_rate_hz=(155.0, 155.3, 155.7),
            imbalance_force_n=(0.01, 0.012, 1 / 3),
            natural_freq_hz=60.0,
            damping_ratio=0.1,
            phase_rad=(0.0, 2.0, -1.0),
            labels=("gyro 1", "gyro 2", "gyro 3"),
        ),
        CryocoolerPairModel(
            axis="Fz-cryo",
            unit="N",
            drive_freq_hz=50.0,
            mass_kg=0.5,
            damping_n_s_m=20.0,
            stiffness_n_m=4e4,
            force_amplitude_n=30.0,
            delta_mass_kg=0.1 + 0.2 - 0.3,
            delta_stiffness_n_m=400.0,
            delta_phase_rad=0.01,
            cubic_stiffness_n_m3=1e9,
            n_harmonics=5,
        ),
        StepperDriveModel(
            axis="Mz",
            unit="N m",
            pulse_rate_hz=1 / 0.0156,
            pulse_width_s=0.005,
            motor_model="magnetic_spring",
            motor_inertia_kg_m2=2e-5,
            load_inertia_kg_m2=5.0,
            gear_stiffness_n_m_rad=5e4,
            gear_damping_n_m_s_rad=60.0,
            gear_ratio=100.0,
            direction="ccw",
            step_angle_rad=math.radians(7.5),
            energized_stiffness_n_m_rad=0.5,
            detent_stiffness_n_m_rad=0.02,
            settle_s=0.5,
            record_periods=3,
        ),
    ]


AXES = [m.axis for m in examples()]
KINDS = {m.axis: m.kind for m in examples()}

WHEEL = {"kind": "reaction_wheel", "name": "RW for the dynamics exports"}


@pytest.fixture(scope="module")
def version(world: World) -> dict[str, Any]:
    r = world.a.post(f"{world.base}/equipment", json=WHEEL)
    assert r.status_code == 201, r.text
    eq = r.json()["id"]
    r = world.a.post(
        f"{world.base}/equipment/{eq}/models", json={"item": "disturbance_vibration", "name": "dynamics"}
    )
    assert r.status_code == 201, r.text
    model_id = r.json()["id"]
    body = {"representations": [m.to_dict() for m in examples()], "notes": "every dynamics kind"}
    r = world.a.post(f"{world.base}/models/{model_id}/versions", json=body)
    assert r.status_code == 201, r.text
    v = r.json()
    url = f"{world.base}/models/{model_id}/versions/{v['id']}/export"
    return {"model_id": model_id, "equipment_id": eq, "version": v, "url": url}


def _export(world: World, version: dict[str, Any], fmt: str, axis: str | None = None) -> Any:
    params = {"format": fmt, **({"axis": axis} if axis else {})}
    r = world.a.get(version["url"], params=params)
    assert r.status_code == 200, r.text
    return r


def _reimport(world: World, version: dict[str, Any], doc: dict[str, Any]) -> list[dict[str, Any]]:
    r = world.a.post(f"{world.base}/models/{version['model_id']}/import-version", json=doc)
    assert r.status_code == 201, r.text
    out: list[dict[str, Any]] = r.json()["representations"]
    assert r.json()["content_sha256"] == version["version"]["content_sha256"]
    return out


def _same_as_sent(back: list[dict[str, Any]]) -> None:
    for sent, got in zip(examples(), back, strict=True):
        assert got == sent.to_dict(), sent.kind
        assert representation_from_dict(got) == sent  # every float bit for bit


def test_the_version_stores_every_dynamics_kind_exactly(version: dict[str, Any]) -> None:
    _same_as_sent(version["version"]["representations"])
    assert set(version["version"]["kinds"]) == set(DYNAMICS_FIELD_UNITS)


# --- JSON ---------------------------------------------------------------------------------------------------


def test_json_export_reimports_every_kind(world: World, version: dict[str, Any]) -> None:
    doc = _export(world, version, "json").json()
    _same_as_sent(doc["representations"])
    _same_as_sent(_reimport(world, version, doc))


# --- CSV ----------------------------------------------------------------------------------------------------


def _csv(text: str) -> tuple[dict[str, Any], list[list[str]]]:
    comments: dict[str, Any] = {}
    for line in text.splitlines():
        if line.startswith("# "):
            key, value = line[2:].split(": ", 1)
            comments.setdefault(key, json.loads(value))  # the first "version" is the model version's
    rows = list(csv.reader(line for line in text.splitlines() if not line.startswith("#")))
    return comments, rows


@pytest.mark.parametrize("axis", AXES)
def test_csv_layout_of_each_kind(world: World, version: dict[str, Any], axis: str) -> None:
    rep = next(m for m in examples() if m.axis == axis).to_dict()
    comments, rows = _csv(_export(world, version, "csv", axis).text)
    assert comments["schema"] == "dmhub.disturbance-model/1" and comments["kind"] == rep["kind"]
    assert comments["content_sha256"] == version["version"]["content_sha256"]
    header, table = rows[0], rows[1:]
    kind = rep["kind"]
    if kind in ("cryocooler_opposed_pair", "stepper_drive"):
        # every field is a comment line with its JSON value, and a row of the field, value, unit table
        for key, value in rep.items():
            if key != "version":  # the first "# version" line is the model version's number
                assert comments[key] == value, key
        assert header == ["field", "value", "unit"]
        fields = [k for k in rep if k not in ("kind", "version", "axis", "unit")]
        assert [row[0] for row in table] == fields
        for name, value, unit in table:
            expected = rep[name]
            if isinstance(expected, str):
                assert value == expected and unit == ""
            else:
                assert float(value) == expected and type(expected)(value) == expected
                assert unit == DYNAMICS_FIELD_UNITS[kind][name]
        units = dict((row[0], row[2]) for row in table)
        if kind == "stepper_drive":
            assert units["gear_stiffness_n_m_rad"] == "N m/rad" and units["load_inertia_kg_m2"] == "kg m^2"
        else:
            assert units["cubic_stiffness_n_m3"] == "N/m^3" and units["force_amplitude_n"] == "N 0-p"
        return
    # scalars as comments, the lists as the table
    for key, value in rep.items():
        if not isinstance(value, list) and key != "version":
            assert comments[key] == value, key
    if kind == "wheel_analytical_model":
        columns = {"h": "h", "coefficient": f"coefficient [{rep['coefficient_unit']}]"}
        fields = {"h": "h", "coefficient": "coefficient", "phase_rad": "phase_rad", "label": "labels"}
    else:
        columns = {"spin_rate_hz": "spin_rate_hz", "imbalance_force": "imbalance_force [N 0-p]"}
        fields = {
            "spin_rate_hz": "spin_rate_hz",
            "imbalance_force": "imbalance_force_n",
            "phase_rad": "phase_rad",
            "label": "labels",
        }
    if rep["phase_rad"] is not None:
        columns["phase_rad"] = "phase_rad"
    if rep["labels"]:
        columns["label"] = "label"
    assert header == list(columns.values())
    assert len(table) == len(rep[fields[next(iter(columns))]])
    for j, name in enumerate(columns):
        got = [row[j] for row in table]
        if name == "label":
            assert got == rep["labels"]
        else:
            assert [float(x) for x in got] == rep[fields[name]]  # repr round-trips every double
    if axis == "Fx":
        assert header == ["h", "coefficient [kg m]"]
    if axis == "My":
        assert header == ["h", "coefficient [N m/Hz^2]", "phase_rad", "label"]


# --- MAT ----------------------------------------------------------------------------------------------------


def _mat_field_equal(got: Any, expected: Any) -> None:
    if expected is None:
        assert np.size(got) == 0
    elif isinstance(expected, list) and all(isinstance(v, str) for v in expected) and expected:
        assert list(np.atleast_1d(got)) == expected
    elif isinstance(expected, list):
        arr = np.atleast_1d(np.asarray(got, dtype=np.float64))
        assert arr.dtype == np.float64 and np.array_equal(arr, np.asarray(expected, dtype=np.float64))
    elif isinstance(expected, str):
        assert got == expected
    else:
        assert float(got) == expected


@pytest.mark.parametrize("axis", AXES)
def test_mat_struct_of_each_kind(world: World, version: dict[str, Any], axis: str) -> None:
    mat = scipy.io.loadmat(io.BytesIO(_export(world, version, "mat").content), simplify_cells=True)
    assert list(mat["axes"]) == AXES
    i = AXES.index(axis)
    rep = examples()[i].to_dict()
    struct = mat["representations"][i]
    assert set(struct) == set(rep) | {"units"}
    for key, value in rep.items():
        _mat_field_equal(struct[key], value)
    expected_units = {k: field_unit(rep, k) for k in DYNAMICS_FIELD_UNITS[rep["kind"]] if k in rep}
    assert struct["units"] == expected_units
    if axis == "My":
        assert struct["units"]["coefficient"] == "N m/Hz^2" and struct["units"]["i_rr_kg_m2"] == "kg m^2"


def test_mat_document_json_reimports(world: World, version: dict[str, Any]) -> None:
    mat = scipy.io.loadmat(io.BytesIO(_export(world, version, "mat").content), simplify_cells=True)
    doc = json.loads(mat["document_json"])
    assert mat["content_sha256"] == doc["content_sha256"] == version["version"]["content_sha256"]
    _same_as_sent(doc["representations"])
    _same_as_sent(_reimport(world, version, doc))


# --- HDF5 ---------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("axis", AXES)
def test_hdf5_group_of_each_kind(world: World, version: dict[str, Any], axis: str) -> None:
    i = AXES.index(axis)
    rep = examples()[i].to_dict()
    with h5py.File(io.BytesIO(_export(world, version, "h5").content), "r") as f:
        g = f[f"representations/{i}_{axis}"]
        units = json.loads(g.attrs["units_json"])
        assert units == {k: field_unit(rep, k) for k in DYNAMICS_FIELD_UNITS[rep["kind"]] if k in rep}
        for key, value in rep.items():
            if isinstance(value, list) and value and all(isinstance(v, str) for v in value):
                assert list(g[key].asstr()[()]) == value
            elif isinstance(value, list):
                ds = g[key]
                assert ds.dtype == np.float64 and np.array_equal(ds[()], np.asarray(value, dtype=np.float64))
                assert ds.attrs["unit"] == field_unit(rep, key)
            elif value is None:
                assert g.attrs[key] == "null"
            elif isinstance(value, str):
                assert g.attrs[key] == value
            else:
                got = g.attrs[key]
                assert got == value and type(value)(got) == value
                if isinstance(value, int):
                    assert np.asarray(got).dtype == np.int64
    if axis == "Fz":
        assert units["imbalance_force_n"] == "N 0-p" and units["natural_freq_hz"] == "Hz"


def test_hdf5_document_json_reimports_and_is_deterministic(world: World, version: dict[str, Any]) -> None:
    content = _export(world, version, "h5").content
    assert _export(world, version, "h5").content == content  # no timestamps: the same bytes
    with h5py.File(io.BytesIO(content), "r") as f:
        doc = json.loads(f.attrs["document_json"])
        assert f.attrs["content_sha256"] == doc["content_sha256"]
    _same_as_sent(doc["representations"])
    _same_as_sent(_reimport(world, version, doc))
