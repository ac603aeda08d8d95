"""Starting, finding, listing and cancelling jobs (the request side; the worker side is
:mod:`dmhub.jobs.execution`)."""

from __future__ import annotations

import hashlib
import json
import re
import uuid
from collections.abc import Callable
from typing import Any

import pydantic
import sqlalchemy as sa
from sqlalchemy import event
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from dmhub import __version__
from dmhub.core.config import Settings
from dmhub.core.errors import Conflict, ProblemError
from dmhub.core.sqltypes import utcnow
from dmhub.jobs.models import Job, JobStatus
from dmhub.jobs.registry import JobKind, get_kind, registered_kinds
from dmhub.jobs.schemas import (
    AttemptRead,
    InputRead,
    JobEvent,
    JobKindRead,
    JobLinks,
    JobRead,
    JobStatusRead,
)
from dmhub.projects.access import ProjectAccess

IDEMPOTENCY_KEY = re.compile(r"^[\x21-\x7e]{1,200}$")  # visible ASCII, no spaces


def kind_or_422(name: str) -> JobKind:
    try:
        return get_kind(name)
    except KeyError:
        known = ", ".join(registered_kinds()) or "none"
        raise ProblemError(
            422,
            f"unknown job kind {name!r} (known kinds: {known})",
            errors=[{"loc": ["body", "kind"], "msg": f"unknown job kind {name!r}; known kinds: {known}"}],
        ) from None


def validate_params(kind: JobKind, raw: dict[str, Any]) -> pydantic.BaseModel:
    """The kind's parameter model, or a 422 whose ``loc`` starts ``["body", "params", …]``."""
    try:
        return kind.params_model.model_validate(raw)
    except pydantic.ValidationError as exc:
        errors = []
        for err in exc.errors():
            msg = str(err.get("msg", "invalid value")).removeprefix("Value error, ")
            loc = [p if isinstance(p, int) else str(p) for p in err.get("loc", ())]
            errors.append({"loc": ["body", "params", *loc], "msg": msg})
        fields = ", ".join(".".join(str(p) for p in e["loc"]) for e in errors)
        raise ProblemError(
            422, f"{len(errors)} invalid parameter{'s' if len(errors) != 1 else ''}: {fields}", errors=errors
        ) from None


def check_idempotency_key(key: str | None) -> str | None:
    if key is None:
        return None
    if not IDEMPOTENCY_KEY.match(key):
        raise ProblemError(
            422,
            "the Idempotency-Key header must be 1 to 200 visible ASCII characters (a UUID is a good choice)",
            errors=[{"loc": ["header", "Idempotency-Key"], "msg": "1 to 200 visible ASCII characters"}],
        )
    return key


def request_digest(*, project_id: uuid.UUID, kind: str, params: dict[str, Any]) -> str:
    """What makes two requests "the same" for an idempotency key: project, kind and the validated
    parameters (defaults filled in)."""
    canonical = json.dumps(
        {"project_id": str(project_id), "kind": kind, "params": params}, sort_keys=True, separators=(",", ":")
    )
    return hashlib.sha256(canonical.encode()).hexdigest()


def _by_key(session: Session, requester: uuid.UUID, key: str) -> Job | None:
    return session.scalar(sa.select(Job).where(Job.requested_by_id == requester, Job.idempotency_key == key))


def _replay(existing: Job, digest: str, key: str) -> Job:
    if existing.request_sha256 != digest:
        raise Conflict(
            f"the Idempotency-Key {key!r} was already used for a different request (job {existing.id}); "
            "use a new key for a new job"
        )
    return existing


