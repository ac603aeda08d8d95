"""HTTP routes of campaigns, runs, uploads and recordings."""

from __future__ import annotations

import json
import uuid
from typing import Annotated

from fastapi import APIRouter, Body, Header, Query, Request
from fastapi.concurrency import run_in_threadpool
from sqlalchemy import select
from starlette.responses import FileResponse, JSONResponse, Response

from dmhub.audit import service as audit
from dmhub.core.deps import BlobStoreDep, DatabaseDep, SessionDep, SettingsDep
from dmhub.core.errors import ProblemError, problem_response
from dmhub.core.i18n import LangQuery, language_of
from dmhub.core.openapi import problem_responses
from dmhub.core.paging import PageDep, paginate
from dmhub.core.storage import staged_body
from dmhub.equipment.dependencies import EditableEquipment, ReadableEquipment
from dmhub.figures.localize import localize_figure
from dmhub.measurements import receiving, schemas, service, uploads
from dmhub.measurements import spectra as measured_spectra
from dmhub.measurements.dependencies import (
    EditableCampaign,
    EditableRun,
    EditableUpload,
    MeasurementReader,
    MeasurementWriter,
    ReadableCampaign,
    ReadableJig,
    ReadableRecording,
    ReadableRun,
    ReadableUpload,
)
from dmhub.measurements.interface import InterfaceRequest, derive_interface_recording
from dmhub.measurements.jig import create_jig_correction
from dmhub.measurements.models import JigCorrection, Recording, Upload

router = APIRouter(prefix="/projects/{project_id}", tags=["measurements"])

#: Longest JSON text taken in a query parameter: percent-encoded (up to 3 bytes a character) with the rest
#: of the URL it stays under the 64 KiB URL limit of the HTTP parser (httptools), which refuses a longer
#: one as a bare 400 before the app (issue #15). About 100 channel mappings.
MAX_JSON_QUERY_CHARS = 16_000


# -- campaigns ------------------------------------------------------------------------------------------------


@router.get("/equipment/{equipment_id}/campaigns")
def campaigns_list(
    equipment: ReadableEquipment, _: MeasurementReader, session: SessionDep, page: PageDep
) -> schemas.CampaignPage:
    """The equipment's test campaigns by date and name."""
    rows, total = service.page_campaigns(session=session, equipment=equipment, page=page)
    return schemas.CampaignPage.of([service.campaign_read(c) for c in rows], total=total, **page.model_dump())


@router.post("/equipment/{equipment_id}/campaigns", status_code=201)
def campaigns_create(
    body: schemas.CampaignCreate, equipment: EditableEquipment, access: MeasurementWriter, session: SessionDep
) -> schemas.CampaignRead:
    """Start a test campaign on the device: facility, date and measurement method."""
    campaign = service.create_campaign(session=session, equipment=equipment, data=body)
    audit.record(session, access.principal, "campaign.created", campaign, project_id=equipment.project_id)
    return service.campaign_read(campaign)


@router.get("/campaigns/{campaign_id}")
def campaigns_get(found: ReadableCampaign) -> schemas.CampaignRead:
    """One test campaign."""
    return service.campaign_read(found[0])


@router.patch("/campaigns/{campaign_id}")
def campaigns_update(
    body: schemas.CampaignUpdate, found: EditableCampaign, access: MeasurementWriter, session: SessionDep
) -> schemas.CampaignRead:
    """Change the fields given of a campaign."""
    campaign = service.update_campaign(session=session, campaign=found[0], data=body)
    audit.record(session, access.principal, "campaign.updated", campaign, project_id=access.project.id)
    return service.campaign_read(campaign)


# -- runs -----------------------------------------------------------------------------------------------------


@router.get("/campaigns/{campaign_id}/runs")
def runs_list(found: ReadableCampaign, session: SessionDep, page: PageDep) -> schemas.RunPage:
    """The campaign's runs, oldest first."""
    rows, total = service.page_runs(session=session, campaign=found[0], page=page)
    return schemas.RunPage.of([service.run_read(r) for r in rows], total=total, **page.model_dump())


