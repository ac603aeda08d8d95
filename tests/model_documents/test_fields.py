"""The field list of the electronic data (§9.1 ④: "definition and unit of every number in the electronic
data"): the template names every field of the ``dmhub.disturbance-model/1`` document of a version — for
every representation kind, the §6.3 kinds and the dynamics models — with the schema's definition and unit,
and the completeness check lists exactly what a document lacks. No database: transient rows."""

from __future__ import annotations

import math
import uuid
from datetime import UTC, datetime
from typing import Any

import pytest

from dmhub.disturbance_models import document
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.equipment.models import Equipment
from dmhub.model_documents import service
from dmhub.model_documents.completeness import missing_in, own_text
from dmhub.science.dynamics.representations import (
    CryocoolerPairModel,
    IsolatedGyroLines,
    StepperDriveModel,
    WheelAnalyticalModel,
)
from dmhub.science.representations import LineSpectrum, VariationRecord, representation_kinds
from tests.disturbance_models.test_versions_api import examples as core_examples

STRUCTURE = {
    "rotor_mass_kg": 3.2,
    "radial_stiffness_n_m": 2.0e7,
    "radial_damping_n_s_m": 350.0,
    "i_rr_kg_m2": 0.011,
    "i_zz_kg_m2": 0.0195,
    "rocking_stiffness_n_m_rad": 9.0e3,
    "rocking_damping_n_m_s_rad": 0.6,
}


