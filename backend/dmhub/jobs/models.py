"""The jobs table: one row per job, from request to result, and the lease of the worker running it."""

from __future__ import annotations

import uuid
from datetime import datetime
from enum import StrEnum
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class JobStatus(StrEnum):
    QUEUED = "queued"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELLED = "cancelled"

    @property
    def finished(self) -> bool:
        return self in FINISHED


FINISHED = frozenset({JobStatus.SUCCEEDED, JobStatus.FAILED, JobStatus.CANCELLED})
_STATUS_SQL = ", ".join(f"'{s.value}'" for s in JobStatus)


class Job(Base):
    """A job: what to run (kind, params, inputs), for whom (scope, requester), and how it went.

    ``status`` moves queued → running → succeeded | failed | cancelled (queued → cancelled directly; a
    running job whose lease expired goes back to queued until ``max_attempts`` is used up). ``result`` is
    set only together with ``succeeded``, in one transaction.
    """

    __tablename__ = "jobs"
    audit_type = "job"
    __table_args__ = (
        sa.UniqueConstraint("requested_by_id", "idempotency_key", name="uq_jobs_requester_idempotency_key"),
        sa.CheckConstraint(f"status IN ({_STATUS_SQL})", name="status"),
        sa.CheckConstraint("progress >= 0 AND progress <= 1", name="progress"),
        sa.Index("ix_jobs_status_created_at", "status", "created_at"),
        sa.Index("ix_jobs_project_id_created_at", "project_id", "created_at"),
    )

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    kind: Mapped[str] = mapped_column(sa.String(64))
    params: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    inputs: Mapped[list[dict[str, Any]]] = mapped_column(sa.JSON)  # [{kind, id, sha256}]
    # scope: who may see the job and its result
    project_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("projects.id", ondelete="CASCADE"))
    equipment_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("equipment.id", ondelete="CASCADE"), nullable=True, index=True
    )
    organisation_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("organisations.id"), nullable=True, index=True
    )
    status: Mapped[str] = mapped_column(sa.String(16), default=JobStatus.QUEUED.value)
    progress: Mapped[float] = mapped_column(sa.Float, default=0.0)
    progress_message: Mapped[str] = mapped_column(sa.String(500), default="")
    cancel_requested: Mapped[bool] = mapped_column(sa.Boolean, default=False)
    attempts: Mapped[int] = mapped_column(sa.Integer, default=0)
    max_attempts: Mapped[int] = mapped_column(sa.Integer)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    enqueued_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)  # last sent to a runner
    started_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)  # latest attempt
    finished_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
    heartbeat_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
    lease_owner: Mapped[str | None] = mapped_column(sa.String(200), nullable=True)
    lease_expires_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
    error: Mapped[str | None] = mapped_column(sa.Text, nullable=True)
    result: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON, nullable=True)
    # one entry per attempt: {attempt, worker, started_at, ended_at, outcome}
    history: Mapped[list[dict[str, Any]]] = mapped_column(sa.JSON)
    requested_by_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    idempotency_key: Mapped[str | None] = mapped_column(sa.String(200), nullable=True)
    request_sha256: Mapped[str] = mapped_column(sa.String(64))  # of kind + project + validated params
    software_version: Mapped[str] = mapped_column(sa.String(64))  # of the latest worker to run it