@router.post("/campaigns/{campaign_id}/runs", status_code=201)
def runs_create(
    body: schemas.RunCreate, found: EditableCampaign, access: MeasurementWriter, session: SessionDep
) -> schemas.RunRead:
    """Add a run (one operating condition, or a background) to the campaign."""
    run = service.create_run(session=session, campaign=found[0], data=body)
    audit.record(session, access.principal, "run.created", run, project_id=access.project.id)
    return service.run_read(run)


@router.get("/runs/{run_id}")
def runs_get(found: ReadableRun) -> schemas.RunRead:
    """One run with its operating condition."""
    return service.run_read(found[0])


@router.patch("/runs/{run_id}")
def runs_update(
    body: schemas.RunUpdate, found: EditableRun, access: MeasurementWriter, session: SessionDep
) -> schemas.RunRead:
    """Change the fields given of a run."""
    run = service.update_run(session=session, campaign=found[1], run=found[0], data=body)
    audit.record(session, access.principal, "run.updated", run, project_id=access.project.id)
    return service.run_read(run)


# -- uploads --------------------------------------------------------------------------------------------------


class UploadCreate(schemas.BaseModel):
    filename: str = schemas.Field(min_length=1, max_length=1000)
    size_bytes: int | None = schemas.Field(
        default=None, ge=0, le=2**62, description="total size, if known (checked)"
    )


def _upload_read(u: Upload) -> schemas.UploadRead:
    return schemas.UploadRead.model_validate(u)


@router.post("/runs/{run_id}/uploads", status_code=201, responses=problem_responses(413))
def uploads_create(
    body: UploadCreate,
    found: EditableRun,
    access: MeasurementWriter,
    session: SessionDep,
    blobs: BlobStoreDep,
    settings: SettingsDep,
) -> schemas.UploadRead:
    """Start a (resumable) upload: send the bytes with ``PUT …/uploads/{id}/content``, then ingest."""
    upload = receiving.create_upload(
        session=session,
        blobs=blobs,
        run=found[0],
        filename=body.filename,
        size_bytes=body.size_bytes,
        max_bytes=settings.max_upload_bytes,
        actor_id=access.principal.user.id,
    )
    return _upload_read(upload)


@router.get("/runs/{run_id}/uploads")
def uploads_list(found: ReadableRun, session: SessionDep, page: PageDep) -> schemas.UploadPage:
    """The run's uploads that are not ingested yet — still receiving, or waiting for a channel mapping —
    newest first (a client that was closed finds its pending mapping here)."""
    return schemas.UploadPage.from_list(
        [_upload_read(u) for u in receiving.list_pending(session=session, run=found[0])], page
    )


@router.get("/uploads/{upload_id}")
def uploads_get(upload: ReadableUpload) -> schemas.UploadRead:
    """State of an upload; ``received_bytes`` tells a client where to resume."""
    return _upload_read(upload)


@router.put(
    "/uploads/{upload_id}/content",
    responses=problem_responses(413),
    openapi_extra={
        "requestBody": {
            "content": {"application/octet-stream": {"schema": {"type": "string", "format": "binary"}}}
        }
    },
)
async def uploads_append(
    request: Request,
    upload: EditableUpload,
    session: SessionDep,
    db: DatabaseDep,
    settings: SettingsDep,
    upload_offset: Annotated[
        int, Header(ge=0, le=2**62, description="byte offset of this part (resume)")
    ] = 0,
) -> schemas.UploadRead:
    """Stream (part of) the file's bytes as the raw request body, starting at ``Upload-Offset``. The bytes
    are durable (and counted in ``received_bytes``) every 16 MiB, so a part cut off midway resumes from
    there."""
    upload_id = upload.id
    await run_in_threadpool(service.end_reads, session)
    fresh = await receiving.append_upload(
        db=db,
        upload_id=upload_id,
        offset=upload_offset,
        chunks=request.stream(),
        max_bytes=settings.max_upload_bytes,
    )
    return _upload_read(fresh)


@router.delete("/uploads/{upload_id}", status_code=204)
def uploads_delete(upload: EditableUpload, session: SessionDep) -> Response:
    """Abandon an upload that was not ingested; its staged bytes are deleted."""
    if upload.state == "ingested":
        raise ProblemError(409, "this upload was ingested; its recording is immutable")
    receiving.discard_upload(session=session, upload=upload)
    return Response(status_code=204)