def create(
    session: Session,
    *,
    access: ProjectAccess,
    kind: JobKind,
    params: pydantic.BaseModel,
    idempotency_key: str | None,
    settings: Settings,
) -> tuple[Job, bool]:
    """Queue a job (or find the one this idempotency key already started); returns ``(job, created)``.

    The kind's ``prepare`` resolves and permission-checks the inputs first (raising 404/422), so a job
    exists only for a request that can run.
    """
    params_json = params.model_dump(mode="json")
    requester = access.principal.user.id
    digest = request_digest(project_id=access.project.id, kind=kind.name, params=params_json)
    if idempotency_key is not None:
        existing = _by_key(session, requester, idempotency_key)
        if existing is not None:
            return _replay(existing, digest, idempotency_key), False
    scope, inputs = kind.prepare(session, access, params, settings)
    if scope.project_id != access.project.id or not access.can_see(scope.organisation_id):
        raise RuntimeError(f"job kind {kind.name!r} prepared a scope outside the caller's view: {scope}")
    now = utcnow()
    job = Job(
        id=uuid.uuid4(),
        kind=kind.name,
        params=params_json,
        inputs=[{"kind": i.kind, "id": str(i.id), "sha256": i.sha256} for i in inputs],
        project_id=scope.project_id,
        equipment_id=scope.equipment_id,
        organisation_id=scope.organisation_id,
        status=JobStatus.QUEUED.value,
        progress=0.0,
        progress_message="queued",
        cancel_requested=False,
        attempts=0,
        max_attempts=settings.job_max_attempts or kind.max_attempts,
        created_at=now,
        enqueued_at=now,
        history=[],
        requested_by_id=requester,
        idempotency_key=idempotency_key,
        request_sha256=digest,
        software_version=__version__,
    )
    session.add(job)
    try:
        session.flush()
    except IntegrityError:
        # The same key raced in from a concurrent request and won; answer as a replay of it.
        session.rollback()
        existing = _by_key(session, requester, idempotency_key) if idempotency_key is not None else None
        if existing is None:
            raise
        assert idempotency_key is not None
        return _replay(existing, digest, idempotency_key), False
    return job, True


def after_commit(session: Session, callback: Callable[[], None]) -> None:
    """Run ``callback`` once the session's transaction is committed (never on a rollback): a job is
    handed to a runner only when its row is visible to the runner."""

    def _run(_session: Session) -> None:
        callback()

    event.listen(session, "after_commit", _run, once=True)


def get(session: Session, job_id: uuid.UUID) -> Job | None:
    return session.get(Job, job_id)


def visible(session: Session, job_id: uuid.UUID, access: ProjectAccess | None) -> Job | None:
    """The job if it is in the caller's project and (for a supplier) its own organisation's."""
    if access is None:
        return None
    job = session.get(Job, job_id)
    if job is None or job.project_id != access.project.id or not access.can_see(job.organisation_id):
        return None
    return job


def list_jobs(
    session: Session,
    *,
    project_id: uuid.UUID,
    organisation_id: uuid.UUID | None,
    kind: str | None = None,
    status: JobStatus | None = None,
    equipment_id: uuid.UUID | None = None,
    limit: int = 50,
    offset: int = 0,
) -> tuple[list[Job], int]:
    """The project's jobs, newest first; ``organisation_id`` (a supplier's scope) keeps only that
    organisation's."""
    conditions: list[sa.ColumnElement[bool]] = [Job.project_id == project_id]
    if organisation_id is not None:
        conditions.append(Job.organisation_id == organisation_id)
    if kind:
        conditions.append(Job.kind == kind)
    if status is not None:
        conditions.append(Job.status == status.value)
    if equipment_id is not None:
        conditions.append(Job.equipment_id == equipment_id)
    total = session.scalar(sa.select(sa.func.count()).select_from(Job).where(*conditions)) or 0
    rows = session.scalars(
        sa.select(Job).where(*conditions).order_by(Job.created_at.desc(), Job.id).limit(limit).offset(offset)
    ).all()
    return list(rows), total


