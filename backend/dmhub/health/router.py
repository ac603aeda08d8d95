"""Liveness and readiness probes.

``/readyz`` answers **503 "not ready"** only when this API process cannot serve requests (its database or
blob store is unreachable): a load balancer should then take it out of rotation. When the job backend is
impaired — the Celery broker unreachable, no live worker, dead embedded worker threads — it answers
**200 "degraded"** with the failing check named: the API still serves reads, uploads and reviews, and a
job started meanwhile is queued (202) and runs once capacity is back, so taking every API instance out
of rotation would turn a queue delay into an outage. Monitoring should alert on ``degraded``.
"""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Request
from pydantic import BaseModel, Field
from sqlalchemy import text
from starlette.responses import JSONResponse

from dmhub import __version__
from dmhub.core.deps import BlobStoreDep, DatabaseDep, SettingsDep
from dmhub.jobs.backend import check_job_backend

router = APIRouter(tags=["health"])


class Liveness(BaseModel):
    status: str
    version: str


class ReadinessCheck(BaseModel):
    name: str
    ok: bool
    detail: str
    required: bool = Field(
        description="a failing required check makes the instance not ready (503); any other makes it "
        "degraded (200)"
    )


class Readiness(BaseModel):
    status: Literal["ready", "degraded", "not ready"]
    version: str
    checks: list[ReadinessCheck]


@router.get("/healthz", response_model=Liveness, operation_id="health_liveness")
def liveness() -> Liveness:
    """The process is alive and serving requests."""
    return Liveness(status="ok", version=__version__)


@router.get(
    "/readyz",
    response_model=Readiness,
    operation_id="health_readiness",
    responses={503: {"model": Readiness, "description": "the database or the blob store is not reachable"}},
)
def readiness(settings: SettingsDep, db: DatabaseDep, blobs: BlobStoreDep, request: Request) -> JSONResponse:
    """Database and blob store reachable (else 503), job backend reachable and job workers alive (else
    200 with ``status: degraded``: reads are served, jobs wait in the queue)."""
    checks: list[ReadinessCheck] = []
    try:
        with db.engine.connect() as conn:
            conn.execute(text("SELECT 1"))
        checks.append(ReadinessCheck(name="database", ok=True, detail=db.engine.dialect.name, required=True))
    except Exception as exc:  # any driver error means not ready
        checks.append(ReadinessCheck(name="database", ok=False, detail=type(exc).__name__, required=True))
    try:
        blobs.check_writable()
        checks.append(ReadinessCheck(name="blob store", ok=True, detail="writable", required=True))
    except OSError as exc:
        checks.append(
            ReadinessCheck(
                name="blob store", ok=False, detail=exc.strerror or type(exc).__name__, required=True
            )
        )
    ok, detail = check_job_backend(settings)
    checks.append(ReadinessCheck(name="job backend", ok=ok, detail=detail, required=False))
    if ok or settings.job_backend == "embedded":
        capacity = request.app.state.jobs.health()
        checks.append(
            ReadinessCheck(name="job workers", ok=capacity.ok, detail=capacity.detail, required=False)
        )
    else:
        checks.append(
            ReadinessCheck(
                name="job workers", ok=False, detail="unknown: the broker is unreachable", required=False
            )
        )
    if not all(c.ok for c in checks if c.required):
        status, code = "not ready", 503
    elif not all(c.ok for c in checks):
        status, code = "degraded", 200
    else:
        status, code = "ready", 200
    body = Readiness(status=status, version=__version__, checks=checks)  # type: ignore[arg-type]
    return JSONResponse(body.model_dump(), status_code=code)
