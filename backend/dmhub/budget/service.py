"""The spacecraft configuration of a project (issue #21, item 1): installations, operating scenarios and
evaluation points — validation naming the field, storage, and the reads the API answers.

Every refusal is a 422 whose ``errors[].loc`` names the field (``["body", "rotation"]``), or a 409 for a
name that is taken or an object still in use.
"""

from __future__ import annotations

import uuid
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import sqlalchemy as sa
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from dmhub.budget import schemas, transfer_files
from dmhub.budget.models import (
    BudgetEvaluationPoint,
    BudgetInstallation,
    BudgetResult,
    BudgetScenario,
    BudgetTransferFunction,
)
from dmhub.core.errors import ProblemError
from dmhub.core.paging import PageQuery, paginate
from dmhub.core.storage import BlobStore
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.disturbance_models.service import problem_at
from dmhub.jobs.models import Job, JobStatus
from dmhub.science.budget.frames import rotation_from_euler_deg, rotation_is_proper

ROTATION_TOLERANCE = 1e-9


def _flush(session: Session, what: str, name: str) -> None:
    try:
        with session.begin_nested():
            session.flush()
    except IntegrityError:
        article = "an" if what[:1].lower() in "aeiou" else "a"
        raise ProblemError(409, f"the project already has {article} {what} named {name!r}") from None


def _page(session: Session, row_type: Any, project_id: uuid.UUID, page: PageQuery) -> tuple[list[Any], int]:
    stmt = sa.select(row_type).where(row_type.project_id == project_id)
    return paginate(session, stmt.order_by(row_type.created_at, row_type.id), page)


#: the job kind of the budget analysis (its params name the scenario and the transfer function)
ANALYSE_KIND = "budget.analyse"


def pending_analyses(session: Session, project_id: uuid.UUID, key: str, value: uuid.UUID) -> list[Job]:
    """The queued or running budget analyses of the project whose ``params[key]`` is ``value``."""
    jobs = session.scalars(
        sa.select(Job)
        .where(
            Job.project_id == project_id,
            Job.kind == ANALYSE_KIND,
            Job.status.in_([JobStatus.QUEUED.value, JobStatus.RUNNING.value]),
        )
        .order_by(Job.created_at, Job.id)
    )
    return [j for j in jobs if str((j.params or {}).get(key)) == str(value)]


def transfer_functions_using(session: Session, project_id: uuid.UUID, point_name: str) -> list[str]:
    """The transfer functions of the project with a row (output ``point.output``) for the point."""
    rows = session.scalars(
        sa.select(BudgetTransferFunction)
        .where(BudgetTransferFunction.project_id == project_id)
        .order_by(BudgetTransferFunction.created_at, BudgetTransferFunction.id)
    )
    prefix = f"{point_name}."
    return [t.name for t in rows if any(str(o).startswith(prefix) for o in t.outputs)]


def delete_point(*, session: Session, row: BudgetEvaluationPoint) -> None:
    """Delete an evaluation point no transfer function has rows for (409 naming them otherwise)."""
    used = transfer_functions_using(session, row.project_id, row.name)
    if used:
        raise ProblemError(
            409,
            f"evaluation point {row.name!r} has rows in transfer function(s) {', '.join(map(repr, used))}: "
            "delete them first (an analysis with them needs the point's outputs and units)",
        )
    session.delete(row)
    session.flush()


def delete_transfer_function(*, session: Session, row: BudgetTransferFunction) -> None:
    """Delete a transfer function no queued or running analysis uses (409 naming the jobs otherwise)."""
    jobs = pending_analyses(session, row.project_id, "transfer_function_id", row.id)
    if jobs:
        names = ", ".join(f"{j.id} ({j.status})" for j in jobs)
        raise ProblemError(
            409,
            f"transfer function {row.name!r} is used by budget analysis job(s) {names}: wait for them to "
            "finish or cancel them first",
        )
    session.delete(row)
    session.flush()


# --- installations ---------------------------------------------------------------------------------------


def approved_version(session: Session, model_id: uuid.UUID) -> ModelVersion | None:
    """The model's approved version (the latest approved one, should several be)."""
    return session.scalars(
        sa.select(ModelVersion)
        .where(ModelVersion.model_id == model_id, ModelVersion.state == "approved")
        .order_by(ModelVersion.number.desc())
        .limit(1)
    ).first()


