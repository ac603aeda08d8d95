"""Liveness and readiness probes."""

from __future__ import annotations

from fastapi import APIRouter
from pydantic import BaseModel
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


class Readiness(BaseModel):
    status: str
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
    responses={503: {"model": Readiness, "description": "a dependency is not reachable"}},
)
def readiness(settings: SettingsDep, db: DatabaseDep, blobs: BlobStoreDep) -> JSONResponse:
    """Database, blob store and job backend are reachable."""
    checks: list[ReadinessCheck] = []
    try:
        with db.engine.connect() as conn:
            conn.execute(text("SELECT 1"))
        checks.append(ReadinessCheck(name="database", ok=True, detail=db.engine.dialect.name))
    except Exception as exc:  # any driver error means not ready
        checks.append(ReadinessCheck(name="database", ok=False, detail=type(exc).__name__))
    try:
        blobs.check_writable()
        checks.append(ReadinessCheck(name="blob store", ok=True, detail="writable"))
    except OSError as exc:
        checks.append(ReadinessCheck(name="blob store", ok=False, detail=exc.strerror or type(exc).__name__))
    ok, detail = check_job_backend(settings)
    checks.append(ReadinessCheck(name="job backend", ok=ok, detail=detail))
    ready = all(c.ok for c in checks)
    body = Readiness(status="ready" if ready else "not ready", version=__version__, checks=checks)
    return JSONResponse(body.model_dump(), status_code=200 if ready else 503)
