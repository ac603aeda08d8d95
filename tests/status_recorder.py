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

import re
from collections import defaultdict
from typing import Any

from dmhub.core.errors import RequestContextMiddleware

#: (app's document id, method, path template) → statuses seen, with one example request path
RECORDED: dict[tuple[int, str, str], dict[int, str]] = defaultdict(dict)
_DOCUMENTS: dict[int, dict[str, Any]] = {}
_TEMPLATES: dict[int, list[tuple[re.Pattern[str], str]]] = {}
NOT_RECORDED = {400, 405}


def _templates(app: Any) -> tuple[dict[str, Any], list[tuple[re.Pattern[str], str]]]:
    key = id(app)
    if key not in _DOCUMENTS:
        document = app.openapi()
        _DOCUMENTS[key] = document
        patterns = []
        for template in document.get("paths", {}):
            regex = re.sub(
                r"\\{[^}]+\\}", "[^/]+", re.escape(template).replace(r"\{", "{").replace(r"\}", "}")
            )
            patterns.append((re.compile(f"^{regex}$"), template))
        # most literal segments first: /models/approved before /models/{model_id}
        patterns.sort(key=lambda p: (p[1].count("{"), -len(p[1])))
        _TEMPLATES[key] = patterns
    return _DOCUMENTS[key], _TEMPLATES[key]


def _record(app: Any, method: str, path: str, status: int) -> None:
    if status in NOT_RECORDED or not hasattr(app, "openapi"):
        return
    document, patterns = _templates(app)
    for pattern, template in patterns:
        if pattern.match(path) and method.lower() in document["paths"][template]:
            RECORDED[(id(app), method.lower(), template)].setdefault(status, path)
            return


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
            app = scope.get("app")
            endpoint = getattr(scope.get("route"), "endpoint", None)
            ours = str(getattr(endpoint, "__module__", "")).startswith("dmhub.")  # not a test's probe route
            if "status" in seen and app is not None and ours:
                _record(app, scope.get("method", ""), scope.get("path", ""), seen["status"])

    recording._recording = True  # type: ignore[attr-defined]
    RequestContextMiddleware.__call__ = recording  # type: ignore[method-assign]


def undocumented() -> list[str]:
    """``"POST /api/v1/… → 413 (e.g. /api/v1/projects/…)"`` for every recorded status not documented."""
    problems = []
    for (doc_id, method, template), statuses in sorted(RECORDED.items(), key=lambda kv: kv[0][1:]):
        documented = _DOCUMENTS[doc_id]["paths"][template][method].get("responses", {})
        for status, example in sorted(statuses.items()):
            if str(status) not in documented and "default" not in documented:
                problems.append(f"{method.upper()} {template} → {status} (e.g. {example})")
    return sorted(set(problems))