def version_in_use(session: Session, row: BudgetInstallation) -> ModelVersion | None:
    """The version an analysis uses for ``row``: the chosen one, else the model's approved one."""
    if row.model_version_id is not None:
        return session.get(ModelVersion, row.model_version_id)
    return approved_version(session, row.model_id)


def _rotation(data: schemas.InstallationCreate | schemas.InstallationUpdate) -> list[list[float]] | None:
    if data.euler_deg is not None:
        e = data.euler_deg
        matrix = rotation_from_euler_deg(e.roll_deg, e.pitch_deg, e.yaw_deg, order=e.order)
        return [[float(v) for v in row] for row in matrix]
    if data.rotation is None:
        return None
    matrix = np.asarray(data.rotation, dtype=np.float64)
    if not rotation_is_proper(matrix):
        det = float(np.linalg.det(matrix))
        error = float(np.max(np.abs(matrix.T @ matrix - np.eye(3))))
        raise problem_at(
            ["body", "rotation"],
            f"rotation must be a proper rotation (RᵀR = I and det R = +1 within {ROTATION_TOLERANCE:g}); "
            f"det R = {det:.12g}, max |RᵀR − I| = {error:.3g}",
        )
    return [[float(v) for v in row] for row in data.rotation]


def _model(session: Session, project_id: uuid.UUID, model_id: uuid.UUID) -> DisturbanceModel:
    model = session.get(DisturbanceModel, model_id)
    if model is None or model.project_id != project_id:
        raise problem_at(["body", "model_id"], f"no disturbance model {model_id} in this project")
    return model


def _check_version(session: Session, model: DisturbanceModel, version_id: uuid.UUID | None) -> None:
    if version_id is None:
        if approved_version(session, model.id) is None:
            raise problem_at(
                ["body", "model_version_id"],
                f"model {model.name!r} has no approved version: choose a version explicitly (it is then "
                "flagged draft in every result)",
            )
        return
    version = session.get(ModelVersion, version_id)
    if version is None or version.model_id != model.id:
        raise problem_at(["body", "model_version_id"], f"no version {version_id} of model {model.name!r}")