def _ingest_response(
    outcome: uploads.IngestOutcome, recording_status: int = 201
) -> JSONResponse | schemas.RecordingRead:
    if outcome.problem is not None:
        p = outcome.problem
        extra = dict(p.extra)
        if outcome.kept_for_mapping:
            extra["upload_id"] = str(outcome.upload_id)
            extra["upload_state"] = outcome.upload_state
        return problem_response(p.status, p.detail, title=p.title, slug=p.slug, errors=p.errors, extra=extra)
    assert outcome.recording is not None
    return JSONResponse(
        json.loads(service.recording_read(outcome.recording).model_dump_json()), status_code=recording_status
    )


@router.post(
    "/uploads/{upload_id}/ingest",
    status_code=201,
    response_model=schemas.RecordingRead,
    responses={
        409: {"description": "duplicate content"},
        **problem_responses(413, s413="the file's data exceed a size limit"),
        422: {"description": "the file was rejected or needs a mapping"},
    },
)
def uploads_ingest(
    upload: EditableUpload,
    access: MeasurementWriter,
    session: SessionDep,
    db: DatabaseDep,
    blobs: BlobStoreDep,
    settings: SettingsDep,
    body: Annotated[schemas.IngestOptions | None, Body()] = None,
) -> Response:
    """Validate the uploaded file and store it as an immutable recording.

    A file that does not describe its channels — or whose refusal a mapping can fix (unknown unit,
    repeated channel names, missing sample rate …) — leaves the upload waiting (``needs_mapping``, 422 with
    the raw channels and the ``upload_id``); post again with a ``mapping`` or ``fs_hz``. Any other refused
    file is deleted: nothing of it remains.
    """
    from dmhub.measurements.dependencies import visible_run

    found = visible_run(session, upload.run_id, access)
    assert found is not None  # the path check saw it
    _run, _campaign, equipment = found
    upload_id, equipment_id, project_id = upload.id, equipment.id, access.project.id
    service.end_reads(session)
    outcome = uploads.ingest_staged(
        db=db,
        blobs=blobs,
        equipment_id=equipment_id,
        upload_id=upload_id,
        options=body or schemas.IngestOptions(),
        max_bytes=settings.max_upload_bytes,
        actor=access.principal,
        project_id=project_id,
    )
    return _ingest_response(outcome)


def _mapping_query(text: str | None) -> list[schemas.ChannelMappingIn] | None:
    if text is None:
        return None
    try:
        return schemas.ChannelMappingList.validate_json(text)
    except ValueError as exc:
        errors = getattr(exc, "errors", None)
        msg = "; ".join(
            f"{'.'.join(str(x) for x in e['loc'])}: {e['msg']}" if e.get("loc") else e["msg"]
            for e in (errors() if callable(errors) else [])
        ) or str(exc)
        raise ProblemError(
            422,
            f"mapping: not a JSON list of channel mappings ({msg})",
            errors=[{"loc": ["query", "mapping"], "msg": msg}],
        ) from None


# -- recordings -----------------------------------------------------------------------------------------------


@router.get("/runs/{run_id}/recordings")
def recordings_list(found: ReadableRun, session: SessionDep, page: PageDep) -> schemas.RecordingPage:
    """The run's recordings, oldest first (their metadata; the samples are in ``…/recordings/{id}/data``)."""
    rows, total = service.list_recordings(session=session, run=found[0], page=page)
    return schemas.RecordingPage.of(
        [service.recording_read(r) for r in rows], total=total, **page.model_dump()
    )


