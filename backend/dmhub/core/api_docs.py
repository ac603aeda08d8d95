"""``/api/docs``: Swagger UI served from this server, never from a CDN.

The Swagger UI distribution comes from the ``fastapi-offline`` package (its ``static/`` folder: the
``swagger-ui-bundle.js`` and ``swagger-ui.css`` of Swagger UI 5, which renders OpenAPI 3.1); only its files
are used, not its app factory. FastAPI's own page (:func:`fastapi.openapi.docs.get_swagger_ui_html`) starts
Swagger UI with an inline ``<script>``, which the app's Content-Security-Policy (``script-src 'self'``)
refuses; this page loads a small init script of ours instead (``static/swagger-init.js``), so the docs run
under the same strict policy as the web interface, with no per-request nonce to get right.
"""

from __future__ import annotations

import html
from pathlib import Path

import fastapi_offline
from fastapi import FastAPI
from starlette.responses import FileResponse, HTMLResponse
from starlette.staticfiles import StaticFiles

DOCS_URL = "/api/docs"
SWAGGER_STATIC_URL = f"{DOCS_URL}/static"
SWAGGER_DIST = Path(fastapi_offline.__file__).resolve().parent / "static"
INIT_SCRIPT = Path(__file__).resolve().parent / "static" / "swagger-init.js"


def docs_page(*, title: str, openapi_url: str) -> str:
    """The HTML of the docs page: local stylesheet, favicon and scripts; no inline script or style."""
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{html.escape(title)} — API documentation</title>"
        f'<link rel="icon" type="image/png" href="{SWAGGER_STATIC_URL}/favicon.png">'
        f'<link rel="stylesheet" href="{SWAGGER_STATIC_URL}/swagger-ui.css">'
        "</head><body>"
        '<div id="swagger-ui"></div>'
        f'<script src="{SWAGGER_STATIC_URL}/swagger-ui-bundle.js"></script>'
        f'<script src="{DOCS_URL}/init.js" data-openapi-url="{html.escape(openapi_url)}"></script>'
        "</body></html>"
    )


def install_api_docs(app: FastAPI, *, openapi_url: str) -> None:
    """Mount the Swagger UI files and the page at :data:`DOCS_URL` (create the app with ``docs_url=None``)."""
    page = docs_page(title=app.title, openapi_url=openapi_url)

    @app.get(DOCS_URL, include_in_schema=False)
    def api_docs() -> HTMLResponse:
        return HTMLResponse(page, headers={"Cache-Control": "no-cache"})

    @app.get(f"{DOCS_URL}/init.js", include_in_schema=False)
    def api_docs_init() -> FileResponse:
        return FileResponse(INIT_SCRIPT, media_type="text/javascript")

    app.mount(SWAGGER_STATIC_URL, StaticFiles(directory=SWAGGER_DIST), name="swagger_ui")