def create_installation(
    *, session: Session, project_id: uuid.UUID, data: schemas.InstallationCreate, actor_id: uuid.UUID | None
) -> BudgetInstallation:
    model = _model(session, project_id, data.model_id)
    _check_version(session, model, data.model_version_id)
    row = BudgetInstallation(
        id=uuid.uuid4(),
        project_id=project_id,
        label=data.label,
        group=data.group,
        model_id=model.id,
        model_version_id=data.model_version_id,
        position_m=[float(v) for v in data.position_m],
        rotation=_rotation(data) or [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        description=data.description,
        created_by_id=actor_id,
    )
    session.add(row)
    _flush(session, "installation", row.label)
    return row


def update_installation(
    *, session: Session, row: BudgetInstallation, data: schemas.InstallationUpdate
) -> BudgetInstallation:
    fields = data.model_fields_set
    rotation = _rotation(data)
    model = _model(session, row.project_id, data.model_id) if data.model_id is not None else None
    if model is not None or "model_version_id" in fields:
        target = model or _model(session, row.project_id, row.model_id)
        version_id = data.model_version_id if "model_version_id" in fields else None
        _check_version(session, target, version_id)
        row.model_id = target.id
        row.model_version_id = version_id
    if rotation is not None:
        row.rotation = rotation
    if data.position_m is not None:
        row.position_m = [float(v) for v in data.position_m]
    for key in ("label", "group", "description"):
        value = getattr(data, key)
        if value is not None:
            setattr(row, key, value)
    _flush(session, "installation", row.label)
    return row


def scenarios_using(session: Session, project_id: uuid.UUID, installation_id: uuid.UUID) -> list[str]:
    rows = session.scalars(sa.select(BudgetScenario).where(BudgetScenario.project_id == project_id))
    wanted = str(installation_id)
    return [s.name for s in rows if any(e.get("installation_id") == wanted for e in s.entries)]


def delete_installation(*, session: Session, row: BudgetInstallation) -> None:
    """Delete an installation no scenario names (409 otherwise: nothing is changed)."""
    used = scenarios_using(session, row.project_id, row.id)
    if used:
        raise ProblemError(
            409,
            f"installation {row.label!r} is in scenario(s) {', '.join(map(repr, used))}: remove it there first",
        )
    session.delete(row)
    session.flush()


def read_installation(session: Session, row: BudgetInstallation) -> schemas.InstallationRead:
    model = session.get(DisturbanceModel, row.model_id)
    version = version_in_use(session, row)
    resolved = None
    if version is not None:
        resolved = schemas.ResolvedVersion(
            id=version.id,
            number=version.number,
            state=version.state,
            content_sha256=version.content_sha256,
            draft=version.state != "approved",
        )
    return schemas.InstallationRead(
        id=row.id,
        label=row.label,
        group=row.group,
        model_id=row.model_id,
        model_name=model.name if model is not None else "",
        equipment_id=model.equipment_id if model is not None else uuid.UUID(int=0),
        model_version_id=row.model_version_id,
        version=resolved,
        position_m=list(row.position_m),
        rotation=[list(r) for r in row.rotation],
        description=row.description,
        created_at=row.created_at,
        updated_at=row.updated_at,
    )


def list_installations(
    *, session: Session, project_id: uuid.UUID, page: PageQuery
) -> tuple[list[BudgetInstallation], int]:
    return _page(session, BudgetInstallation, project_id, page)


def all_installations(session: Session, project_id: uuid.UUID) -> list[BudgetInstallation]:
    stmt = sa.select(BudgetInstallation).where(BudgetInstallation.project_id == project_id)
    return list(session.scalars(stmt.order_by(BudgetInstallation.created_at, BudgetInstallation.id)))


# --- scenarios ------------------------------------------------------------------------------------------


def sweep_groups(
    entries: Sequence[schemas.ScenarioEntry], group_of: dict[uuid.UUID, str]
) -> dict[str, list[float]]:
    """The swept speed grids [rpm] of a scenario, one per sweep group: the installations of one group
    (identical units) with a speed range run at the same speed and sweep together; an installation
    without a group sweeps on its own. ValueError (naming the entry) when the ranges of one group differ."""
    grids: dict[str, list[float]] = {}
    for i, entry in enumerate(entries):
        if not entry.on or entry.speed_range_rpm is None:
            continue
        key = group_of.get(entry.installation_id) or f"installation {entry.installation_id}"
        grid = entry.speeds_rpm() or []
        if key in grids and grids[key] != grid:
            raise ValueError(
                f"entries.{i}: the installations of group {key!r} sweep together: give them the same "
                "speed_range_rpm and speed_step_rpm"
            )
        grids[key] = grid
    return grids


def sweep_count(entries: Sequence[schemas.ScenarioEntry], group_of: dict[uuid.UUID, str]) -> int:
    """The speed combinations of a scenario counted with arithmetic (no grid is built), so a tiny step
    is refused before it costs memory: the product over the sweep groups of each group's first range's
    count; ``MAX_SWEEP_POINTS + 1`` stands for any count above the limit."""
    counts: dict[str, int] = {}
    for entry in entries:
        if not entry.on or entry.speed_range_rpm is None:
            continue
        key = group_of.get(entry.installation_id) or f"installation {entry.installation_id}"
        count = entry.speed_count() or 1
        if count > schemas.MAX_SWEEP_POINTS:
            return schemas.MAX_SWEEP_POINTS + 1
        counts.setdefault(key, count)
    n = 1
    for count in counts.values():
        n *= count
        if n > schemas.MAX_SWEEP_POINTS:
            return schemas.MAX_SWEEP_POINTS + 1
    return n


def sweep_points(entries: Sequence[schemas.ScenarioEntry], group_of: dict[uuid.UUID, str]) -> int:
    n = 1
    for grid in sweep_groups(entries, group_of).values():
        n *= len(grid)
    return n


def group_map(session: Session, project_id: uuid.UUID) -> dict[uuid.UUID, str]:
    return {i.id: i.group for i in all_installations(session, project_id)}


def _check_entries(session: Session, project_id: uuid.UUID, entries: Sequence[schemas.ScenarioEntry]) -> None:
    seen: set[uuid.UUID] = set()
    for i, entry in enumerate(entries):
        loc = ["body", "entries", i, "installation_id"]
        found = session.get(BudgetInstallation, entry.installation_id)
        if found is None or found.project_id != project_id:
            raise problem_at(loc, f"no installation {entry.installation_id} in this project")
        if entry.installation_id in seen:
            raise problem_at(loc, f"installation {found.label!r} is listed twice")
        seen.add(entry.installation_id)
        # speeds are magnitudes (the sign of rotation is not modelled): refused here, not on reading a
        # scenario stored before this check
        if entry.speed_rpm is not None and entry.speed_rpm < 0:
            raise problem_at(
                ["body", "entries", i, "speed_rpm"],
                f"speed_rpm={entry.speed_rpm:g} must be >= 0 rpm (the sign of rotation is not modelled)",
            )
        if entry.speed_range_rpm is not None and min(entry.speed_range_rpm) < 0:
            raise problem_at(
                ["body", "entries", i, "speed_range_rpm"],
                "speed_range_rpm must be >= 0 rpm (the sign of rotation is not modelled)",
            )
    groups = group_map(session, project_id)
    points = sweep_count(entries, groups)  # counted first: the grids are built only within the limit
    if points > schemas.MAX_SWEEP_POINTS:
        raise problem_at(
            ["body", "entries"],
            f"the speed ranges give more than {schemas.MAX_SWEEP_POINTS} speed combinations; at most "
            f"{schemas.MAX_SWEEP_POINTS} (use larger steps, or put identical units in one group)",
        )
    try:
        sweep_points(entries, groups)
    except ValueError as exc:
        where, _, msg = str(exc).partition(": ")
        index = int(where.split(".")[1])
        raise problem_at(["body", "entries", index, "speed_range_rpm"], msg) from None


def _entries_json(entries: Sequence[schemas.ScenarioEntry]) -> list[dict[str, Any]]:
    return [e.model_dump(mode="json") for e in entries]


def create_scenario(
    *, session: Session, project_id: uuid.UUID, data: schemas.ScenarioCreate, actor_id: uuid.UUID | None
) -> BudgetScenario:
    _check_entries(session, project_id, data.entries)
    row = BudgetScenario(
        id=uuid.uuid4(),
        project_id=project_id,
        name=data.name,
        description=data.description,
        entries=_entries_json(data.entries),
        created_by_id=actor_id,
    )
    session.add(row)
    _flush(session, "scenario", row.name)
    return row


def update_scenario(*, session: Session, row: BudgetScenario, data: schemas.ScenarioUpdate) -> BudgetScenario:
    if data.entries is not None:
        _check_entries(session, row.project_id, data.entries)
        row.entries = _entries_json(data.entries)
    for key in ("name", "description"):
        value = getattr(data, key)
        if value is not None:
            setattr(row, key, value)
    _flush(session, "scenario", row.name)
    return row


def scenario_entries(row: BudgetScenario) -> list[schemas.ScenarioEntry]:
    return [schemas.ScenarioEntry.model_validate(e) for e in row.entries]


def read_scenario(session: Session, row: BudgetScenario) -> schemas.ScenarioRead:
    entries = scenario_entries(row)
    try:
        points = sweep_points(entries, group_map(session, row.project_id))
    except ValueError:  # an installation's group changed since: the analysis refuses it, naming it
        points = 0
    return schemas.ScenarioRead(
        id=row.id,
        name=row.name,
        description=row.description,
        entries=entries,
        sweep_points=points,
        created_at=row.created_at,
        updated_at=row.updated_at,
    )


def list_scenarios(
    *, session: Session, project_id: uuid.UUID, page: PageQuery
) -> tuple[list[BudgetScenario], int]:
    return _page(session, BudgetScenario, project_id, page)


# --- evaluation points ----------------------------------------------------------------------------------


def create_point(
    *,
    session: Session,
    project_id: uuid.UUID,
    data: schemas.EvaluationPointCreate,
    actor_id: uuid.UUID | None,
) -> BudgetEvaluationPoint:
    row = BudgetEvaluationPoint(
        id=uuid.uuid4(),
        project_id=project_id,
        name=data.name,
        description=data.description,
        outputs=[o.model_dump(mode="json") for o in data.outputs],
        created_by_id=actor_id,
    )
    session.add(row)
    _flush(session, "evaluation point", row.name)
    return row


def update_point(
    *, session: Session, row: BudgetEvaluationPoint, data: schemas.EvaluationPointUpdate
) -> BudgetEvaluationPoint:
    if data.outputs is not None:
        row.outputs = [o.model_dump(mode="json") for o in data.outputs]
    for key in ("name", "description"):
        value = getattr(data, key)
        if value is not None:
            setattr(row, key, value)
    _flush(session, "evaluation point", row.name)
    return row


def read_point(row: BudgetEvaluationPoint) -> schemas.EvaluationPointRead:
    return schemas.EvaluationPointRead(
        id=row.id,
        name=row.name,
        description=row.description,
        outputs=[schemas.EvaluationOutput.model_validate(o) for o in row.outputs],
        created_at=row.created_at,
        updated_at=row.updated_at,
    )


def list_points(
    *, session: Session, project_id: uuid.UUID, page: PageQuery
) -> tuple[list[BudgetEvaluationPoint], int]:
    return _page(session, BudgetEvaluationPoint, project_id, page)


def all_points(session: Session, project_id: uuid.UUID) -> list[BudgetEvaluationPoint]:
    stmt = sa.select(BudgetEvaluationPoint).where(BudgetEvaluationPoint.project_id == project_id)
    return list(session.scalars(stmt.order_by(BudgetEvaluationPoint.created_at, BudgetEvaluationPoint.id)))


def output_units(session: Session, project_id: uuid.UUID) -> dict[str, str]:
    """``"<point>.<output>"`` → unit, of every evaluation output of the project."""
    return {
        f"{p.name}.{o['name']}": str(o["unit"]) for p in all_points(session, project_id) for o in p.outputs
    }


def list_transfer_functions(
    *, session: Session, project_id: uuid.UUID, page: PageQuery
) -> tuple[list[BudgetTransferFunction], int]:
    return _page(session, BudgetTransferFunction, project_id, page)


# --- transfer functions ---------------------------------------------------------------------------------


def store_transfer_function(
    *,
    session: Session,
    blobs: BlobStore,
    project_id: uuid.UUID,
    name: str,
    description: str,
    filename: str,
    path: Path,
    uff_nodes: dict[str, Any] | None,
    actor_id: uuid.UUID | None,
) -> BudgetTransferFunction:
    """Read, check and store an uploaded transfer function (422 naming the field of anything wrong; 409 for
    a taken name). The arrays are kept as a canonical HDF5 blob, columns in the installations' order."""
    with path.open("rb") as fh:
        head = fh.read(512)
    try:
        source_format = transfer_files.detect(filename, head)
        data = transfer_files.read(path, source_format, uff_nodes=uff_nodes)
        labels = [i.label for i in all_installations(session, project_id)]
        transfer_files.validate(data, labels=labels, output_units=output_units(session, project_id))
    except transfer_files.TransferError as exc:
        raise problem_at(["body", exc.field], exc.message) from None
    except (ValueError, TypeError, KeyError, IndexError, OSError) as exc:  # a malformed file
        raise problem_at(["body", "file"], f"the file cannot be read as a transfer function: {exc}") from None
    data = transfer_files.ordered(data, labels)
    info = blobs.write_bytes(transfer_files.to_hdf5_bytes(data))
    row = BudgetTransferFunction(
        id=uuid.uuid4(),
        project_id=project_id,
        name=name,
        description=description,
        source_format=source_format,
        filename=filename[:255],
        sha256=info.sha256,
        size_bytes=info.size_bytes,
        n_freq=int(data.f_hz.size),
        f_min_hz=float(data.f_hz[0]),
        f_max_hz=float(data.f_hz[-1]),
        outputs=list(data.outputs),
        inputs=list(data.inputs),
        units=[list(r) for r in data.units],
        has_structure_mass=data.SM is not None,
        has_source_mass=data.DM is not None,
        created_by_id=actor_id,
    )
    session.add(row)
    _flush(session, "transfer function", name)
    return row


def load_transfer_function(blobs: BlobStore, row: BudgetTransferFunction) -> transfer_files.TransferData:
    with blobs.open(row.sha256) as fh:
        return transfer_files.from_hdf5_bytes(fh.read())


def list_results(
    *, session: Session, project_id: uuid.UUID, page: PageQuery
) -> tuple[list[BudgetResult], int]:
    return _page(session, BudgetResult, project_id, page)