@router.post(
    "/runs/{run_id}/recordings",
    status_code=201,
    response_model=schemas.RecordingRead,
    responses=problem_responses(413),
    openapi_extra={
        "requestBody": {
            "content": {"application/octet-stream": {"schema": {"type": "string", "format": "binary"}}}
        }
    },
)
async def recordings_upload(
    request: Request,
    found: EditableRun,
    access: MeasurementWriter,
    session: SessionDep,
    db: DatabaseDep,
    blobs: BlobStoreDep,
    settings: SettingsDep,
    filename: Annotated[
        str, Query(min_length=1, max_length=1000, description="the file's name (its format)")
    ],
    fs_hz: Annotated[
        float | None, Query(ge=1e-3, le=1e9, description="sample rate [Hz] when the file does not state it")
    ] = None,
    mapping: Annotated[
        str | None,
        Query(
            max_length=MAX_JSON_QUERY_CHARS,
            description="the channel mapping as a JSON list of {key, name, quantity, unit, axis, sensor, skip} "
            "(as posted to …/uploads/{id}/ingest), for files that do not describe their channels; a longer "
            "one goes in the body of the resumable flow's ingest",
        ),
    ] = None,
) -> Response:
    """Upload a whole file as the raw request body and ingest it in one request.

    For large files or flaky connections use the resumable ``…/uploads`` flow; when the file needs a
    channel mapping (or its refusal is one a mapping can fix), the 422 answer carries the ``upload_id`` to
    post the mapping to — the file is kept, not sent again. The upload row is committed before the body
    streams and the recording inserted in a short transaction at the end: no database transaction is
    open while the body streams or the file is read.
    """
    run, _campaign, equipment = found
    options = schemas.IngestOptions(fs_hz=fs_hz, mapping=_mapping_query(mapping))
    length = request.headers.get("content-length")
    actor, project_id, equipment_id = access.principal, access.project.id, equipment.id
    await run_in_threadpool(service.end_reads, session)
    # database steps on worker threads, never on the event loop (see receiving.append_upload)
    upload = await run_in_threadpool(
        receiving.start_upload,
        db=db,
        blobs=blobs,
        run=run,
        filename=filename,
        size_bytes=int(length) if length and length.isdigit() else None,
        max_bytes=settings.max_upload_bytes,
        actor_id=actor.user.id,
        resumable=False,
    )
    try:
        await receiving.append_upload(
            db=db, upload_id=upload.id, offset=0, chunks=request.stream(), max_bytes=settings.max_upload_bytes
        )
    except BaseException:
        await run_in_threadpool(receiving.discard_by_id, db=db, upload_id=upload.id)
        raise
    outcome = await run_in_threadpool(
        uploads.ingest_staged,
        db=db,
        blobs=blobs,
        equipment_id=equipment_id,
        upload_id=upload.id,
        options=options,
        max_bytes=settings.max_upload_bytes,
        actor=actor,
        project_id=project_id,
    )
    return _ingest_response(outcome)


@router.get("/recordings/{recording_id}")
def recordings_get(recording: ReadableRecording) -> schemas.RecordingRead:
    """One recording's metadata: channels, units, sampling rate, content hash and provenance."""
    return service.recording_read(recording)


def _download(blobs: BlobStoreDep, sha256: str, filename: str, media_type: str) -> FileResponse:
    return FileResponse(
        blobs.path_for(sha256),
        media_type=media_type,
        filename=filename,
        headers={"ETag": f'"{sha256}"', "Cache-Control": "private, max-age=31536000, immutable"},
    )


@router.get("/recordings/{recording_id}/original", response_class=FileResponse)
def recordings_download_original(recording: ReadableRecording, blobs: BlobStoreDep) -> FileResponse:
    """The file exactly as it was uploaded."""
    if recording.original_sha256 is None:
        raise ProblemError(404, "this recording was derived by the system; it has no uploaded original")
    return _download(
        blobs, recording.original_sha256, recording.original_filename, "application/octet-stream"
    )


@router.get("/recordings/{recording_id}/canonical", response_class=FileResponse)
def recordings_download_canonical(recording: ReadableRecording, blobs: BlobStoreDep) -> FileResponse:
    """The canonical HDF5 (``dmhub.recording`` layout, SI units)."""
    stem = recording.original_filename.rsplit(".", 1)[0]
    return _download(blobs, recording.content_sha256, f"{stem}.dmhub.h5", "application/x-hdf5")


