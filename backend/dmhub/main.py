"""Application factory: settings, database, blob store, routers, error envelope and the built frontend."""

from __future__ import annotations

import asyncio
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from pathlib import Path

from fastapi import APIRouter, FastAPI, Request
from fastapi.middleware.cors import CORSMiddleware
from fastapi.routing import APIRoute
from starlette.middleware.gzip import GZipMiddleware
from starlette.responses import FileResponse, Response
from starlette.routing import Match, Route
from starlette.types import Scope

from dmhub import __version__
from dmhub.analyses.router import router as analyses_router
from dmhub.audit.router import build_routers as audit_routers
from dmhub.auth.permissions import SiteAdmin
from dmhub.auth.roles import Permission
from dmhub.auth.router import auth_router, tokens_router, users_router
from dmhub.budget.figures import router as budget_figures_router
from dmhub.budget.router import router as budget_router
from dmhub.compliance.router import router as compliance_router
from dmhub.core.api_docs import install_api_docs
from dmhub.core.cache import ByteLRU
from dmhub.core.config import Settings, get_settings
from dmhub.core.db import Database
from dmhub.core.errors import RequestContextMiddleware, install_error_handlers, problem_response
from dmhub.core.http_cache import (
    GZIP_LEVEL,
    UNCOMPRESSED_TYPES,
    ConditionalGetMiddleware,
    ImmutableStaticFiles,
)
from dmhub.core.openapi import install_problem_openapi
from dmhub.core.query import REFUSE_UNKNOWN_QUERY
from dmhub.core.security_headers import SecurityHeadersMiddleware
from dmhub.core.storage import BlobStore
from dmhub.disturbance_models.router import router as models_router
from dmhub.disturbance_models.schema_router import router as schemas_router
from dmhub.dynamics.router import router as dynamics_router
from dmhub.equipment.router import router as equipment_router
from dmhub.health.router import router as health_router
from dmhub.jobs.router import router as jobs_router
from dmhub.jobs.runner import make_runner
from dmhub.measurements.router import router as measurements_router
from dmhub.measurements.staging import reconcile_staging, staging_sweeper
from dmhub.model_documents.router import router as documents_router
from dmhub.projects.access import require
from dmhub.projects.me import me_router
from dmhub.projects.router import routers as projects_routers
from dmhub.requirements.router import router as requirements_router
from dmhub.reviews.router import router as reviews_router

log = logging.getLogger("dmhub")

API_PREFIX = "/api/v1"

DESCRIPTION = """
Disturbance Model Hub: suppliers upload micro-vibration test data of spacecraft devices and turn it into
disturbance models; system engineers review them and check results against requirement envelopes;
analysis pipelines fetch approved models. Every error is `application/problem+json` (RFC 9457).
"""


TAGS: list[dict[str, str]] = [
    {"name": "auth", "description": "Sign in and out with a browser session (cookie + CSRF token)."},
    {"name": "me", "description": "The signed-in user: profile, password, memberships."},
    {"name": "tokens", "description": "Personal API tokens for pipelines (`Authorization: Bearer …`)."},
    {"name": "users", "description": "User accounts (site administrators)."},
    {"name": "organisations", "description": "Suppliers and the customer: who owns equipment and data."},
    {"name": "projects", "description": "Projects: the unit of access; every other object belongs to one."},
    {"name": "memberships", "description": "Who is in a project, and with which role."},
    {"name": "audit", "description": "The audit log: who changed what, when, from where."},
    {
        "name": "equipment",
        "description": "Devices under test (wheels, gyros, cryocoolers, drives) and their properties.",
    },
    {
        "name": "measurements",
        "description": "Test campaigns, runs, resumable uploads, recordings (converted to SI), jig corrections.",
    },
    {
        "name": "jobs",
        "description": "Long computations: start one (`JobCreate`, one schema per kind), follow its progress, cancel.",
    },
    {
        "name": "analyses",
        "description": "Analysis results (spectrum, waterfall, lines …), their data and figures; processing defaults.",
    },
    {
        "name": "dynamics",
        "description": "Device dynamics: wheel fits, isolators, cryocoolers, gyros, coupled response.",
    },
    {
        "name": "models",
        "description": "Disturbance models and their immutable versions: evaluation, exports, variation.",
    },
    {
        "name": "documents",
        "description": "The model document of a version: sections, attachments, HTML and PDF.",
    },
    {
        "name": "requirements",
        "description": "Requirement sets: the envelopes a model or a result must stay under.",
    },
    {
        "name": "compliance",
        "description": "Compliance of a result or a model version against a requirement set.",
    },
    {
        "name": "budget",
        "description": "System disturbance budget: spacecraft configuration, transfer functions, budget results.",
    },
    {
        "name": "reviews",
        "description": "Review workflow of model versions: transitions, comments, inbox, approved models.",
    },
    {
        "name": "schemas",
        "description": "Published JSON Schemas of the export documents (public, no sign-in).",
    },
    {"name": "health", "description": "Liveness and readiness probes (outside the API prefix)."},
]


def operation_id(route: APIRoute) -> str:
    """Readable operation ids for the generated client: ``<tag>_<function name>``."""
    tag = str(route.tags[0]).replace("-", "_").replace(" ", "_") if route.tags else "api"
    return route.name if route.name.startswith(f"{tag}_") else f"{tag}_{route.name}"