def dynamics_examples() -> list[Any]:
    """One of every dynamics kind (§6.3.3); the wheel twice (Ω in rad/s and in Hz)."""
    return [
        WheelAnalyticalModel(axis="Fx", unit="N", **STRUCTURE, h=(1.0, 2.0), coefficient=(2.5e-6, 1.5e-7)),
        WheelAnalyticalModel(
            axis="My",
            unit="N m",
            **STRUCTURE,
            h=(1.0,),
            coefficient=(7e-9,),
            speed_unit="Hz",
            phase_rad=(0.5,),
            labels=("1N",),
            sense="backward",
            transmitted="spring_only",
        ),
        IsolatedGyroLines(
            axis="Fz",
            unit="N",
            spin_rate_hz=(155.0, 155.3),
            imbalance_force_n=(0.01, 0.012),
            natural_freq_hz=60.0,
            damping_ratio=0.1,
        ),
        CryocoolerPairModel(
            axis="Fz-cryo",
            unit="N",
            drive_freq_hz=50.0,
            mass_kg=0.5,
            damping_n_s_m=20.0,
            stiffness_n_m=4e4,
            force_amplitude_n=30.0,
            delta_stiffness_n_m=400.0,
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


CONDITIONS = {
    "speed_min_rpm": 500.0,
    "speed_max_rpm": 4000.0,
    "mode": "constant speed",
    "temperature_min_c": None,
    "temperature_max_c": None,
    "notes": "",
}


def _version(reps: list[dict[str, Any]], variation: dict[str, Any] | None = None) -> ModelVersion:
    return ModelVersion(
        id=uuid.uuid4(),
        model_id=uuid.uuid4(),
        number=1,
        state="draft",
        conditions=dict(CONDITIONS),
        representations=reps,
        variation=variation,
        provenance={"method": "manual", "sources": []},
        notes="",
        software_version="test",
        content_sha256="0" * 64,
        created_at=datetime(2026, 12, 14, tzinfo=UTC),
    )


def _model_and_equipment() -> tuple[DisturbanceModel, Equipment]:
    equipment = Equipment(
        id=uuid.uuid4(), kind="reaction_wheel", name="RW test", type_designation="T", serial="1", build="EM"
    )
    model = DisturbanceModel(id=uuid.uuid4(), item="disturbance_vibration", name="m", description="")
    return model, equipment


ALL = [m.to_dict() for m in core_examples() + dynamics_examples()]
VARIATION = {"record": VariationRecord(method="margin", n_inputs=2, factor=1.5).to_dict(), "inputs": []}


def _names_in_the_document(version: ModelVersion) -> set[str]:
    """The delivered content's fields, read off the exported JSON document itself."""
    model, equipment = _model_and_equipment()
    doc = document.document(version, model, equipment)
    names = {f"conditions.{k}" for k in doc["conditions"]}
    names |= {"representations[].kind", "representations[].version"}
    for rep in doc["representations"]:
        names |= {f"representations[{rep['kind']}].{k}" for k in rep if k not in ("kind", "version")}
    if doc["variation"] is not None:
        names |= {f"variation.record.{k}" for k in doc["variation"]["record"]}
        names.add("variation.inputs")
    return names


def test_the_examples_hold_every_registered_kind() -> None:
    assert {r["kind"] for r in ALL} == set(representation_kinds())


def test_the_template_names_every_field_of_the_electronic_data_of_every_kind() -> None:
    version = _version(ALL, VARIATION)
    model, equipment = _model_and_equipment()
    fields = service.template(version, model, equipment)["fields"]
    names = [f["name"] for f in fields]
    assert len(names) == len(set(names))
    assert set(names) == _names_in_the_document(version)


@pytest.mark.parametrize("rep", ALL, ids=lambda r: f"{r['kind']}:{r['axis']}")
def test_each_kind_alone_is_fully_defined_by_the_schema(rep: dict[str, Any]) -> None:
    version = _version([rep])
    fields = service.electronic_fields(version)
    assert {f.name for f in fields} == _names_in_the_document(version)
    blank = [f.name for f in fields if not f.definition.strip() or not f.unit.strip()]
    assert blank == []
    assert missing_in({}, [f.as_dict() for f in fields], [f.name for f in fields]) == [
        {
            "loc": ["document", "sections", s],
            "msg": f"section {service.SECTION_TITLES[s]} has nothing: write it",
        }
        for s in service.SECTIONS
    ]


def test_units_follow_from_the_representation() -> None:
    reps = [
        LineSpectrum(
            axis=a, unit=u, freq_hz=(50.0,), amplitude=(0.2,), amplitude_meaning="0-p worst window"
        ).to_dict()
        for a, u in (("Fx", "N"), ("Fy", "N"), ("Mx", "N m"))
    ]
    units = {f.name: f.unit for f in service.electronic_fields(_version(reps))}
    assert units["representations[line_spectrum].amplitude"] == (
        "N 0-p (worst window) (Fx, Fy); N m 0-p (worst window) (Mx)"
    )
    assert units["representations[line_spectrum].freq_hz"] == "Hz"
    assert units["representations[line_spectrum].phase_rad"] == "rad"
    assert units["representations[line_spectrum].labels"] == "—"
    assert units["conditions.speed_max_rpm"] == "rpm"
    assert units["conditions.temperature_min_c"] == "°C"
    by_name = {f.name: f.unit for f in service.electronic_fields(_version(ALL))}
    assert by_name["representations[continuous_spectrum].values"] == (
        "N²/Hz (Fy); N 0-p per 0.1 Hz (Fy-amp); N m rms per 0.7 Hz (Mx)"
    )
    assert by_name["representations[harmonic_model].coefficient"] == "kg m"
    assert by_name["representations[wheel_analytical_model].coefficient"] == "kg m (Fx); N m/Hz^2 (My)"
    assert by_name["representations[measured_waveform].max_rate_per_s"] == "N/s"


def test_an_unknown_field_is_listed_with_a_blank_unit_for_the_supplier() -> None:
    rep = LineSpectrum(
        axis="Fx", unit="N", freq_hz=(1.0,), amplitude=(1.0,), amplitude_meaning="rms"
    ).to_dict()
    rep["mystery_gain"] = 3.0  # a field the schema does not describe
    spec = next(f for f in service.electronic_fields(_version([rep])) if f.name.endswith(".mystery_gain"))
    assert (spec.definition, spec.unit) == ("", "")


def test_completeness_lists_exactly_what_is_missing() -> None:
    version = _version(ALL[:1])  # one line spectrum with a variation record
    fields = [f.as_dict() for f in service.electronic_fields(version)]
    fields = [f for f in fields if f["name"] != "conditions.notes"]  # removed
    for f in fields:
        if f["name"] == "representations[line_spectrum].freq_hz":
            f["unit"] = "  "
        if f["name"] == "conditions.mode":
            f["definition"], f["unit"] = "", ""
    fields.append({"name": "my.extra", "definition": "", "unit": ""})  # extra fields are not checked
    sections = {
        "overview": "The wheel.",
        "requirements": "<!-- guidance only -->\n\n{{compliance}}\n",
        "representation": "",
        "usage": "{{conditions}} and this sentence",
    }
    names = [f.name for f in service.electronic_fields(version)]
    assert missing_in(sections, fields, names) == [
        {
            "loc": ["document", "sections", "requirements"],
            "msg": "section ② Requirement items answered has only the template's guidance and directives: "
            "write it",
        },
        {
            "loc": ["document", "sections", "representation"],
            "msg": "section ③ Representation per item has nothing: write it",
        },
        {
            "loc": ["document", "fields", "conditions.mode"],
            "msg": "definition and unit are blank (— for text, 1 for a pure number)",
        },
        {
            "loc": ["document", "fields", "conditions.notes"],
            "msg": "not defined: add its definition and unit",
        },
        {
            "loc": ["document", "fields", "representations[line_spectrum].freq_hz"],
            "msg": "unit is blank (— for text, 1 for a pure number)",
        },
    ]


def test_guidance_and_directives_are_not_own_text() -> None:
    assert own_text("<!-- a\nmulti-line\ncomment -->\n{{parameters}}\n\n{{ figure:lines }}\n") == ""
    assert own_text("<!-- unterminated guidance") == ""
    assert own_text("text <!-- note --> more") == "text  more"


def test_the_template_has_guidance_and_directives_only() -> None:
    version = _version(ALL[:1])
    model, equipment = _model_and_equipment()
    t = service.template(version, model, equipment)
    assert set(t["sections"]) == set(service.SECTIONS)
    assert all(own_text(text) == "" for text in t["sections"].values())
    assert "{{parameters}}" in t["sections"]["representation"]
    assert "{{figure:lines}}" in t["sections"]["representation"]
    assert "{{fields}}" in t["sections"]["usage"] and "{{conditions}}" in t["sections"]["usage"]
    assert "{{compliance}}" in t["sections"]["requirements"]
    assert "RW test" in t["sections"]["overview"]  # the equipment is named in the guidance


def test_the_previous_versions_definitions_are_kept_and_realigned() -> None:
    line = LineSpectrum(axis="Fx", unit="N", freq_hz=(1.0,), amplitude=(1.0,), amplitude_meaning="rms")
    version = _version([line.to_dict()])
    previous = [
        {"name": "conditions.mode", "definition": "constant speed, as tested", "unit": "—"},
        {"name": "representations[harmonic_model].h", "definition": "gone in this version", "unit": "1"},
        {"name": "test.bench", "definition": "the bench used", "unit": "—"},
    ]
    out = service.realigned_fields(previous, version)
    names = [f["name"] for f in out]
    assert names == [f.name for f in service.electronic_fields(version)] + ["test.bench"]
    assert next(f for f in out if f["name"] == "conditions.mode")["definition"] == "constant speed, as tested"
