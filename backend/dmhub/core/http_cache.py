"""HTTP caching of immutable representations: strong ETags, ``If-None-Match`` → 304, cached gzip bodies.

* :class:`ConditionalGetMiddleware` answers 304 to a GET/HEAD whose ``If-None-Match`` names the ETag of the
  200 the route produced (exports, result downloads, result reads: every route that sets an ETag gets
  revalidation without code of its own). The body the route produced is dropped unsent.
* :func:`cached_json` is the fast path of the figure routes: the key (result hash, parameters,
  language, software version) is known before anything is read, so a matching ``If-None-Match`` is a
  304 without touching the blob, and a cache hit sends the stored JSON bytes (gzip-compressed once,
  when a client first asks for gzip) without rebuilding or re-serialising the figure.
* :class:`ImmutableStaticFiles` serves the hashed build files under ``/assets`` with
  ``Cache-Control: public, max-age=31536000, immutable`` (their names change with their content) and
  their gzip form compressed once and kept in a bounded cache (the plotly chunk is 4.8 MB; gzip level 9
  of it took 3.4 s of CPU on the loaded development machine, which the middleware would otherwise spend
  on every download).

Compression of everything else (JSON, HTML) is Starlette's ``GZipMiddleware``, which leaves
``text/event-stream`` alone and passes a body that already has a ``Content-Encoding`` through.
"""

from __future__ import annotations

import gzip
import hashlib
import json
import os
from collections.abc import Callable
from typing import Any

import anyio.to_thread
from starlette.datastructures import Headers, MutableHeaders
from starlette.middleware.gzip import DEFAULT_EXCLUDED_CONTENT_TYPES
from starlette.requests import Request
from starlette.responses import FileResponse, Response
from starlette.staticfiles import StaticFiles
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from dmhub.core.cache import ByteLRU, CachedBody

IMMUTABLE = "public, max-age=31536000, immutable"
#: A representation that never changes but is access-controlled: the browser keeps it and asks again
#: every time (a cheap 304), so a revoked permission takes effect at once.
REVALIDATE = "private, no-cache"
GZIP_LEVEL = 6  # ≈ the size of level 9 at a third of its CPU on figure JSON
COMPRESSIBLE_SUFFIXES = (".js", ".mjs", ".css", ".svg", ".json", ".map", ".html", ".txt", ".wasm")
#: Not compressed: event streams and already-compressed or binary bodies (the default list of Starlette),
#: and the binary downloads of this service — HDF5 and MAT files of float arrays gain little from gzip
#: and can be hundreds of MB (a recording), PDFs are compressed inside.
UNCOMPRESSED_TYPES = (
    *DEFAULT_EXCLUDED_CONTENT_TYPES,
    "application/x-hdf5",
    "application/x-matlab-data",
    "application/octet-stream",
    "application/pdf",
)


def strong_etag(*parts: str) -> str:
    """A strong ETag naming one representation by the SHA-256 of its parts (any text is safe)."""
    digest = hashlib.sha256("\x1f".join(parts).encode("utf-8", "surrogatepass")).hexdigest()
    return f'"{digest[:40]}"'


def gzip_etag(etag: str) -> str:
    """The ETag of the gzip form of the representation ``etag`` names (a strong ETag names one byte
    sequence, so the two encodings get two tags)."""
    return f'{etag[:-1]}-gz"'


def etag_matches(if_none_match: str | None, etag: str) -> bool:
    """``If-None-Match`` against one ETag, by the weak comparison RFC 9110 §13.1.2 prescribes."""
    if not if_none_match:
        return False
    if if_none_match.strip() == "*":
        return True
    bare = etag.removeprefix("W/")
    return any(tag.strip().removeprefix("W/") == bare for tag in if_none_match.split(","))


def accepts_gzip(headers: Headers) -> bool:
    """True when ``Accept-Encoding`` lists gzip without ``q=0``."""
    for part in headers.get("accept-encoding", "").split(","):
        name, _, params = part.strip().partition(";")
        if name.strip().lower() in ("gzip", "*"):
            q = params.strip().removeprefix("q=").strip() if params.strip().startswith("q=") else "1"
            try:
                return float(q) > 0
            except ValueError:
                return True
    return False


def not_modified(etag: str, cache_control: str, vary: str = "Accept-Encoding") -> Response:
    return Response(status_code=304, headers={"ETag": etag, "Cache-Control": cache_control, "Vary": vary})


