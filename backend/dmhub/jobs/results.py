"""The one job-result pipeline shared by the analyses, dynamics and compliance job kinds.

A job kind's ``run`` resolves its inputs again (:func:`in_job`), checks they are the ones it was requested
with (:func:`check_inputs`), computes with :mod:`dmhub.science` (:func:`science` turns the science's
``ValueError`` into a failed job with the step's name), writes its arrays as one content-addressed blob and
returns :func:`finish`'s outcome. ``finish``'s ``commit`` writes the result row — a :class:`ResultRow`
subclass: the provenance columns every derived result carries — in the transaction that marks the job
succeeded, and records ``<audit_type>.created`` on behalf of who asked for the job.

The rows' HTTP side is shared too: :func:`result_data` answers ``GET …/data`` (the stored blob, as it was
written) for any of the three row types.
"""

from __future__ import annotations

import uuid
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from datetime import datetime
from functools import partial
from typing import TYPE_CHECKING, Any, Protocol, TypeVar

import sqlalchemy as sa
from pydantic import BaseModel
from sqlalchemy.orm import Mapped, Session, mapped_column

from dmhub.audit import service as audit
from dmhub.core.errors import ProblemError
from dmhub.core.paging import Page, PageQuery
from dmhub.core.sqltypes import UTCDateTime, utcnow
from dmhub.projects.access import visible_path_object

from .registry import InputRef, JobContext, JobFailed, JobOutcome

if TYPE_CHECKING:
    from dmhub.jobs.models import Job
    from dmhub.projects.access import ProjectAccess


class ResultRow:
    """The provenance columns of every job result row (``analyses``, ``dynamics_results``,
    ``compliance_results``): what was computed (``params``), from what (``inputs``: kind, id and SHA-256 of
    each), with which software, the small JSON summary and where the arrays are (an immutable blob named by
    its SHA-256). ``job_id`` is not a foreign key on purpose: a result outlives the bookkeeping of the job
    that produced it. The scope columns (project, equipment, organisation) differ in nullability per table
    and stay with each row type."""

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    job_id: Mapped[uuid.UUID | None] = mapped_column(sa.Uuid, nullable=True, unique=True)
    params: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    inputs: Mapped[list[dict[str, Any]]] = mapped_column(sa.JSON)
    software_version: Mapped[str] = mapped_column(sa.String(200))
    summary: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    result_sha256: Mapped[str] = mapped_column(sa.String(64), index=True)
    result_size_bytes: Mapped[int] = mapped_column(sa.BigInteger)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)


def software_version() -> str:
    """dmhub and the numerical libraries whose versions decide the last bits of a result."""
    import h5py
    import numpy as np
    import scipy

    from dmhub import __version__

    return f"dmhub {__version__}; numpy {np.__version__}; scipy {scipy.__version__}; h5py {h5py.__version__}"


def in_job(build: Callable[[], Any]) -> Any:
    """Run the input resolution again inside the job; what was fine when it was requested but is not any
    more (a recording deleted, a run edited) fails the job with the reason."""
    try:
        return build()
    except ProblemError as exc:
        details = "; ".join(f"{'.'.join(str(p) for p in e['loc'][2:])}: {e['msg']}" for e in exc.errors or [])
        raise JobFailed(f"the inputs changed since the job was requested: {details or exc.detail}") from None


def science(step: str, fn: Callable[[], Any]) -> Any:
    """``fn()``; the science's ``ValueError`` fails the job as ``"<step>: <reason>"``."""
    try:
        return fn()
    except ValueError as exc:
        raise JobFailed(f"{step}: {exc}") from None


def requested_sha256(ctx: JobContext, kind: str, input_id: uuid.UUID) -> str | None:
    """The content hash an input of ``kind`` had when the job was requested (None: not an input)."""
    return next((i.sha256 for i in ctx.inputs if i.kind == kind and i.id == input_id), None)


class HasContent(Protocol):
    @property
    def id(self) -> uuid.UUID: ...
    @property
    def sha256(self) -> str: ...


def check_inputs(ctx: JobContext, recs: Sequence[HasContent], *, kind: str = "recording") -> None:
    """The inputs of ``kind`` read now are those the job was requested with (same blobs)."""
    for rec in recs:
        if requested_sha256(ctx, kind, rec.id) != rec.sha256:
            raise JobFailed(
                f"{kind.replace('_', ' ')} {rec.id} is not the one this job was requested for (content "
                f"{rec.sha256[:12]}…); start the job again"
            )


def check_input_refs(ctx: JobContext, now: Iterable[InputRef], what: str) -> None:
    """Every input the job was requested with has the same content now (``now``: the inputs resolved again
    inside the job)."""
    current = {(i.kind, i.id): i.sha256 for i in now}
    for ref in ctx.inputs:
        if current.get((ref.kind, ref.id)) != ref.sha256:
            raise JobFailed(
                f"the {ref.kind.replace('_', ' ')} {ref.id} changed since the job was requested; start the "
                f"{what} again"
            )


def inputs_json(ctx: JobContext) -> list[dict[str, Any]]:
    return [{"kind": i.kind, "id": str(i.id), "sha256": i.sha256} for i in ctx.inputs]


@dataclass(frozen=True)
class StoredBlob:
    sha256: str
    size_bytes: int


