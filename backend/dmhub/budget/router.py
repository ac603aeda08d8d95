"""HTTP routes of the system disturbance budget (issue #21) under ``/projects/{project_id}/budget``:
the spacecraft configuration (installations, scenarios, evaluation points), the transfer functions, and
the results of ``budget.analyse`` (the job itself starts through ``POST …/jobs``)."""

from __future__ import annotations

import csv
import io
import json
import shutil
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request, Response
from starlette.concurrency import run_in_threadpool
from starlette.datastructures import UploadFile

from dmhub.audit import service as audit
from dmhub.budget import analysis, service
from dmhub.budget.dependencies import (
    BudgetReader,
    BudgetWriter,
    EditableInstallation,
    EditablePoint,
    EditableScenario,
    EditableTransferFunction,
    ReadableInstallation,
    ReadablePoint,
    ReadableResult,
    ReadableScenario,
    ReadableTransferFunction,
)
from dmhub.budget.models import BudgetResult
from dmhub.budget.schemas import (
    BudgetResultPage,
    BudgetResultRead,
    EvaluationPointCreate,
    EvaluationPointPage,
    EvaluationPointRead,
    EvaluationPointUpdate,
    InstallationCreate,
    InstallationPage,
    InstallationRead,
    InstallationUpdate,
    ScenarioCreate,
    ScenarioPage,
    ScenarioRead,
    ScenarioUpdate,
    TransferFunctionPage,
    TransferFunctionRead,
)
from dmhub.core.deps import BlobStoreDep, SessionDep, SettingsDep
from dmhub.core.errors import ProblemError
from dmhub.core.openapi import problem_responses
from dmhub.core.paging import PageDep

router = APIRouter(prefix="/projects/{project_id}/budget", tags=["budget"])


# --- installations ---------------------------------------------------------------------------------------


@router.get("/installations")
def budget_installations_list(access: BudgetReader, session: SessionDep, page: PageDep) -> InstallationPage:
    """The project's installations (sources on the spacecraft), oldest first, each with the model version
    an analysis would use now."""
    rows, total = service.list_installations(session=session, project_id=access.project.id, page=page)
    return InstallationPage.of(
        [service.read_installation(session, r) for r in rows], total=total, **page.model_dump()
    )


@router.post("/installations", status_code=201)
def budget_installations_create(
    body: InstallationCreate, access: BudgetWriter, session: SessionDep
) -> InstallationRead:
    """An installation: a model (its approved version, or a version chosen explicitly), the interface
    point and the orientation (a proper rotation matrix or Euler angles; 422 otherwise)."""
    row = service.create_installation(
        session=session, project_id=access.project.id, data=body, actor_id=access.principal.user.id
    )
    audit.record(
        session,
        access.principal,
        "budget_installation.created",
        row,
        details={"label": row.label, "model_id": str(row.model_id)},
    )
    return service.read_installation(session, row)


@router.get("/installations/{installation_id}")
def budget_installations_get(row: ReadableInstallation, session: SessionDep) -> InstallationRead:
    """One installation."""
    return service.read_installation(session, row)


@router.patch("/installations/{installation_id}")
def budget_installations_update(
    body: InstallationUpdate, row: EditableInstallation, access: BudgetWriter, session: SessionDep
) -> InstallationRead:
    """Edit an installation (results keep the inputs they were computed from)."""
    row = service.update_installation(session=session, row=row, data=body)
    audit.record(
        session,
        access.principal,
        "budget_installation.updated",
        row,
        details={"fields": sorted(body.model_fields_set)},
    )
    return service.read_installation(session, row)


@router.delete("/installations/{installation_id}", status_code=204)
def budget_installations_delete(
    row: EditableInstallation, access: BudgetWriter, session: SessionDep
) -> Response:
    """Delete an installation that no scenario names (409 otherwise)."""
    audit.record(session, access.principal, "budget_installation.deleted", row, details={"label": row.label})
    service.delete_installation(session=session, row=row)
    return Response(status_code=204)


# --- scenarios ------------------------------------------------------------------------------------------


