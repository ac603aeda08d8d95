"""Requests and responses of the jobs API."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from dmhub.core.paging import PageLimit, PageOffset
from dmhub.jobs.models import JobStatus


class JobCreate(BaseModel):
    """Start a job. ``params`` are checked against the kind's parameter model before anything is
    created: a bad one answers 422 naming the field (``["body", "params", "overlap"]``)."""

    model_config = ConfigDict(extra="forbid")

    kind: str = Field(min_length=1, max_length=64, description="a job kind of GET …/job-kinds")
    params: dict[str, Any] = Field(default_factory=dict, description="the kind's parameters")


class InputRead(BaseModel):
    kind: str
    id: uuid.UUID
    sha256: str


class AttemptRead(BaseModel):
    attempt: int
    worker: str
    started_at: datetime
    ended_at: datetime | None = None
    outcome: str | None = Field(default=None, description="succeeded, failed, cancelled, lost, released")


class JobRead(BaseModel):
    id: uuid.UUID
    kind: str
    status: JobStatus
    params: dict[str, Any]
    inputs: list[InputRead]
    project_id: uuid.UUID
    equipment_id: uuid.UUID | None
    organisation_id: uuid.UUID | None
    progress: float = Field(ge=0, le=1, description="0 to 1")
    message: str = Field(description="what the job is doing (or did last)")
    cancel_requested: bool
    attempts: int = Field(description="attempts started so far (a lost worker's attempt counts)")
    max_attempts: int
    created_at: datetime
    started_at: datetime | None = Field(description="start of the latest attempt")
    finished_at: datetime | None
    heartbeat_at: datetime | None = Field(description="last sign of life of the worker running it")
    worker: str | None = Field(description="the worker holding the job while it runs")
    error: str | None = Field(description="why it failed (or was cancelled)")
    result: dict[str, Any] | None = Field(
        description="only when succeeded: {summary, blobs: [{name, sha256}], and the references the "
        "job's kind stored, e.g. analysis_id}"
    )
    history: list[AttemptRead]
    requested_by_id: uuid.UUID | None
    idempotency_key: str | None
    software_version: str


class JobPage(BaseModel):
    items: list[JobRead]
    total: int = Field(description="matching jobs in all pages")
    limit: int
    offset: int


class JobFilters(BaseModel):
    model_config = ConfigDict(extra="forbid")

    kind: str | None = Field(default=None, max_length=64)
    status: JobStatus | None = None
    equipment_id: uuid.UUID | None = Field(default=None, description="only the jobs on this equipment")
    limit: PageLimit = 50
    offset: PageOffset = 0


class JobKindRead(BaseModel):
    name: str
    description: str
    max_attempts: int
    params_schema: dict[str, Any] = Field(description="JSON Schema of the kind's params")


class JobEvent(BaseModel):
    """One Server-Sent Event of ``GET …/jobs/{job_id}/events`` (its ``data``)."""

    id: uuid.UUID
    status: JobStatus
    progress: float
    message: str
    attempts: int
    max_attempts: int
    cancel_requested: bool
    error: str | None
    result: dict[str, Any] | None


class JobLinks(BaseModel):
    job: str = Field(description="the full job (GET): parameters, inputs, history and the result summary")
    events: str = Field(description="progress as Server-Sent Events")
    result: dict[str, str] = Field(
        default_factory=dict,
        description="once succeeded: what the job stored, by reference (e.g. analysis_id → its URL path)",
    )


class JobStatusRead(BaseModel):
    """The slim state of a job to poll (``GET …/jobs/{job_id}/status``): progress and links, not the
    result summary. Send its ``ETag`` back in ``If-None-Match``: 304 while nothing changed."""

    id: uuid.UUID
    kind: str
    status: JobStatus
    progress: float = Field(ge=0, le=1)
    message: str
    attempts: int
    max_attempts: int
    cancel_requested: bool
    error: str | None
    links: JobLinks