@router.get("/recordings/{recording_id}/preview")
def recordings_preview(
    recording: ReadableRecording,
    blobs: BlobStoreDep,
    t_start: Annotated[
        float | None, Query(allow_inf_nan=False, ge=-1e9, le=1e9, description="window start [s]")
    ] = None,
    t_end: Annotated[
        float | None, Query(allow_inf_nan=False, ge=-1e9, le=1e9, description="window end [s]")
    ] = None,
    channels: Annotated[list[str] | None, Query(description="channel names (default: all)")] = None,
    max_points: Annotated[
        int, Query(ge=2, le=20000, description="at most this many points per channel")
    ] = 2000,
) -> schemas.PreviewRead:
    """A time window decimated on the server to min/max envelopes (at most ``max_points`` per channel)."""
    measured_spectra.require_time_series(recording, "a time-series preview")
    return service.preview(
        recording=recording,
        blobs=blobs,
        t_start=t_start,
        t_end=t_end,
        channels=channels,
        max_points=max_points,
    )


@router.get("/recordings/{recording_id}/figure")
def recordings_figure(
    request: Request,
    recording: ReadableRecording,
    blobs: BlobStoreDep,
    channel: Annotated[
        list[str] | None, Query(description="only these channels (repeat the parameter; default all)")
    ] = None,
    t_start_s: Annotated[
        float | None, Query(allow_inf_nan=False, description="window start [s] (default the first sample)")
    ] = None,
    t_end_s: Annotated[
        float | None, Query(allow_inf_nan=False, description="window end [s] (default the last sample)")
    ] = None,
    max_points: Annotated[
        int, Query(ge=2, le=20000, description="at most this many points per channel")
    ] = 2000,
    lang: LangQuery = None,
) -> dict[str, object]:
    """The standard time-series figure of a window (``{"data": [...], "layout": {...}}`` for
    ``Plotly.react``): min/max envelopes decimated on the server so no peak is lost, one row per unit,
    time [s] and the channels' SI units on the axes. A viewer zooms by asking again for the new window."""
    measured_spectra.require_time_series(recording, "the time-series figure")
    figure = service.figure(
        recording=recording,
        blobs=blobs,
        channels=channel,
        t_start_s=t_start_s,
        t_end_s=t_end_s,
        max_points=max_points,
    )
    return localize_figure(figure, language_of(request.headers, lang))


__all__ = ["Recording", "router"]


@router.post("/recordings/{recording_id}/interface", status_code=201)
def recordings_derive_interface(
    body: InterfaceRequest,
    recording: ReadableRecording,
    access: MeasurementWriter,
    session: SessionDep,
    blobs: BlobStoreDep,
) -> schemas.RecordingRead:
    """Compute the 6 interface components from sensor channels (eqs. 7.2.1.1-1/-3 or N sensors) and store
    them as a new recording with its provenance."""
    from dmhub.measurements.dependencies import visible_run

    measured_spectra.require_time_series(recording, "the interface derivation")
    found = visible_run(session, recording.run_id, access)
    assert found is not None
    derived = derive_interface_recording(
        session=session,
        blobs=blobs,
        source=recording,
        campaign=found[1],
        request=body,
        actor_id=access.principal.user.id,
    )
    audit.record(
        session,
        access.principal,
        "recording.derived",
        derived,
        project_id=access.project.id,
        details={"from": str(recording.id), "method": body.method},
    )
    return service.recording_read(derived)


# -- jig corrections ------------------------------------------------------------------------------------------


