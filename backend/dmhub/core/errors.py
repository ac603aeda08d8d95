"""One error envelope for every error: ``application/problem+json`` (RFC 9457).

Every problem has ``type``, ``title``, ``status``, ``detail`` and the ``request_id``; validation problems
add ``errors``: a list of ``{loc, msg}``. An unhandled exception is logged with the request id and answered
with a 500 that leaks nothing.
"""

from __future__ import annotations

import logging
import time
import uuid
from collections.abc import Sequence
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.requests import ClientDisconnect
from starlette.responses import JSONResponse
from starlette.routing import Match
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from dmhub.core.logging import request_id_var

log = logging.getLogger("dmhub.http")

PROBLEM_JSON = "application/problem+json"
PROBLEM_BASE = "https://dmhub.dev/problems/"

_TITLES = {
    400: "Bad request",
    401: "Not signed in",
    403: "Forbidden",
    404: "Not found",
    405: "Method not allowed",
    409: "Conflict",
    413: "Payload too large",
    415: "Unsupported media type",
    422: "Invalid request",
    429: "Too many requests",
    500: "Internal server error",
    503: "Service unavailable",
}
_SLUGS = {
    400: "bad-request",
    401: "unauthenticated",
    403: "forbidden",
    404: "not-found",
    405: "method-not-allowed",
    409: "conflict",
    413: "too-large",
    415: "unsupported-media-type",
    422: "validation",
    429: "rate-limited",
    500: "internal",
    503: "unavailable",
}


class ProblemError(Exception):
    """Raise from services and dependencies to answer with a problem document."""

    def __init__(
        self,
        status: int,
        detail: str,
        *,
        title: str | None = None,
        slug: str | None = None,
        errors: Sequence[dict[str, Any]] | None = None,
        headers: dict[str, str] | None = None,
        extra: dict[str, Any] | None = None,
    ) -> None:
        super().__init__(detail)
        self.status = status
        self.detail = detail
        self.title = title or _TITLES.get(status, "Error")
        self.slug = slug or _SLUGS.get(status, "error")
        self.errors = list(errors) if errors is not None else None
        self.headers = headers
        self.extra = extra or {}


class NotFound(ProblemError):
    def __init__(self, what: str) -> None:
        super().__init__(404, f"{what} was not found")


class Conflict(ProblemError):
    def __init__(self, detail: str) -> None:
        super().__init__(409, detail)


def problem_response(
    status: int,
    detail: str,
    *,
    title: str | None = None,
    slug: str | None = None,
    errors: Sequence[dict[str, Any]] | None = None,
    headers: dict[str, str] | None = None,
    extra: dict[str, Any] | None = None,
) -> JSONResponse:
    body: dict[str, Any] = {
        "type": PROBLEM_BASE + (slug or _SLUGS.get(status, "error")),
        "title": title or _TITLES.get(status, "Error"),
        "status": status,
        "detail": detail,
    }
    if errors is not None:
        body["errors"] = list(errors)
    if extra:
        body.update(extra)
    rid = request_id_var.get()
    if rid:
        body["request_id"] = rid
    return JSONResponse(body, status_code=status, media_type=PROBLEM_JSON, headers=headers)


def _loc_item(part: Any) -> str | int:
    return part if isinstance(part, int) else str(part)


def validation_items(exc: RequestValidationError) -> list[dict[str, Any]]:
    items = []
    for err in exc.errors():
        msg = str(err.get("msg", "invalid value"))
        if msg.startswith("Value error, "):
            msg = msg[len("Value error, ") :]
        items.append({"loc": [_loc_item(p) for p in err.get("loc", ())], "msg": msg})
    return items


