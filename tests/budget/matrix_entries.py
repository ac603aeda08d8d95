"""Permission-matrix entries for the budget (see tests/auth/matrix.py): the demo budget of the demo project
(:func:`dmhub.demo.budget.load_demo_budget`) and one result of its nominal scenario computed here. Every
budget object is visible to the project's members; reading needs ``budget:read`` (every role but
supplier), writing ``budget:write`` (reviewers)."""

from __future__ import annotations

import io
import uuid
from typing import Any

from sqlalchemy.orm import Session

from dmhub.budget import analysis, schemas, service, transfer_files
from dmhub.budget.models import BudgetResult
from dmhub.core.storage import BlobStore
from dmhub.demo.budget import demo_transfer_function, load_demo_budget
from dmhub.jobs.results import software_version
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World


def _budget(session: Session, world: World) -> None:
    settings = world.extra["settings"]
    budget = load_demo_budget(session, settings=settings, demo=world.demo)
    world.extra["budget"] = budget
    spare = service.create_installation(
        session=session,
        project_id=world.demo.project_id,
        data=schemas.InstallationCreate(label="SPARE", model_id=budget.cryo_model_id),
        actor_id=None,
    )
    world.extra["spare_installation_id"] = spare.id
    # the demo's evaluation point has rows in the demo transfer function (409): delete a spare one
    spare_point = service.create_point(
        session=session,
        project_id=world.demo.project_id,
        data=schemas.EvaluationPointCreate(
            name="spare_point",
            outputs=[schemas.EvaluationOutput(name="a", quantity="acceleration", unit="m/s^2")],
        ),
        actor_id=None,
    )
    world.extra["spare_point_id"] = spare_point.id
    blobs = BlobStore(settings.blob_path)
    world.extra["budget_result_id"] = _result(session, world, blobs, "nominal")
    # the sweep figure needs a result of a scenario with a speed range
    world.extra["budget_sweep_result_id"] = _result(session, world, blobs, "wheel speed sweep")


def _result(session: Session, world: World, blobs: BlobStore, scenario: str) -> uuid.UUID:
    budget = world.extra["budget"]
    params = schemas.BudgetParams(
        scenario_id=budget.scenario_ids[scenario], transfer_function_id=budget.transfer_function_id
    )
    r = analysis.resolve(session, None, params, world.demo.project_id)
    computed = analysis.compute(blobs, r)
    summary = analysis.summary(r, computed)
    info = blobs.write_bytes(analysis.result_hdf5(computed, summary))
    row = BudgetResult(
        id=uuid.uuid4(),
        job_id=None,
        params=params.model_dump(mode="json"),
        inputs=[],
        software_version=software_version(),
        summary=summary,
        result_sha256=info.sha256,
        result_size_bytes=info.size_bytes,
        project_id=world.demo.project_id,
        scenario_id=r.scenario.id,
        transfer_function_id=r.transfer_function.id,
        verdict=summary["verdict"],
        draft=r.draft,
        version_ids=sorted({str(s.version_id) for s in r.sources}),
    )
    session.add(row)
    session.flush()
    return row.id


WORLD_SETUP = [_budget]


def _b(name: str) -> PathTarget:
    return PathTarget(lambda w, p: str(getattr(w.extra["budget"], name)), PROJECT_MEMBERS)


PATH_TARGETS = {
    "installation_id": PathTarget(
        lambda w, p: str(w.extra["budget"].installation_ids["RW1"]), PROJECT_MEMBERS
    ),
    "scenario_id": PathTarget(lambda w, p: str(w.extra["budget"].scenario_ids["nominal"]), PROJECT_MEMBERS),
    "point_id": _b("point_id"),
    "transfer_function_id": _b("transfer_function_id"),
    "budget_result_id": PathTarget(lambda w, p: str(w.extra["budget_result_id"]), PROJECT_MEMBERS),
}

ROUTE_PATH_TARGETS = {
    "budget_results_figure_sweep": {
        "budget_result_id": PathTarget(lambda w, p: str(w.extra["budget_sweep_result_id"]), PROJECT_MEMBERS)
    },
    # the demo's installations are in its scenarios (409): delete the spare one
    "budget_points_delete": {
        "point_id": PathTarget(lambda w, p: str(w.extra["spare_point_id"]), PROJECT_MEMBERS)
    },
    "budget_installations_delete": {
        "installation_id": PathTarget(lambda w, p: str(w.extra["spare_installation_id"]), PROJECT_MEMBERS)
    },
}


def _tf_upload(w: World, p: Persona) -> dict[str, Any]:
    labels = ["RW1", "RW2", "RW3", "RW4", "CC1", "SPARE"]
    data = demo_transfer_function(labels)
    raw = transfer_files.to_hdf5_bytes(data)
    return {
        "files": {"file": ("tf.h5", io.BytesIO(raw), "application/x-hdf5")},
        "data": {"name": f"tf {p.key}"},
    }


SAMPLES = {
    "budget_installations_create": lambda w, p: {
        "json": {
            "label": "NEW1",
            "model_id": str(w.extra["budget"].cryo_model_id),
            "euler_deg": {"yaw_deg": 10},
        }
    },
    "budget_installations_update": lambda w, p: {"json": {"description": "edited in the matrix"}},
    "budget_scenarios_create": lambda w, p: {
        "json": {
            "name": "matrix scenario",
            "entries": [{"installation_id": str(w.extra["budget"].installation_ids["CC1"])}],
        }
    },
    "budget_scenarios_update": lambda w, p: {"json": {"description": "edited in the matrix"}},
    "budget_points_create": lambda w, p: {
        "json": {
            "name": "matrix_point",
            "outputs": [{"name": "a", "quantity": "acceleration", "unit": "m/s^2"}],
        }
    },
    "budget_points_update": lambda w, p: {"json": {"description": "edited in the matrix"}},
    "budget_transfer_functions_create": _tf_upload,
}