def api_routers() -> list[APIRouter]:
    """The routers mounted under /api/v1; each domain package adds its own here."""
    return [
        auth_router,
        me_router,
        tokens_router,
        users_router,
        *projects_routers,
        *audit_routers(project_reader=require(Permission.AUDIT_READ), site_admin=SiteAdmin()),
        equipment_router,
        measurements_router,
        jobs_router,
        analyses_router,
        dynamics_router,
        models_router,
        schemas_router,
        documents_router,
        requirements_router,
        compliance_router,
        budget_router,
        budget_figures_router,
        reviews_router,
    ]


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or get_settings()
    db = Database(settings.database_url)
    blobs = BlobStore(settings.blob_path)
    jobs = make_runner(settings, db, blobs)

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        # staged uploads first (older versions staged them in the temporary folder that is swept next)
        staging_args = {
            "db": db,
            "blobs": blobs,
            "expiry_hours": settings.upload_expiry_hours,
            "stale_seconds": settings.upload_stale_seconds,
        }
        staging = reconcile_staging(**staging_args)  # type: ignore[arg-type]
        if staging.any():
            log.info("staged uploads cross-checked against their rows", extra=vars(staging))
        swept = blobs.sweep_temporary()
        if swept:
            log.info("removed temporary blob files left by an earlier crash", extra={"count": swept})
        sweeper = asyncio.get_running_loop().create_task(staging_sweeper(**staging_args))  # type: ignore[arg-type]
        jobs.start()
        listener = None
        if settings.job_backend == "celery" and not settings.is_sqlite:
            from dmhub.jobs.signals import PgListener

            listener = PgListener(settings.database_url)  # workers' NOTIFYs → this process's event streams
            listener.start()
        try:
            yield
        finally:
            sweeper.cancel()
            if listener is not None:
                listener.stop()
            jobs.stop()
            db.dispose()

    app = FastAPI(
        title="Disturbance Model Hub API",
        version=__version__,
        description=DESCRIPTION,
        openapi_url=f"{API_PREFIX}/openapi.json",
        docs_url=None,  # served from local files by install_api_docs
        redoc_url=None,
        generate_unique_id_function=operation_id,
        lifespan=lifespan,
    )
    app.state.settings = settings
    app.state.db = db
    app.state.blobs = blobs
    app.state.jobs = jobs
    app.state.figure_cache = ByteLRU(settings.figure_cache_bytes)

    install_error_handlers(app)
    from dmhub.disturbance_models.schemas import document_representation_kinds
    from dmhub.jobs.schemas import document_job_create

    install_problem_openapi(
        app,
        api_prefix=API_PREFIX,
        transforms=[document_job_create, document_representation_kinds],
        tags=TAGS,
    )
    if settings.allowed_origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=settings.allowed_origins,
            allow_credentials=True,
            allow_methods=["*"],
            allow_headers=["*"],
        )
    app.add_middleware(RequestContextMiddleware)
    # 304 for a GET whose If-None-Match names the route's ETag, then gzip for a client that takes it
    # (never text/event-stream, never a body that is already encoded: the cached figures and assets)
    app.add_middleware(ConditionalGetMiddleware)
    app.add_middleware(
        GZipMiddleware,
        minimum_size=1024,
        compresslevel=GZIP_LEVEL,
        exclude_content_types=UNCOMPRESSED_TYPES,
    )
    # outermost: every response gets the headers, the last-resort 500 of RequestContextMiddleware too
    app.add_middleware(SecurityHeadersMiddleware, hsts=settings.environment == "production")

    app.include_router(health_router)
    install_api_docs(app, openapi_url=f"{API_PREFIX}/openapi.json")
    for router in api_routers():
        app.include_router(router, prefix=API_PREFIX, dependencies=[REFUSE_UNKNOWN_QUERY])

    mount_frontend(app, settings.frontend_dist, asset_cache=ByteLRU(settings.asset_cache_bytes))
    return app


def mount_frontend(app: FastAPI, dist: Path, *, asset_cache: ByteLRU | None = None) -> None:
    """Serve the built single-page app at ``/`` for every GET the API does not own.

    The fallback is a route that never matches an API path (``/api``, ``/api/...``, the health probes,
    ``/assets/...``): such a path is routed by the API alone, so a known path with a method it lacks is a
    405 listing the path's methods and an unknown one a 404 problem, whatever the method.

    ``/assets`` holds Vite's content-hashed files: cached by browsers for a year (``immutable``);
    ``index.html``, which names them, is ``no-cache`` (revalidated every time).
    """
    index = dist / "index.html"
    if (dist / "assets").is_dir():
        assets = ImmutableStaticFiles(directory=dist / "assets", cache=asset_cache or ByteLRU(16 * 1024**2))
        app.mount("/assets", assets, name="assets")

    def frontend_page(request: Request) -> Response:
        path = str(request.path_params["path"])
        candidate = (dist / path).resolve()
        if path and candidate.is_file() and dist.resolve() in candidate.parents:
            return FileResponse(candidate)
        if not index.is_file():
            return problem_response(
                404, "the web interface is not built; run `make run` (or `npm run build` in frontend/)"
            )
        return FileResponse(index, headers={"Cache-Control": "no-cache"})

    app.router.routes.append(
        FrontendRoute(
            "/{path:path}",
            frontend_page,
            methods=["GET", "HEAD"],
            name="frontend_page",
            include_in_schema=False,
        )
    )


def is_api_path(path: str) -> bool:
    """True for a path (without its leading slash) that belongs to the API, never to the web interface."""
    return path in ("api", "healthz", "readyz", "assets") or path.startswith(("api/", "assets/"))


class FrontendRoute(Route):
    """The web interface's catch-all GET: matches nothing :func:`is_api_path` claims."""

    def matches(self, scope: Scope) -> tuple[Match, Scope]:
        match, child = super().matches(scope)
        if match is not Match.NONE and is_api_path(str(child.get("path_params", {}).get("path", ""))):
            return Match.NONE, {}
        return match, child