@router.post(
    "/campaigns/{campaign_id}/jig-corrections",
    status_code=201,
    responses=problem_responses(413),
    openapi_extra={
        "requestBody": {
            "content": {"application/octet-stream": {"schema": {"type": "string", "format": "binary"}}}
        }
    },
)
async def jig_corrections_create(
    request: Request,
    found: EditableCampaign,
    access: MeasurementWriter,
    session: SessionDep,
    blobs: BlobStoreDep,
    settings: SettingsDep,
    filename: Annotated[
        schemas.UploadFilename | None,
        Query(
            min_length=1,
            max_length=1000,
            description="FRF set file name (.h5 or .uff); required unless recording_id is given",
        ),
    ] = None,
    name: Annotated[str | None, Query(max_length=200)] = None,
    points: Annotated[
        str | None,
        Query(
            max_length=MAX_JSON_QUERY_CHARS,
            description='UFF / FRF recording: excitation points as JSON {"node": [x, y, z]} in metres',
        ),
    ] = None,
    recording_id: Annotated[
        uuid.UUID | None,
        Query(
            description="instead of a file: an FRF recording (kind frf) of a run of this campaign, whose "
            "FRFs are used as an uploaded UFF FRF set would be (no body)"
        ),
    ] = None,
) -> schemas.JigCorrectionRead:
    """Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω); or compute it from
    an FRF recording already uploaded to a run of the campaign (``recording_id``, empty body)."""
    if recording_id is not None:
        return await _jig_from_recording(request, found, access, session, blobs, recording_id, name, points)
    if filename is None:
        msg = (
            "give the FRF set file's name (filename) with its bytes, or the recording_id of an FRF recording"
        )
        raise ProblemError(422, msg, errors=[{"loc": ["query", "filename"], "msg": msg}])
    async with staged_body(
        blobs, request.stream(), max_bytes=settings.max_upload_bytes, filename=filename
    ) as staging:
        row = await run_in_threadpool(
            create_jig_correction,
            session=session,
            blobs=blobs,
            campaign=found[0],
            staging=staging,
            filename=filename,
            name=name,
            points_json=points,
            actor_id=access.principal.user.id,
        )
    audit.record(session, access.principal, "jig_correction.created", row, project_id=access.project.id)
    return schemas.JigCorrectionRead.model_validate(row)


async def _jig_from_recording(  # type: ignore[no-untyped-def]
    request: Request,
    found,
    access,
    session,
    blobs,
    recording_id: uuid.UUID,
    name: str | None,
    points: str | None,
) -> schemas.JigCorrectionRead:
    from dmhub.measurements.dependencies import visible_recording
    from dmhub.measurements.jig import create_jig_correction_from_recording
    from dmhub.measurements.models import Run

    async for chunk in request.stream():
        if chunk:
            msg = "give either an FRF set file (body) or recording_id, not both"
            raise ProblemError(422, msg, errors=[{"loc": ["query", "recording_id"], "msg": msg}])
    campaign = found[0]
    recording = visible_recording(session, recording_id, access)
    run = session.get(Run, recording.run_id) if recording is not None else None
    if recording is None or run is None or run.campaign_id != campaign.id:
        msg = f"there is no recording {recording_id} in campaign '{campaign.name}'"
        raise ProblemError(422, msg, errors=[{"loc": ["query", "recording_id"], "msg": msg}])
    row = await run_in_threadpool(
        create_jig_correction_from_recording,
        session=session,
        blobs=blobs,
        campaign=campaign,
        recording=recording,
        name=name,
        points_json=points,
        actor_id=access.principal.user.id,
    )
    audit.record(
        session,
        access.principal,
        "jig_correction.created",
        row,
        project_id=access.project.id,
        details={"from_recording": str(recording_id)},
    )
    return schemas.JigCorrectionRead.model_validate(row)


@router.get("/campaigns/{campaign_id}/jig-corrections")
def jig_corrections_list(
    found: ReadableCampaign, session: SessionDep, page: PageDep
) -> schemas.JigCorrectionPage:
    """The campaign's jig corrections, oldest first."""
    rows, total = paginate(
        session,
        select(JigCorrection)
        .where(JigCorrection.campaign_id == found[0].id)
        .order_by(JigCorrection.created_at, JigCorrection.id),
        page,
    )
    return schemas.JigCorrectionPage.of(
        [schemas.JigCorrectionRead.model_validate(r) for r in rows], total=total, **page.model_dump()
    )


@router.get("/jig-corrections/{jig_id}")
def jig_corrections_get(jig: ReadableJig) -> schemas.JigCorrectionRead:
    """One jig correction (the measured rig transfer matrix and how it was derived)."""
    return schemas.JigCorrectionRead.model_validate(jig)


@router.get("/jig-corrections/{jig_id}/data", response_class=FileResponse)
def jig_corrections_download(jig: ReadableJig, blobs: BlobStoreDep) -> FileResponse:
    """The correction as HDF5: freq_hz, q (n_freq, 6, 6) complex, rank, condition_number."""
    return _download(blobs, jig.q_sha256, f"{jig.name.rsplit('.', 1)[0]}.jig.h5", "application/x-hdf5")
