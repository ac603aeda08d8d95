"""Requests and responses of the jobs API."""

from __future__ import annotations

import uuid
from collections.abc import Mapping
from datetime import datetime
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, create_model

from dmhub.core.paging import Page, PageLimit, PageOffset
from dmhub.jobs.models import JobStatus
from dmhub.jobs.registry import JobKind, registered_kinds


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


class JobPage(Page[JobRead]):
    """A page of jobs."""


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


class JobKindPage(Page[JobKindRead]):
    """A page of job kinds."""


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


def _class_name(kind: str) -> str:
    return "".join(part.capitalize() for part in kind.replace("-", "_").split("_")) + "JobCreate"


def job_create_variants(kinds: Mapping[str, JobKind]) -> list[type[BaseModel]]:
    """One request model per registered kind: ``kind`` a literal, ``params`` the kind's own model."""
    variants: list[type[BaseModel]] = []
    for name, kind in kinds.items():
        required = any(f.is_required() for f in kind.params_model.model_fields.values())
        params_field = (
            Field(description=kind.description or f"the parameters of a {name} job")
            if required
            else Field(
                default_factory=kind.params_model,
                description=kind.description or f"the parameters of a {name} job",
            )
        )
        variants.append(
            create_model(
                _class_name(name),
                __config__=ConfigDict(extra="forbid", title=_class_name(name)),
                __doc__=f"Start a {name!r} job. {kind.description}".strip(),
                kind=(Literal[name], Field(description="the job kind")),  # type: ignore[valid-type]
                params=(kind.params_model, params_field),
            )
        )
    return variants


def document_job_create(document: dict[str, Any], kinds: Mapping[str, JobKind] | None = None) -> None:
    """Replace the ``JobCreate`` schema of the OpenAPI ``document`` by a union discriminated on ``kind``,
    one member per registered kind, each with its parameter model (defaults and bounds included).

    The request is still parsed as :class:`JobCreate` and ``params`` checked against the kind's model by
    the service, so that an error's ``loc`` stays ``["body", "params", <field>]`` (a pydantic union would
    put the kind's tag into it); the document says what that check accepts."""
    variants = job_create_variants(registered_kinds() if kinds is None else kinds)
    schemas = document.setdefault("components", {}).setdefault("schemas", {})
    if not variants or "JobCreate" not in schemas:
        return
    union = TypeAdapter(Annotated[Union[tuple(variants)], Field(discriminator="kind")])  # type: ignore[valid-type]  # noqa: UP007
    schema = union.json_schema(ref_template="#/components/schemas/{model}")
    for name, definition in schema.pop("$defs", {}).items():
        schemas.setdefault(name, definition)
    schema["title"] = "JobCreate"
    schema["description"] = (JobCreate.__doc__ or "").strip()
    schemas["JobCreate"] = schema
