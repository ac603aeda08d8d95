"""Permission-matrix entries for disturbance models (see tests/auth/matrix.py): a model of supplier A's
matrix wheel with one version (a line spectrum per axis), its exported document for the import route, and
sample bodies for every model route (building a version uses the matrix spectrum analysis)."""

from __future__ import annotations

from typing import Any

from sqlalchemy.orm import Session

from dmhub.disturbance_models import document, schemas, service
from dmhub.equipment.models import Equipment
from dmhub.science.representations import LineSpectrum
from tests.analyses.matrix_entries import _analysis_of_supplier_a
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World
from tests.equipment.matrix_entries import _equipment_of_supplier_a
from tests.measurements.matrix_entries import _measurements_of_supplier_a


def line_dicts() -> list[dict[str, Any]]:
    return [
        LineSpectrum(
            axis=axis, unit="N", freq_hz=(10.0, 20.0), amplitude=(0.1, 0.02), amplitude_meaning="rms"
        ).to_dict()
        for axis in ("Fx", "Fz")
    ]


def _model_of_supplier_a(session: Session, world: World) -> None:
    equipment = session.get(Equipment, world.extra["equipment_id"])
    assert equipment is not None
    model = service.create_model(
        session=session,
        equipment=equipment,
        data=schemas.ModelCreate(item="disturbance_vibration", name="Matrix model"),
        actor_id=world.demo.user_ids["supplier_a"],
    )
    version = service.create_version(
        session=session,
        model=model,
        new=service.NewVersion(
            representations=line_dicts(),
            conditions=schemas.Conditions().model_dump(),
            variation=None,
            provenance={"method": "manual", "sources": []},
        ),
        actor_id=world.demo.user_ids["supplier_a"],
    )
    session.flush()
    session.refresh(version)
    world.extra.update(
        model_id=model.id,
        version_id=version.id,
        model_document=document.document(version, model, equipment),
    )


WORLD_SETUP = [
    _equipment_of_supplier_a,
    _measurements_of_supplier_a,
    _analysis_of_supplier_a,
    _model_of_supplier_a,
]

HIDDEN_FROM_B = PROJECT_MEMBERS - {"supplier_b"}
PATH_TARGETS = {
    "model_id": PathTarget(lambda w, p: str(w.extra["model_id"]), HIDDEN_FROM_B),
    "version_id": PathTarget(lambda w, p: str(w.extra["version_id"]), HIDDEN_FROM_B),
}


def _build(w: World, p: Persona) -> dict[str, Any]:
    return {"json": {"source": "spectrum", "analysis_ids": [str(w.extra["analysis_id"])], "f_max_hz": 50}}


def _variation(w: World, p: Persona) -> dict[str, Any]:
    inputs = [{"freq_hz": [10.0], "values": [v]} for v in (1.0, 2.0, 4.0)]
    return {
        "json": {
            "basis": "lines",
            "quantity": "line_rms",
            "unit": "N",
            "inputs": inputs,
            "variation": {"method": "worst-case"},
            "tolerance_hz": 0.1,
        }
    }


SAMPLES = {
    "models_create": lambda w, p: {"json": {"item": "ripple", "name": f"Ripple of {p.key}"}},
    "models_update": lambda w, p: {"json": {"description": "edited in the matrix"}},
    "models_versions_create": lambda w, p: {"json": {"representations": line_dicts()}},
    "models_versions_build": _build,
    "models_versions_import": lambda w, p: {"json": w.extra["model_document"]},
    "models_variation": _variation,
    "models_versions_time_series": lambda w, p: {
        "params": {"fs_hz": 100, "duration_s": 0.5, "phase_seed": 1}
    },
    "models_versions_time_series_figure": lambda w, p: {
        "params": {"fs_hz": 100, "duration_s": 0.5, "phase_seed": 1, "max_points": 20}
    },
}