def cancel(session: Session, *, job: Job) -> str:
    """Cancel a job: a queued one at once (``cancelled``), a running one at its next progress report
    (``requested``); a finished one is left as it is (``finished``): cancelling is idempotent."""
    now = utcnow()
    outcome = "finished"
    queued = session.execute(
        sa.update(Job)
        .where(Job.id == job.id, Job.status == JobStatus.QUEUED.value)
        .values(
            status=JobStatus.CANCELLED.value,
            cancel_requested=True,
            finished_at=now,
            error="cancelled on request before it started",
            progress_message="cancelled",
        )
        .execution_options(synchronize_session=False)
    )
    if queued.rowcount == 1:  # type: ignore[attr-defined]
        outcome = "cancelled"
    else:
        running = session.execute(
            sa.update(Job)
            .where(Job.id == job.id, Job.status == JobStatus.RUNNING.value)
            .values(cancel_requested=True)
            .execution_options(synchronize_session=False)
        )
        if running.rowcount == 1:  # type: ignore[attr-defined]
            outcome = "requested"
    session.refresh(job)
    return outcome


def job_read(job: Job) -> JobRead:
    finished = JobStatus(job.status) is JobStatus.SUCCEEDED
    return JobRead(
        id=job.id,
        kind=job.kind,
        status=JobStatus(job.status),
        params=job.params,
        inputs=[InputRead.model_validate(i) for i in job.inputs],
        project_id=job.project_id,
        equipment_id=job.equipment_id,
        organisation_id=job.organisation_id,
        progress=job.progress,
        message=job.progress_message,
        cancel_requested=job.cancel_requested,
        attempts=job.attempts,
        max_attempts=job.max_attempts,
        created_at=job.created_at,
        started_at=job.started_at,
        finished_at=job.finished_at,
        heartbeat_at=job.heartbeat_at,
        worker=job.lease_owner,
        error=job.error,
        result=job.result if finished else None,
        history=[AttemptRead.model_validate(h) for h in job.history],
        requested_by_id=job.requested_by_id,
        idempotency_key=job.idempotency_key,
        software_version=job.software_version,
    )


#: Where a reference a job kind stores in its result (``analysis_id``, …) can be read, under the project.
RESULT_PATHS = {
    "analysis_id": "analyses",
    "dynamics_result_id": "dynamics/results",
    "compliance_id": "compliance",
}


def job_links(job: Job) -> JobLinks:
    base = f"/api/v1/projects/{job.project_id}"
    refs: dict[str, str] = {}
    if job.status == JobStatus.SUCCEEDED.value and isinstance(job.result, dict):
        for key, value in job.result.items():
            if key in RESULT_PATHS and isinstance(value, str):
                refs[key] = f"{base}/{RESULT_PATHS[key]}/{value}"
            elif key.endswith("_id") and isinstance(value, str):
                refs[key] = value
    return JobLinks(job=f"{base}/jobs/{job.id}", events=f"{base}/jobs/{job.id}/events", result=refs)


def _progress(job: Job) -> dict[str, Any]:
    """Where a job stands, as the status and event bodies name it."""
    return {
        "status": JobStatus(job.status),
        "progress": job.progress,
        "message": job.progress_message,
        "attempts": job.attempts,
        "max_attempts": job.max_attempts,
        "cancel_requested": job.cancel_requested,
        "error": job.error,
    }


def job_status(job: Job) -> JobStatusRead:
    return JobStatusRead(
        id=job.id,
        kind=job.kind,
        **_progress(job),
        links=job_links(job),
    )


def status_etag(job: Job) -> str:
    """Names one state of the job: changes whenever status, progress, message, attempts or the cancel
    flag do (a finished job's state never changes again)."""
    from dmhub.core.http_cache import strong_etag

    return strong_etag(
        "job-status",
        str(job.id),
        job.status,
        repr(job.progress),
        job.progress_message,
        str(job.attempts),
        str(job.cancel_requested),
        job.error or "",
    )


def job_event(job: Job) -> JobEvent:
    return JobEvent(
        id=job.id,
        **_progress(job),
        result=job.result if job.status == JobStatus.SUCCEEDED.value else None,
    )


def kind_read(kind: JobKind) -> JobKindRead:
    return JobKindRead(
        name=kind.name,
        description=kind.description,
        max_attempts=kind.max_attempts,
        params_schema=kind.params_model.model_json_schema(),
    )