def body_response(
    request: Request,
    body: CachedBody,
    *,
    etag: str,
    media_type: str,
    cache_control: str,
    vary: str = "Accept-Encoding",
) -> tuple[Response, CachedBody]:
    """The 200 of a cached body: its gzip form when the client takes gzip (compressed now if it was not
    yet, returned so the caller can keep it); the identity bytes otherwise."""
    headers = {"ETag": etag, "Cache-Control": cache_control, "Vary": vary}
    if accepts_gzip(request.headers) and len(body.raw) >= 1024:
        if body.gzip is None:
            body = CachedBody(body.raw, gzip.compress(body.raw, compresslevel=GZIP_LEVEL, mtime=0))
        headers["Content-Encoding"] = "gzip"
        headers["ETag"] = gzip_etag(etag)
        return Response(body.gzip, media_type=media_type, headers=headers), body
    return Response(body.raw, media_type=media_type, headers=headers), body


def json_bytes(value: Any) -> bytes:
    """Strict compact JSON (the figures are plain dicts without NaN: :func:`dmhub.figures.to_json_dict`)."""
    return json.dumps(value, ensure_ascii=False, allow_nan=False, separators=(",", ":")).encode("utf-8")


def cached_json(
    request: Request,
    cache: ByteLRU,
    key: str,
    build: Callable[[], Any],
    *,
    cache_control: str = REVALIDATE,
) -> Response:
    """``build()``'s JSON under a strong ETag of ``key``: 304 when the client has it, the cached bytes
    when the server has them, else built, serialised, kept and sent. ``key`` must name every input of
    the representation (it is immutable per key). A ``build`` that raises caches nothing."""
    tag = strong_etag(key)
    vary = "Accept-Encoding, Accept-Language"
    if_none_match = request.headers.get("if-none-match")
    for candidate in (tag, gzip_etag(tag)):
        if etag_matches(if_none_match, candidate):
            return not_modified(candidate, cache_control, vary)
    body = cache.get(key)
    fresh = body is None
    if body is None:
        body = CachedBody(json_bytes(build()))
    response, kept = body_response(
        request, body, etag=tag, media_type="application/json", cache_control=cache_control, vary=vary
    )
    if fresh or kept is not body:
        cache.put(key, kept)
    return response


class ConditionalGetMiddleware:
    """A 200 to a GET/HEAD with an ``ETag`` that the request's ``If-None-Match`` names becomes a 304
    (its body dropped). Pure ASGI, so streamed bodies and event streams pass through unbuffered."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] not in ("GET", "HEAD"):
            await self.app(scope, receive, send)
            return
        if_none_match = Headers(scope=scope).get("if-none-match")
        if not if_none_match:
            await self.app(scope, receive, send)
            return
        swallowing = False

        async def send_conditional(message: Message) -> None:
            nonlocal swallowing
            if message["type"] == "http.response.start":
                headers = MutableHeaders(scope=message)
                etag = headers.get("etag")
                if message["status"] == 200 and etag and etag_matches(if_none_match, etag):
                    swallowing = True
                    kept = [
                        (k, v)
                        for k, v in message.get("headers", [])
                        if k.lower() not in (b"content-length", b"content-type", b"content-encoding")
                    ]
                    await send({"type": "http.response.start", "status": 304, "headers": kept})
                    await send({"type": "http.response.body", "body": b"", "more_body": False})
                    return
            elif swallowing:
                return
            await send(message)

        await self.app(scope, receive, send_conditional)


class ImmutableStaticFiles(StaticFiles):
    """Hashed build files: cached for a year by browsers, gzip-compressed once here (see the module)."""

    def __init__(self, *, directory: os.PathLike[str] | str, cache: ByteLRU) -> None:
        super().__init__(directory=directory)
        self.gzip_cache = cache

    async def get_response(self, path: str, scope: Scope) -> Response:
        response = await super().get_response(path, scope)
        if (
            isinstance(response, FileResponse)
            and response.status_code == 200
            and str(response.path).endswith(COMPRESSIBLE_SUFFIXES)
            and accepts_gzip(Headers(scope=scope))
        ):
            response = await anyio.to_thread.run_sync(self._gzipped, response)
        response.headers["Cache-Control"] = IMMUTABLE
        response.headers["Vary"] = "Accept-Encoding"
        return response

    def _gzipped(self, file: FileResponse) -> Response:
        stat = os.stat(file.path)
        key = f"{file.path}\x1f{stat.st_size}\x1f{stat.st_mtime_ns}"
        body = self.gzip_cache.get(key)
        if body is None:
            with open(file.path, "rb") as fh:
                body = CachedBody(b"", gzip.compress(fh.read(), compresslevel=9, mtime=0))
            self.gzip_cache.put(key, body)
        assert body.gzip is not None
        headers = {k: v for k, v in file.headers.items() if k.lower() not in ("content-length",)}
        headers["Content-Encoding"] = "gzip"
        return Response(body.gzip, headers=headers, media_type=file.media_type)
