"""Job kinds used by the job framework's own tests (the real analyses live in ``dmhub.analyses``).

Imported by the tests, the permission matrix, and — through ``DMHUB_EXTRA_JOB_MODULES=tests.jobs.kinds``
— by the ``dmhub worker`` / ``dmhub serve`` processes the tests start, so every runner knows them.

- ``test.count``: counts ``steps`` steps of ``step_s`` seconds, reporting progress; can be asked to fail
  (``fail_at``, a JobFailed with a reason) or to raise an unexpected error (``crash_at``).
- ``test.spectra``: a CPU-bound job (Welch PSDs of seeded noise plus a sine per channel) that writes a
  result blob and a result row; ``pause_s`` stretches it so a test can kill its worker in the middle.

Both write their "result row" — an audit event ``job.result_stored`` naming the job — through
``JobOutcome.commit``, so a test can check that nothing of a failed, cancelled or interrupted attempt
is ever stored.
"""

from __future__ import annotations

import io
import time
import uuid
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub.audit import service as audit
from dmhub.audit.models import AuditEvent
from dmhub.audit.service import ObjectRef
from dmhub.core.config import Settings
from dmhub.core.errors import ProblemError
from dmhub.equipment.dependencies import visible_equipment
from dmhub.jobs.models import Job
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobKind, JobOutcome, JobScope, register
from dmhub.projects.access import ProjectAccess
from dmhub.science.spectra import psd_welch

RESULT_ACTION = "job.result_stored"


class CountParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    steps: int = Field(default=5, ge=1, le=10_000)
    step_s: float = Field(default=0.0, ge=0, le=5)
    overlap: float = Field(default=0.5, ge=0, lt=1, description="unused; here to test a 422 on a bound")
    fail_at: int | None = Field(default=None, ge=0)
    crash_at: int | None = Field(default=None, ge=0)
    commit_fails: bool = Field(default=False, description="the result row is written, then storing fails")
    equipment_id: uuid.UUID | None = None


class SpectraParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    n_channels: int = Field(default=4, ge=1, le=64)
    n_samples: int = Field(default=100_000, ge=1024, le=20_000_000)
    fs_hz: float = Field(default=2000.0, gt=0)
    segment_samples: int = Field(default=4096, ge=16)
    seed: int = 0
    pause_s: float = Field(default=0.0, ge=0, le=10, description="extra seconds per channel (tests only)")
    equipment_id: uuid.UUID | None = None


def _scope(session: Session, access: ProjectAccess, equipment_id: uuid.UUID | None) -> JobScope:
    if equipment_id is None:
        return JobScope(
            project_id=access.project.id, equipment_id=None, organisation_id=access.organisation_scope
        )
    equipment = visible_equipment(session, equipment_id, access)
    if equipment is None:
        raise ProblemError(
            422,
            f"there is no equipment {equipment_id} in this project that you can see",
            errors=[{"loc": ["body", "params", "equipment_id"], "msg": "no such equipment in this project"}],
        )
    return JobScope(
        project_id=equipment.project_id, equipment_id=equipment.id, organisation_id=equipment.organisation_id
    )


def prepare_count(
    session: Session, access: ProjectAccess, params: BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    assert isinstance(params, CountParams)
    return _scope(session, access, params.equipment_id), ()


def prepare_spectra(
    session: Session, access: ProjectAccess, params: BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    assert isinstance(params, SpectraParams)
    if params.segment_samples > params.n_samples:
        raise ProblemError(
            422,
            f"segment_samples={params.segment_samples} is longer than the record ({params.n_samples} samples)",
            errors=[{"loc": ["body", "params", "segment_samples"], "msg": "longer than the record"}],
        )
    return _scope(session, access, params.equipment_id), ()


def store_result_row(job_id: uuid.UUID, *, fail: bool = False) -> Any:
    """The ``commit`` of both kinds: one audit event per stored result, returned as a reference."""

    def commit(session: Session) -> dict[str, Any]:
        job = session.get(Job, job_id)
        assert job is not None
        event = audit.record(
            session, None, RESULT_ACTION, ObjectRef("job", str(job_id)), project_id=job.project_id
        )
        session.flush()
        if fail:
            raise RuntimeError("the result table refused the row")
        return {"result_event_id": str(event.id)}

    return commit


def result_rows(session: Session, job_id: uuid.UUID) -> list[AuditEvent]:
    return list(
        session.scalars(
            select(AuditEvent).where(AuditEvent.action == RESULT_ACTION, AuditEvent.object_id == str(job_id))
        )
    )


def run_count(ctx: JobContext) -> JobOutcome:
    p = CountParams.model_validate(ctx.params)
    for i in range(p.steps):
        if p.fail_at == i:
            raise JobFailed(f"asked to fail at step {i}: change fail_at to let it finish")
        if p.crash_at == i:
            raise RuntimeError(f"boom at step {i}")
        if p.step_s:
            time.sleep(p.step_s)
        ctx.progress((i + 1) / p.steps, f"step {i + 1} of {p.steps}")
    return JobOutcome(summary={"count": p.steps}, commit=store_result_row(ctx.job_id, fail=p.commit_fails))


def spectra_data(p: SpectraParams) -> np.ndarray:
    rng = np.random.default_rng(p.seed)
    t = np.arange(p.n_samples) / p.fs_hz
    tones = (50.0 + 25.0 * np.arange(p.n_channels))[:, None]
    return rng.standard_normal((p.n_channels, p.n_samples)) + 2.0 * np.sin(2 * np.pi * tones * t)


def run_spectra(ctx: JobContext) -> JobOutcome:
    p = SpectraParams.model_validate(ctx.params)
    x = spectra_data(p)
    psds = []
    for c in range(p.n_channels):
        end = time.monotonic() + p.pause_s
        while time.monotonic() < end:
            ctx.check_cancelled()
            time.sleep(min(0.05, max(0.0, end - time.monotonic())))
        psds.append(psd_welch(x[c], p.fs_hz, segment_samples=p.segment_samples).psd)
        ctx.progress((c + 1) / p.n_channels, f"channel {c + 1} of {p.n_channels}")
    psd = np.stack(psds)
    freq = np.fft.rfftfreq(p.segment_samples, 1 / p.fs_hz)
    buffer = io.BytesIO()
    np.save(buffer, psd, allow_pickle=False)
    blob = ctx.blobs.write_bytes(buffer.getvalue())
    summary = {
        "peak_hz": [float(freq[int(np.argmax(row))]) for row in psd],
        "mean_psd": psd.mean(axis=1),  # numpy: the framework turns it into JSON
    }
    return JobOutcome(summary=summary, blobs=[("psd.npy", blob.sha256)], commit=store_result_row(ctx.job_id))


COUNT = register(
    JobKind(
        name="test.count",
        params_model=CountParams,
        prepare=prepare_count,
        run=run_count,
        description="counts",
    )
)
SPECTRA = register(
    JobKind(
        name="test.spectra",
        params_model=SpectraParams,
        prepare=prepare_spectra,
        run=run_spectra,
        description="Welch PSDs of seeded noise",
        max_attempts=3,
    )
)