def install_error_handlers(app: FastAPI) -> None:
    @app.exception_handler(ProblemError)
    async def _problem(_request: Request, exc: ProblemError) -> JSONResponse:
        return problem_response(
            exc.status,
            exc.detail,
            title=exc.title,
            slug=exc.slug,
            errors=exc.errors,
            headers=exc.headers,
            extra=exc.extra,
        )

    @app.exception_handler(RequestValidationError)
    async def _validation(_request: Request, exc: RequestValidationError) -> JSONResponse:
        items = validation_items(exc)
        fields = ", ".join(".".join(str(p) for p in i["loc"]) for i in items)
        detail = (
            f"{len(items)} invalid field{'s' if len(items) != 1 else ''}: {fields}"
            if items
            else "invalid request"
        )
        return problem_response(422, detail, errors=items)

    @app.exception_handler(ClientDisconnect)
    async def _client_gone(request: Request, _exc: ClientDisconnect) -> JSONResponse:
        # nobody reads this answer; what matters is that it is not logged as a server error
        log.info(
            "the client closed the connection before its request body was complete",
            extra={"path": request.url.path},
        )
        return problem_response(400, "the connection closed before the request body was complete")

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        status = exc.status_code
        if status == 404 and exc.detail in (None, "Not Found"):
            detail = f"there is nothing at {request.url.path}"
        elif status == 400 and exc.detail == "There was an error parsing the body":
            # FastAPI's refusal of a body it cannot parse (JSON, form): the same validation problem as any
            # other invalid body, so that clients meet one status and one shape (and the OpenAPI's 422).
            msg = "the body cannot be parsed: send it in the documented content type"
            return problem_response(422, f"body: {msg}", errors=[{"loc": ["body"], "msg": msg}])
        elif status == 405:
            # The route that answered knows only its own methods; a path served by several routes
            # (GET and DELETE, say) allows the union of theirs (RFC 9110 section 15.5.6).
            allow = ", ".join(allowed_methods(request.app, request.scope)) or (exc.headers or {}).get(
                "Allow", ""
            )
            detail = (
                f"{request.method} is not allowed on {request.url.path}"
                if exc.detail in (None, "Method Not Allowed")
                else str(exc.detail)
            )
            return problem_response(status, detail, headers={**(exc.headers or {}), "Allow": allow})
        else:
            detail = str(exc.detail)
        return problem_response(status, detail, headers=getattr(exc, "headers", None))


def allowed_methods(app: Any, scope: Scope) -> list[str]:
    """The methods of every route whose path matches the request's (sorted; empty when none does),
    including the routes of included routers (which FastAPI >= 0.16x keeps nested in ``app.routes``)."""
    try:
        from fastapi.routing import iter_route_contexts
    except ImportError:  # older FastAPI: included routes are copied into app.routes
        routes: list[Any] = list(app.router.routes)
    else:
        routes = list(iter_route_contexts(app.router.routes))
    probe = {**scope, "method": "__probe__"}
    methods: set[str] = set()
    for route in routes:
        route_methods = getattr(route, "methods", None)
        if route_methods and route.matches(probe)[0] is Match.PARTIAL:
            methods.update(route_methods)
    return sorted(methods)


_VALID_RID = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.")


class RequestContextMiddleware:
    """Pure ASGI middleware: request id on every response and log line, access log, and a last-resort
    handler that turns an unhandled exception into a 500 problem without internals."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        incoming = dict(scope.get("headers") or []).get(b"x-request-id", b"").decode("latin-1")
        rid = incoming if 0 < len(incoming) <= 64 and set(incoming) <= _VALID_RID else uuid.uuid4().hex
        token = request_id_var.set(rid)
        started = time.perf_counter()
        status_holder = {"status": 500, "started": False}

        async def send_with_id(message: Message) -> None:
            if message["type"] == "http.response.start":
                status_holder["status"] = message["status"]
                status_holder["started"] = True
                headers = list(message.get("headers", []))
                headers.append((b"x-request-id", rid.encode("latin-1")))
                message = {**message, "headers": headers}
            await send(message)

        try:
            await self.app(scope, receive, send_with_id)
        except Exception:
            log.exception("unhandled error", extra={"path": scope.get("path"), "method": scope.get("method")})
            if not status_holder["started"]:
                response = problem_response(
                    500, f"an unexpected error occurred; quote request id {rid} when reporting it"
                )
                await response(scope, receive, send_with_id)
        finally:
            log.info(
                "request",
                extra={
                    "method": scope.get("method"),
                    "path": scope.get("path"),
                    "status": status_holder["status"],
                    "duration_ms": round((time.perf_counter() - started) * 1000, 2),
                },
            )
            request_id_var.reset(token)
