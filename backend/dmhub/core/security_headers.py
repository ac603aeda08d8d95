"""The security headers of every response, from one middleware (ARCHITECTURE §11).

Every response gets ``X-Content-Type-Options: nosniff``, ``X-Frame-Options: DENY``, ``Referrer-Policy:
no-referrer``, ``Cross-Origin-Opener-Policy: same-origin``, ``Cross-Origin-Resource-Policy:
same-origin``, a ``Permissions-Policy`` that turns off the device features the app never uses and, when
``DMHUB_ENVIRONMENT=production``, ``Strict-Transport-Security``. Its Content-Security-Policy depends on
what it is:

* an HTML page of the app (the web interface, ``/api/docs``): :data:`APP_CSP` — scripts, styles, fonts
  and connections from this origin only, images also from ``data:``/``blob:`` (plotly's PNG/SVG export),
  no plugins, no ``<base>``, never framed, forms post only here;
* anything else (JSON, problem+json, CSV, HDF5, scripts, stylesheets): :data:`RESOURCE_CSP` — nothing may
  load at all; should a browser ever render such a body as a page, it can do nothing;
* a response that brings its own policy keeps it. Routes take theirs from this module:
  :func:`sandboxed_document_csp` (the standalone description document: an opaque origin running only
  its own hashed inline scripts) and :data:`ATTACHMENT_CSP` (an attachment shown inline).

The directives are explained in ``docs/security.md``. Written as a pure ASGI middleware (not
``BaseHTTPMiddleware``) so streamed downloads and server-sent events pass through unbuffered; it is the
outermost layer, so the 500 of :class:`~dmhub.core.errors.RequestContextMiddleware` carries the headers
too.
"""

from __future__ import annotations

import base64
import hashlib
from collections.abc import Iterable

from starlette.datastructures import MutableHeaders
from starlette.types import ASGIApp, Message, Receive, Scope, Send

# What plotly.js needs, measured in Chromium (tests/e2e/test_security_ui.py fails on any CSP violation):
# * it creates empty <style id="plotly.js-style-…"> elements and fills them through the CSSOM
#   (``sheet.insertRule``, which CSP does not govern): style-src-elem allows exactly an empty inline style
#   element by the hash of the empty string, so no <style> with content can ever apply;
# * it sets ``style`` attributes through d3 (``setAttribute("style", …)``): style-src-attr 'unsafe-inline'.
#   A style attribute has no selectors and its url()s still obey img-src / font-src, so it cannot read or
#   send anything.
# * on load it adds one <style> with content, maplibre's stylesheet (constant text inside plotly.min.js):
#   allowed by its hash, which tests/core/test_security_headers.py recomputes from the bundled plotly.js,
#   so an upgrade that changes it fails there, naming the new hash.
# Browsers without CSP 3's -elem / -attr directives fall back to style-src 'self' (plotly unstyled, safe).
EMPTY_INLINE_STYLE_HASH = "'sha256-47DEQpj8HBSa+/TImW+5JCeuQeRkm5NMpJWZG3hSuFU='"
PLOTLY_MAPLIBRE_STYLE_HASH = "'sha256-2GF9hCGTDj/GGFNlQA54jDdMGl2fvoeZmZjAvBSiAtM='"

APP_CSP = "; ".join(
    [
        "default-src 'self'",
        "script-src 'self'",
        "style-src 'self'",
        f"style-src-elem 'self' {EMPTY_INLINE_STYLE_HASH} {PLOTLY_MAPLIBRE_STYLE_HASH}",
        "style-src-attr 'unsafe-inline'",
        "img-src 'self' data: blob:",
        "font-src 'self'",
        "connect-src 'self'",
        "object-src 'none'",
        "base-uri 'none'",
        "frame-ancestors 'none'",
        "form-action 'self'",
    ]
)

RESOURCE_CSP = "default-src 'none'; frame-ancestors 'none'; base-uri 'none'; form-action 'none'"

# An attachment shown inline (PDF, PNG, JPEG or plain text, by its sniffed type): nothing it contains may
# run or load anything but its own images and styles. No `sandbox`: Chromium will not start its PDF viewer
# in a sandboxed document.
ATTACHMENT_CSP = "default-src 'none'; img-src 'self'; style-src 'unsafe-inline'; frame-ancestors 'none'"

PERMISSIONS_POLICY = ", ".join(
    f"{feature}=()"
    for feature in (
        "accelerometer",
        "camera",
        "geolocation",
        "gyroscope",
        "magnetometer",
        "microphone",
        "payment",
        "usb",
    )
)

HSTS = "max-age=31536000; includeSubDomains"

COMMON_HEADERS: dict[str, str] = {
    "X-Content-Type-Options": "nosniff",
    "X-Frame-Options": "DENY",
    "Referrer-Policy": "no-referrer",
    "Cross-Origin-Opener-Policy": "same-origin",
    "Cross-Origin-Resource-Policy": "same-origin",
    "Permissions-Policy": PERMISSIONS_POLICY,
}


def script_hash(source: str) -> str:
    """The CSP source expression (``'sha256-…'``) that allows exactly this inline script's text."""
    digest = hashlib.sha256(source.encode("utf-8")).digest()
    return f"'sha256-{base64.b64encode(digest).decode('ascii')}'"


def sandboxed_document_csp(script_hashes: Iterable[str]) -> str:
    """The policy of an HTML page that is not the app: a self-contained document with inline scripts.

    ``sandbox allow-scripts`` without ``allow-same-origin`` gives the page an opaque origin: its scripts
    run (plotly draws the figures) but cannot read the app's cookies, storage or API, cannot navigate the
    top window, open pop-ups or submit forms (``allow-downloads``: plotly's "download plot as PNG"). Only the scripts whose hashes are given run; nothing is
    fetched (``connect-src``, ``img-src`` and ``font-src`` allow only ``data:``/``blob:`` or nothing).
    """
    return "; ".join(
        [
            "sandbox allow-scripts allow-downloads",
            "default-src 'none'",
            f"script-src {' '.join(script_hashes)}",
            "style-src 'unsafe-inline'",
            "img-src data: blob:",
            "font-src data:",
            "object-src 'none'",
            "base-uri 'none'",
            "frame-ancestors 'none'",
            "form-action 'none'",
        ]
    )


class SecurityHeadersMiddleware:
    """Adds the security headers to every HTTP response (see the module docstring)."""

    def __init__(self, app: ASGIApp, *, hsts: bool = False) -> None:
        self.app = app
        self.common = dict(COMMON_HEADERS)
        if hsts:
            self.common["Strict-Transport-Security"] = HSTS

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                headers = MutableHeaders(scope=message)
                for name, value in self.common.items():
                    headers[name] = value
                # a 304 carries no content type, and its headers replace the stored response's (RFC 9111
                # §4.3.4): a resource policy on it would take the cached page's own policy away
                if "content-security-policy" not in headers and message.get("status") != 304:
                    is_html = headers.get("content-type", "").lower().startswith("text/html")
                    headers["Content-Security-Policy"] = APP_CSP if is_html else RESOURCE_CSP
            await send(message)

        await self.app(scope, receive, send_with_headers)