@router.get("/scenarios")
def budget_scenarios_list(access: BudgetReader, session: SessionDep, page: PageDep) -> ScenarioPage:
    """The project's operating scenarios, oldest first."""
    rows, total = service.list_scenarios(session=session, project_id=access.project.id, page=page)
    return ScenarioPage.of(
        [service.read_scenario(session, r) for r in rows], total=total, **page.model_dump()
    )


@router.post("/scenarios", status_code=201)
def budget_scenarios_create(body: ScenarioCreate, access: BudgetWriter, session: SessionDep) -> ScenarioRead:
    """An operating scenario: per installation on/off, a speed or a speed range with its step, a duty."""
    row = service.create_scenario(
        session=session, project_id=access.project.id, data=body, actor_id=access.principal.user.id
    )
    audit.record(session, access.principal, "budget_scenario.created", row, details={"name": row.name})
    return service.read_scenario(session, row)


@router.get("/scenarios/{scenario_id}")
def budget_scenarios_get(row: ReadableScenario, session: SessionDep) -> ScenarioRead:
    """One operating scenario."""
    return service.read_scenario(session, row)


@router.patch("/scenarios/{scenario_id}")
def budget_scenarios_update(
    body: ScenarioUpdate, row: EditableScenario, access: BudgetWriter, session: SessionDep
) -> ScenarioRead:
    """Edit an operating scenario."""
    row = service.update_scenario(session=session, row=row, data=body)
    audit.record(
        session,
        access.principal,
        "budget_scenario.updated",
        row,
        details={"fields": sorted(body.model_fields_set)},
    )
    return service.read_scenario(session, row)


@router.delete("/scenarios/{scenario_id}", status_code=204)
def budget_scenarios_delete(row: EditableScenario, access: BudgetWriter, session: SessionDep) -> Response:
    """Delete an operating scenario (its results stay, without the link)."""
    audit.record(session, access.principal, "budget_scenario.deleted", row, details={"name": row.name})
    session.delete(row)
    session.flush()
    return Response(status_code=204)


# --- evaluation points ----------------------------------------------------------------------------------


@router.get("/points")
def budget_points_list(access: BudgetReader, session: SessionDep, page: PageDep) -> EvaluationPointPage:
    """The project's evaluation points with their outputs and requirements, oldest first."""
    rows, total = service.list_points(session=session, project_id=access.project.id, page=page)
    return EvaluationPointPage.of([service.read_point(r) for r in rows], total=total, **page.model_dump())


@router.post("/points", status_code=201)
def budget_points_create(
    body: EvaluationPointCreate, access: BudgetWriter, session: SessionDep
) -> EvaluationPointRead:
    """An evaluation point: outputs (line-of-sight angles in rad, accelerations in m/s²), each with its
    pointing-stability requirements (metric, window, limit)."""
    row = service.create_point(
        session=session, project_id=access.project.id, data=body, actor_id=access.principal.user.id
    )
    audit.record(
        session, access.principal, "budget_evaluation_point.created", row, details={"name": row.name}
    )
    return service.read_point(row)


@router.get("/points/{point_id}")
def budget_points_get(row: ReadablePoint) -> EvaluationPointRead:
    """One evaluation point."""
    return service.read_point(row)


@router.patch("/points/{point_id}")
def budget_points_update(
    body: EvaluationPointUpdate, row: EditablePoint, access: BudgetWriter, session: SessionDep
) -> EvaluationPointRead:
    """Edit an evaluation point."""
    row = service.update_point(session=session, row=row, data=body)
    audit.record(
        session,
        access.principal,
        "budget_evaluation_point.updated",
        row,
        details={"fields": sorted(body.model_fields_set)},
    )
    return service.read_point(row)


@router.delete("/points/{point_id}", status_code=204)
def budget_points_delete(row: EditablePoint, access: BudgetWriter, session: SessionDep) -> Response:
    """Delete an evaluation point (409 while a transfer function has rows for it)."""
    audit.record(
        session, access.principal, "budget_evaluation_point.deleted", row, details={"name": row.name}
    )
    service.delete_point(session=session, row=row)
    return Response(status_code=204)


# --- transfer functions ---------------------------------------------------------------------------------

MULTIPART_OVERHEAD_BYTES = 1024 * 1024

