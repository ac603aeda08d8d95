"""Every status a route answers is in its OpenAPI responses (issue #17): a recorder of every response of
every in-process app in a test session, checked against the app's own document when the session ends.

``tests/conftest.py`` installs it for every run: the broad runs (the permission matrix, the route-table
tests, the domain tests) are what exercise the statuses. A (operation, status) that the document does not
list fails the session with the list of them; fix the route's ``responses=`` (``problem_responses(413)``)
or, for a status every operation can answer, ``dmhub.core.openapi.COMMON_ERRORS``.

Not recorded: routes that tests add to an app (their endpoints are not in ``dmhub``), requests no documented operation matched (404 of an unknown path, 405 of a known path —
those belong to the path, checked by tests/core/test_routing.py), and the 400 of a client that closed the
connection before its body was complete (nobody receives that answer).
"""

from __future__ import annotations

import json
from collections import defaultdict
from pathlib import Path
from typing import Any

from dmhub.core.errors import RequestContextMiddleware

#: (method, path template) → statuses seen, with one example request path
RECORDED: dict[tuple[str, str], dict[int, str]] = defaultdict(dict)
#: The document the statuses are checked against: the committed one (tests/test_openapi_client.py keeps it
#: equal to the backend's), read at the end of the session — never while a request is being answered, which
#: would stall a live server's event loop for the second the document takes to build.
DOCUMENT = Path(__file__).resolve().parents[1] / "frontend" / "src" / "client" / "openapi.json"

NOT_RECORDED = {400, 405}


def _record(method: str, template: str, path: str, status: int) -> None:
    if status not in NOT_RECORDED:
        RECORDED[(method.lower(), template)].setdefault(status, path)


def install() -> None:
    original = RequestContextMiddleware.__call__
    if getattr(original, "_recording", False):
        return

    async def recording(self: Any, scope: Any, receive: Any, send: Any) -> None:
        if scope.get("type") != "http":
            await original(self, scope, receive, send)
            return
        seen: dict[str, int] = {}

        async def send_and_see(message: Any) -> None:
            if message["type"] == "http.response.start":
                seen["status"] = int(message["status"])
            await send(message)

        try:
            await original(self, scope, receive, send_and_see)
        finally:
            route = scope.get("route")
            endpoint = getattr(route, "endpoint", None)
            ours = str(getattr(endpoint, "__module__", "")).startswith("dmhub.")  # not a test's probe route
            template = getattr(route, "path", None)
            if "status" in seen and ours and isinstance(template, str):
                _record(scope.get("method", ""), template, scope.get("path", ""), seen["status"])

    recording._recording = True  # type: ignore[attr-defined]
    RequestContextMiddleware.__call__ = recording  # type: ignore[method-assign]


def undocumented() -> list[str]:
    """``"POST /api/v1/… → 413 (e.g. /api/v1/projects/…)"`` for every recorded status not documented."""
    paths = json.loads(DOCUMENT.read_text(encoding="utf-8")).get("paths", {})
    problems = []
    for (method, template), statuses in sorted(RECORDED.items()):
        operation = paths.get(template, {}).get(method)
        if operation is None:  # not an operation of the document (a page, a static file)
            continue
        documented = operation.get("responses", {})
        for status, example in sorted(statuses.items()):
            if str(status) not in documented and "default" not in documented:
                problems.append(f"{method.upper()} {template} → {status} (e.g. {example})")
    return sorted(set(problems))
