"""HTTP routes of jobs: start (202), list, get, cancel, and progress as Server-Sent Events."""

from __future__ import annotations

import uuid
from collections.abc import AsyncIterator
from typing import Annotated

import anyio
import anyio.to_thread
from fastapi import APIRouter, Header, Query, Request, Response
from fastapi.sse import EventSourceResponse, ServerSentEvent

from dmhub.audit import service as audit
from dmhub.core.db import Database
from dmhub.core.deps import DatabaseDep, SessionDep, SettingsDep
from dmhub.core.http_cache import etag_matches
from dmhub.core.paging import PageDep
from dmhub.jobs import service, signals
from dmhub.jobs.dependencies import CancellableJob, JobReader, JobStarter, ReadableJob
from dmhub.jobs.models import FINISHED, Job
from dmhub.jobs.registry import registered_kinds
from dmhub.jobs.schemas import (
    JobCreate,
    JobEvent,
    JobFilters,
    JobKindPage,
    JobPage,
    JobRead,
    JobStatusRead,
)

router = APIRouter(prefix="/projects/{project_id}", tags=["jobs"])


def _location(job: Job) -> str:
    return f"/api/v1/projects/{job.project_id}/jobs/{job.id}"


@router.post(
    "/jobs",
    status_code=202,
    responses={
        200: {"model": JobRead, "description": "the job this Idempotency-Key already started (a replay)"},
        409: {"description": "the Idempotency-Key was used for a different request"},
        422: {"description": "unknown kind, or invalid params (the error's loc names the field)"},
    },
)
def jobs_create(
    body: JobCreate,
    access: JobStarter,
    session: SessionDep,
    settings: SettingsDep,
    request: Request,
    response: Response,
    idempotency_key: Annotated[
        str | None,
        Header(
            alias="Idempotency-Key",
            description="retrying a request with the same key returns the job it started instead of a new one",
        ),
    ] = None,
) -> JobRead:
    """Start a job: 202 with the queued job (poll it, or follow ``…/events``). The parameters and inputs
    are checked first; nothing is created for a request that cannot run."""
    kind = service.kind_or_422(body.kind)
    params = service.validate_params(kind, body.params)
    key = service.check_idempotency_key(idempotency_key)
    job, created = service.create(
        session, access=access, kind=kind, params=params, idempotency_key=key, settings=settings
    )
    if created:
        audit.record(session, access.principal, "job.created", job, details={"kind": job.kind})
        runner = request.app.state.jobs
        job_id = job.id
        service.after_commit(session, lambda: runner.submitted(job_id))
    else:
        response.status_code = 200
        response.headers["Idempotent-Replayed"] = "true"
    response.headers["Location"] = _location(job)
    return service.job_read(job)


@router.get("/jobs")
def jobs_list(access: JobReader, filters: Annotated[JobFilters, Query()], session: SessionDep) -> JobPage:
    """The project's jobs, newest first (a supplier sees only its organisation's)."""
    items, total = service.list_jobs(
        session,
        project_id=access.project.id,
        organisation_id=access.organisation_scope,
        kind=filters.kind,
        status=filters.status,
        equipment_id=filters.equipment_id,
        limit=filters.limit,
        offset=filters.offset,
    )
    return JobPage.of(
        [service.job_read(j) for j in items], total=total, limit=filters.limit, offset=filters.offset
    )


@router.get("/jobs/{job_id}")
def jobs_get(job: ReadableJob) -> JobRead:
    """A job: status, progress, attempts and, once succeeded, its result."""
    return service.job_read(job)


@router.get(
    "/jobs/{job_id}/status",
    responses={304: {"description": "the job has not changed since the state the If-None-Match ETag names"}},
)
def jobs_status(job: ReadableJob, request: Request, response: Response) -> JobStatusRead:
    """The slim state to poll: status, progress, message and links (the result by reference, not its
    summary: read ``links.job`` or the result itself). Send the ``ETag`` back in ``If-None-Match``: 304
    while nothing changed. ``…/events`` pushes the same changes as they happen."""
    tag = service.status_etag(job)
    headers = {"ETag": tag, "Cache-Control": "private, no-cache"}
    if etag_matches(request.headers.get("if-none-match"), tag):
        return Response(status_code=304, headers=headers)  # type: ignore[return-value]
    response.headers.update(headers)
    return service.job_status(job)


@router.post("/jobs/{job_id}/cancel")
def jobs_cancel(job: CancellableJob, access: JobStarter, session: SessionDep) -> JobRead:
    """Cancel a job: a queued one is cancelled at once; a running one stops at its next progress report
    (``cancel_requested`` is true until then); a finished one is left as it is."""
    outcome = service.cancel(session, job=job)
    job_id = job.id
    service.after_commit(session, lambda: signals.notify(job_id))
    if outcome != "finished":
        action = "job.cancelled" if outcome == "cancelled" else "job.cancel_requested"
        audit.record(session, access.principal, action, job, details={"kind": job.kind})
    return service.job_read(job)


def _read_event(database: Database, job_id: uuid.UUID) -> JobEvent | None:
    with database.session() as session:
        job = session.get(Job, job_id)
        return service.job_event(job) if job is not None else None


@router.get(
    "/jobs/{job_id}/events",
    response_class=EventSourceResponse,
    responses={200: {"description": "`progress` events while the job runs, then one `end` event"}},
)
async def jobs_events(
    job: ReadableJob, database: DatabaseDep, settings: SettingsDep
) -> AsyncIterator[ServerSentEvent]:
    """Progress as Server-Sent Events (``text/event-stream``): a ``progress`` event whenever status,
    progress or message change (data: status, progress, message, attempts, error), and a last ``end``
    event when the job has finished; then the stream closes (close your EventSource on ``end``). The
    changes are pushed to the stream by the workers as they write them, not polled."""
    job_id = job.id
    last: JobEvent | None = None
    sequence = 0
    pushed = settings.job_backend == "embedded" or not settings.is_sqlite
    wait_s = settings.job_events_fallback_seconds if pushed else settings.job_events_poll_seconds
    with signals.subscribe(job_id) as changed:
        while True:
            changed.clear()  # before reading: a change during the read wakes the next wait at once
            state = await anyio.to_thread.run_sync(_read_event, database, job_id)
            if state is None:
                return
            done = state.status in FINISHED
            if state != last or done:
                sequence += 1
                yield ServerSentEvent(
                    data=state.model_dump(mode="json"),
                    event="end" if done else "progress",
                    id=str(sequence),
                    retry=2000 if sequence == 1 else None,
                )
                last = state
            if done:
                return
            with anyio.move_on_after(wait_s):
                await changed.wait()


@router.get("/job-kinds")
def jobs_list_kinds(_access: JobReader, page: PageDep) -> JobKindPage:
    """The kinds of job this server runs, with the JSON Schema of their params (also in the ``JobCreate``
    schema of this document)."""
    return JobKindPage.from_list([service.kind_read(k) for k in registered_kinds().values()], page)