_TF_SCHEMA = {
    "requestBody": {
        "required": True,
        "content": {
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "required": ["file", "name"],
                    "properties": {
                        "file": {"type": "string", "format": "binary", "description": "HDF5, MAT or UFF 58"},
                        "name": {"type": "string", "minLength": 1, "maxLength": 200},
                        "description": {"type": "string", "maxLength": 20000, "default": ""},
                        "uff_nodes": {
                            "type": "string",
                            "maxLength": 100000,
                            "description": 'UFF only, JSON: {"inputs": {"<node>": "<label>"}, "outputs": '
                            '{"<node>:<dir>": "<point>.<output>"}}',
                        },
                    },
                }
            }
        },
    }
}


def _form_error(msg: str, field: str) -> ProblemError:
    return ProblemError(422, f"{field}: {msg}", errors=[{"loc": ["body", field], "msg": msg}])


def _text(form: Any, field: str, *, max_length: int, required: bool = False) -> str:
    value = form.get(field)
    if value is None or value == "":
        if required:
            raise _form_error("is required", field)
        return ""
    if not isinstance(value, str) or len(value) > max_length:
        raise _form_error(f"must be text of at most {max_length} characters", field)
    return value


def _uff_nodes(text: str) -> dict[str, Any] | None:
    if not text:
        return None
    try:
        value = json.loads(text)
    except ValueError:
        raise _form_error("must be JSON", "uff_nodes") from None
    if not isinstance(value, dict):
        raise _form_error('must be a JSON object {"inputs": {...}, "outputs": {...}}', "uff_nodes")
    return value


@router.post(
    "/transfer-functions", status_code=201, openapi_extra=_TF_SCHEMA, responses=problem_responses(413, 415)
)
async def budget_transfer_functions_create(
    request: Request,
    access: BudgetWriter,
    session: SessionDep,
    blobs: BlobStoreDep,
    settings: SettingsDep,
) -> TransferFunctionRead:
    """Upload H(f) from each installation's 6 DOF to each evaluation output (multipart: ``file``, ``name``,
    ``description``, ``uff_nodes``): HDF5, MAT or UFF 58, optionally with ˢM(f) and ᴰM(f). Checked against
    the configuration — inputs 6 × installations, outputs the evaluation outputs, units (output unit)/(N or
    N m), a finite increasing grid — each refusal a 422 naming the field."""
    limit = settings.max_upload_bytes
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > limit + MULTIPART_OVERHEAD_BYTES:
        raise ProblemError(
            413,
            f"the upload is {int(declared)} bytes; a transfer function may have at most {limit} bytes",
            errors=[{"loc": ["body", "file"], "msg": f"larger than {limit} bytes"}],
        )
    content_type = request.headers.get("content-type", "")
    if not content_type.startswith("multipart/form-data"):
        raise ProblemError(415, "send the transfer function as multipart/form-data (file, name, description)")
    form = await request.form(max_files=1, max_fields=8)
    try:
        upload = form.get("file")
        if not isinstance(upload, UploadFile):
            raise _form_error("a file is required (multipart field 'file')", "file")
        name = _text(form, "name", max_length=200, required=True)
        description = _text(form, "description", max_length=20000)
        nodes = _uff_nodes(_text(form, "uff_nodes", max_length=100000))
        fh, tmp = blobs.temporary_file()
        try:
            with fh:
                await run_in_threadpool(shutil.copyfileobj, upload.file, fh)
            row = await run_in_threadpool(
                service.store_transfer_function,
                session=session,
                blobs=blobs,
                project_id=access.project.id,
                name=name,
                description=description,
                filename=upload.filename or "",
                path=tmp,
                uff_nodes=nodes,
                actor_id=access.principal.user.id,
            )
        finally:
            tmp.unlink(missing_ok=True)
    finally:
        await form.close()
    audit.record(
        session,
        access.principal,
        "budget_transfer_function.created",
        row,
        details={"name": row.name, "format": row.source_format, "sha256": row.sha256},
    )
    return TransferFunctionRead.model_validate(row, from_attributes=True)


@router.get("/transfer-functions")
def budget_transfer_functions_list(
    access: BudgetReader, session: SessionDep, page: PageDep
) -> TransferFunctionPage:
    """The project's transfer functions, oldest first."""
    rows, total = service.list_transfer_functions(session=session, project_id=access.project.id, page=page)
    return TransferFunctionPage.of(
        [TransferFunctionRead.model_validate(r, from_attributes=True) for r in rows],
        total=total,
        **page.model_dump(),
    )


