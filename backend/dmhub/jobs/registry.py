"""The job kinds: what a job is (its parameters, how its inputs are resolved, the work it does).

This is the whole interface between the job framework (the rest of ``dmhub.jobs``) and the modules that
define analyses. An analysis module registers its kinds at import time::

    register(JobKind(name="spectrum", params_model=SpectrumParams, prepare=prepare_spectrum,
                     run=run_spectrum, description="PSD, narrowband RMS, amplitude and phase"))

and is listed in :data:`JOB_MODULES`, which both runners (the embedded one of ``dmhub serve`` and the
Celery worker of ``dmhub worker``) import at start-up, so the same ``run`` function runs by job id in
either.

``prepare`` runs in the request that starts the job, before the job exists: it resolves and
permission-checks the inputs and raises :class:`dmhub.core.errors.ProblemError` (404/422 naming the
field) for bad ones. ``run`` runs in a worker: a pure function of ``ctx.params`` and ``ctx.inputs``
that reports progress through ``ctx.progress`` and returns a :class:`JobOutcome`. Its result becomes
visible in one transaction with the job's ``succeeded`` status (the outcome's ``commit`` callback runs
inside it), so a failed, cancelled or interrupted job never exposes a partial result.
"""

from __future__ import annotations

import importlib
import logging
import threading
import uuid
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

import pydantic
from sqlalchemy.orm import Session

if TYPE_CHECKING:
    from dmhub.core.config import Settings
    from dmhub.core.db import Database
    from dmhub.core.storage import BlobStore
    from dmhub.projects.access import ProjectAccess

log = logging.getLogger("dmhub.jobs")

# Modules that register job kinds when imported; the analyses add theirs here.
JOB_MODULES: tuple[str, ...] = (
    "dmhub.analyses.kinds",
    "dmhub.compliance.kinds",
    "dmhub.dynamics.kinds",
    "dmhub.budget.kinds",
)


class JobCancelled(Exception):
    """Raised by ``ctx.progress()`` / ``ctx.check_cancelled()`` once a cancel was requested; let it
    propagate: the runner marks the job ``cancelled`` and discards whatever was computed."""


class JobFailed(Exception):
    """Raise with a reason a person can act on; the job ends ``failed`` with that reason."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


@dataclass(frozen=True)
class InputRef:
    """What a job reads, recorded for provenance."""

    kind: str  # "recording", "analysis", "frf", ...
    id: uuid.UUID
    sha256: str  # content hash of the blob it reads


@dataclass(frozen=True)
class JobScope:
    """Who may see the job and its results: suppliers see only their organisation's jobs."""

    project_id: uuid.UUID
    equipment_id: uuid.UUID | None
    organisation_id: uuid.UUID | None


class JobContext(Protocol):
    """What a running job gets. ``database`` is for short sessions only (``with ctx.database.session()``);
    the result rows belong in :attr:`JobOutcome.commit`."""

    job_id: uuid.UUID
    settings: Settings
    blobs: BlobStore
    database: Database
    params: dict[str, Any]  # the validated parameters, ``model_dump(mode="json")``
    inputs: tuple[InputRef, ...]

    def progress(self, fraction: float, message: str) -> None:
        """Report progress (0..1) and keep the job's lease; raises :class:`JobCancelled` when cancelled."""
        ...

    def check_cancelled(self) -> None:
        """Raise :class:`JobCancelled` when a cancel was requested (cheap: call it often)."""
        ...


@dataclass
class JobOutcome:
    """The result of a successful run.

    ``summary`` is small JSON stored on the job row. ``blobs`` are ``(name, sha256)`` of result blobs
    already written with ``ctx.blobs`` (content-addressed, invisible until referenced). ``commit``, when
    given, is called inside the same transaction that marks the job succeeded; it writes result rows
    (e.g. an Analysis row) and returns references merged into the job's result (``{"analysis_id": …}``).
    """

    summary: dict[str, Any]
    blobs: list[tuple[str, str]] = field(default_factory=list)
    commit: Callable[[Session], dict[str, Any]] | None = None


@dataclass(frozen=True)
class JobKind:
    """One kind of job. ``params_model`` is validated before the job exists (422 naming the field)."""

    name: str
    params_model: type[pydantic.BaseModel]
    prepare: Callable[
        [Session, ProjectAccess, pydantic.BaseModel, Settings], tuple[JobScope, tuple[InputRef, ...]]
    ]
    run: Callable[[JobContext], JobOutcome]
    description: str = ""
    max_attempts: int = 3

    def __post_init__(self) -> None:
        if not self.name or len(self.name) > 64 or self.name.strip() != self.name:
            raise ValueError(f"job kind name {self.name!r} must be 1 to 64 characters without spaces")
        if self.max_attempts < 1:
            raise ValueError(f"job kind {self.name!r}: max_attempts={self.max_attempts} must be at least 1")


_KINDS: dict[str, JobKind] = {}
_LOCK = threading.Lock()


def register(kind: JobKind) -> JobKind:
    """Add a kind (at import time of the module that defines it). Registering it again (a re-import) is
    harmless; a different kind under a taken name is an error."""
    with _LOCK:
        existing = _KINDS.get(kind.name)
        if existing is not None and _origin(existing) != _origin(kind):
            raise ValueError(f"job kind {kind.name!r} is already registered by {_origin(existing)}")
        _KINDS[kind.name] = kind
    return kind


def _origin(kind: JobKind) -> str:
    return f"{kind.run.__module__}.{kind.run.__qualname__}"


def get_kind(name: str) -> JobKind:
    """The kind called ``name``; ``KeyError`` when there is none (the API answers 422)."""
    return _KINDS[name]


def registered_kinds() -> dict[str, JobKind]:
    return dict(sorted(_KINDS.items()))


def load_job_modules(extra: Iterable[str] = ()) -> list[str]:
    """Import :data:`JOB_MODULES` and ``extra`` (``DMHUB_EXTRA_JOB_MODULES``) so their kinds register.

    A module that cannot be imported is a deployment error: it raises, so the server or worker does not
    start without kinds it is supposed to run."""
    loaded = []
    for name in (*JOB_MODULES, *extra):
        importlib.import_module(name)
        loaded.append(name)
    return loaded