def finish(
    ctx: JobContext,
    row_type: type[ResultRow],
    blob: StoredBlob,
    *,
    result_key: str,
    summary: dict[str, Any],
    scope: Callable[[Session, Job | None], dict[str, Any]],
    columns: dict[str, Any] | None = None,
    audit_details: dict[str, Any] | None = None,
    job_summary: dict[str, Any] | None = None,
    extra_result: dict[str, Any] | None = None,
) -> JobOutcome:
    """The outcome whose ``commit`` writes one ``row_type`` row for the job (once: the same job finishing
    twice writes no second row) with the provenance columns, ``scope(session, job)``'s columns (it raises
    :class:`JobFailed` when the subject was deleted while the job ran) and the kind's own ``columns``.

    ``blob`` is the result blob already written with ``ctx.blobs``; ``summary`` is stored on the row and,
    unless ``job_summary`` is given, on the job; the job's result gets ``{result_key: row id}`` and
    ``extra_result``."""
    params = dict(ctx.params)
    inputs = inputs_json(ctx)
    version = software_version()
    job_id = ctx.job_id
    own = dict(columns or {})
    details = dict(audit_details or {})
    extra = dict(extra_result or {})
    action = f"{row_type.audit_type}.created"

    def commit(session: Session) -> dict[str, Any]:
        from dmhub.auth.models import User
        from dmhub.jobs.models import Job

        existing = session.query(row_type).filter(row_type.job_id == job_id).one_or_none()
        if existing is not None:
            return {result_key: str(existing.id), **extra}
        job = session.get(Job, job_id)
        row = row_type(
            id=uuid.uuid4(),
            job_id=job_id,
            params=params,
            inputs=inputs,
            software_version=version,
            summary=summary,
            result_sha256=blob.sha256,
            result_size_bytes=blob.size_bytes,
            **scope(session, job),
            **own,
        )
        session.add(row)
        session.flush()
        requester = session.get(User, job.requested_by_id) if job and job.requested_by_id else None
        audit.record(  # on behalf of who asked for it; where from is on the job.created event
            session,
            requester,
            action,
            row,
            details={**details, "job_id": str(job_id), "worker": job.lease_owner if job else None},
            via="job",
        )
        return {result_key: str(row.id), **extra}

    return JobOutcome(
        summary=summary if job_summary is None else job_summary,
        blobs=[("result", blob.sha256)],
        commit=commit,
    )


# --- reading the rows ----------------------------------------------------------------------------------

R = TypeVar("R", bound=ResultRow)


def list_rows(
    session: Session,
    row_type: type[R],
    *,
    project_id: uuid.UUID,
    organisation_id: uuid.UUID | None,
    limit: int = 100,
    offset: int = 0,
    **equal: Any,
) -> tuple[Sequence[R], int]:
    """The project's result rows of ``row_type``, newest first, and their total; ``organisation_id`` set (a
    supplier's view) keeps that organisation's only, each of ``equal`` that is not None keeps the rows
    whose column of that name has that value (``equipment_id``, ``kind``, ``subject_id`` …)."""
    column = partial(getattr, row_type)
    where = [column("project_id") == project_id]
    if organisation_id is not None:
        where.append(column("organisation_id") == organisation_id)
    where += [column(name) == value for name, value in equal.items() if value is not None]
    total = int(session.scalar(sa.select(sa.func.count()).select_from(row_type).where(*where)) or 0)
    items = session.scalars(
        sa.select(row_type)
        .where(*where)
        .order_by(column("created_at").desc(), column("id"))
        .limit(limit)
        .offset(offset)
    ).all()
    return items, total


def visible_row(
    session: Session, row_type: type[R], row_id: uuid.UUID, access: ProjectAccess | None
) -> R | None:
    """The result row ``row_id`` when ``access`` may see it (its project, and its organisation's for a
    supplier); None otherwise, and without access."""
    if access is None:
        return None
    row = session.get(row_type, row_id)
    project_id, organisation_id = getattr(row, "project_id", None), getattr(row, "organisation_id", None)
    if row is None or project_id != access.project.id or not access.can_see(organisation_id):
        return None
    return row


def visible_rows(
    param: str, row_type: type[R]
) -> Callable[[Session, uuid.UUID, ProjectAccess | None], R | None]:
    """``lookup(session, row_id, access)``: :func:`visible_row` of ``row_type``, registered as the visibility
    check of the path parameter ``{param}`` (:func:`dmhub.projects.access.visible_path_object`)."""

    def lookup(session: Session, row_id: uuid.UUID, access: ProjectAccess | None) -> R | None:
        return visible_row(session, row_type, row_id, access)

    return visible_path_object(param)(lookup)


M = TypeVar("M", bound=BaseModel)


def row_read(schema: type[M], row: ResultRow, **extra: Any) -> M:
    """The ``…Read`` body ``schema`` of a result row: every field of the schema from the row's attribute of
    that name, except those given in ``extra`` (what is not a column: the tables of its blob …)."""
    fields = {name: getattr(row, name) for name in schema.model_fields if name not in extra}
    return schema.model_validate({**fields, **extra})


P = TypeVar("P", bound=Page[Any])


def rows_page(
    session: Session,
    row_type: type[ResultRow],
    page_type: type[P],
    item_type: type[BaseModel],
    *,
    access: ProjectAccess,
    page: PageQuery,
    **equal: Any,
) -> P:
    """One page of the result rows of ``row_type`` the caller may see (:func:`list_rows` in its project and,
    for a supplier, its organisation), each as ``item_type``."""
    items, total = list_rows(
        session,
        row_type,
        project_id=access.project.id,
        organisation_id=access.organisation_scope,
        limit=page.limit,
        offset=page.offset,
        **equal,
    )
    return page_type.of([item_type.model_validate(r) for r in items], total=total, **page.model_dump())