@router.get("/transfer-functions/{transfer_function_id}")
def budget_transfer_functions_get(row: ReadableTransferFunction) -> TransferFunctionRead:
    """One transfer function: its grid, outputs, inputs, units and content hash."""
    return TransferFunctionRead.model_validate(row, from_attributes=True)


@router.delete("/transfer-functions/{transfer_function_id}", status_code=204)
def budget_transfer_functions_delete(
    row: EditableTransferFunction, access: BudgetWriter, session: SessionDep
) -> Response:
    """Delete a transfer function (results computed with it keep its hash in their provenance); 409 while
    a queued or running budget analysis uses it."""
    audit.record(
        session, access.principal, "budget_transfer_function.deleted", row, details={"name": row.name}
    )
    service.delete_transfer_function(session=session, row=row)
    return Response(status_code=204)


# --- results --------------------------------------------------------------------------------------------


def _result(session: Any, row: BudgetResult) -> BudgetResultRead:
    stale = analysis.stale_versions(session, row.version_ids)
    return BudgetResultRead(
        id=row.id,
        job_id=row.job_id,
        scenario_id=row.scenario_id,
        transfer_function_id=row.transfer_function_id,
        verdict=row.verdict,
        draft=row.draft,
        stale=bool(stale),
        stale_versions=stale,
        params=row.params,
        inputs=row.inputs,
        software_version=row.software_version,
        summary=row.summary,
        result_sha256=row.result_sha256,
        result_size_bytes=row.result_size_bytes,
        created_at=row.created_at,
    )


@router.get("/results")
def budget_results_list(access: BudgetReader, session: SessionDep, page: PageDep) -> BudgetResultPage:
    """The project's budget results (one per finished ``budget.analyse`` job), oldest first; each says
    whether a model version it used has been superseded since (``stale``)."""
    rows, total = service.list_results(session=session, project_id=access.project.id, page=page)
    return BudgetResultPage.of([_result(session, r) for r in rows], total=total, **page.model_dump())


@router.get("/results/{budget_result_id}")
def budget_results_get(row: ReadableResult, session: SessionDep) -> BudgetResultRead:
    """One budget result: verdict per output and metric, contributions, allocation scales, the speed
    sweep, the configuration it used and its provenance."""
    return _result(session, row)


@router.get(
    "/results/{budget_result_id}/data",
    response_class=Response,
    responses={
        200: {
            "content": {"application/x-hdf5": {}, "text/csv": {}},
            "description": "HDF5: every array (PSD per source and total, cumulative RMS, lines, sweep); CSV: "
            "one row per frequency (total PSD and cumulative RMS per output)",
        }
    },
)
def budget_results_data(
    row: ReadableResult,
    blobs: BlobStoreDep,
    format: Annotated[Literal["hdf5", "csv"], Query(description="hdf5 (all arrays) or csv")] = "hdf5",
) -> Response:
    """The result's arrays, as the stored HDF5 or as CSV."""
    raw = blobs.open(row.result_sha256).read()
    if format == "hdf5":
        return Response(
            raw,
            media_type="application/x-hdf5",
            headers={"Content-Disposition": f'attachment; filename="budget-{row.id}.h5"'},
        )
    import h5py

    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    with h5py.File(io.BytesIO(raw), "r") as f:
        outputs = [v.decode() if isinstance(v, bytes) else str(v) for v in f["outputs"][()]]
        freq, psd, cum = f["f_hz"][()], f["psd_total"][()], f["cumulative_rms"][()]
    writer.writerow(["f_hz", *(f"psd_{o}" for o in outputs), *(f"cumulative_rms_{o}" for o in outputs)])
    for k, fk in enumerate(freq):
        writer.writerow(
            [repr(float(fk)), *(repr(float(v)) for v in psd[k]), *(repr(float(v)) for v in cum[k])]
        )
    return Response(
        out.getvalue(),
        media_type="text/csv; charset=utf-8",
        headers={"Content-Disposition": f'attachment; filename="budget-{row.id}.csv"'},
    )
