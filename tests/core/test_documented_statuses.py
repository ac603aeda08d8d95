"""The static half of "every status a route can answer is documented" (issue #17; the dynamic half is the
session-wide recorder of tests/status_recorder.py): every problem status an API operation raises in its
own code, its dependencies' or the functions it calls (one level into the modules it names) is in the
operation's OpenAPI responses; every operation has a summary for people and every tag a description."""

from __future__ import annotations

import ast
import inspect
import re
import textwrap
from collections.abc import Callable, Iterator
from typing import Any

from fastapi.testclient import TestClient

from dmhub.auth.permissions import api_routes

RAISES = re.compile(r"(?:ProblemError|problem_response)\(\s*(\d{3})")
CLASSES = {"NotFound(": 404, "Conflict(": 409}


def _dependency_calls(dependant: Any) -> Iterator[Callable[..., Any]]:
    pending = [dependant]
    while pending:
        current = pending.pop()
        if current.call is not None:
            yield current.call
        pending.extend(current.dependencies)


def _called(function: Callable[..., Any]) -> Iterator[Callable[..., Any]]:
    """The functions ``function`` calls by a name or a ``module.name`` its module knows."""
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(function)))
    except (OSError, TypeError, SyntaxError):
        return
    names = getattr(function, "__globals__", {})
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        target: Any = None
        if isinstance(node.func, ast.Name):
            target = names.get(node.func.id)
        elif isinstance(node.func, ast.Attribute) and isinstance(node.func.value, ast.Name):
            target = getattr(names.get(node.func.value.id), node.func.attr, None)
        if inspect.isfunction(target) and target.__module__.startswith("dmhub."):
            yield target


def _raised(function: Callable[..., Any]) -> set[int]:
    try:
        source = inspect.getsource(function)
    except (OSError, TypeError):
        return set()
    statuses = {int(s) for s in RAISES.findall(source)}
    statuses |= {status for call, status in CLASSES.items() if call in source}
    return {s for s in statuses if s != 400}  # 400: the client closed the connection (nobody reads it)


def test_every_raised_problem_status_is_documented(app: Any, client: TestClient) -> None:
    document = client.get("/api/v1/openapi.json").json()
    missing = []
    for route in api_routes(app):
        functions = set(_dependency_calls(route.dependant))
        functions |= {f for endpoint in list(functions) for f in _called(endpoint)}
        raised = set().union(*(_raised(f) for f in functions))
        for method in route.methods - {"HEAD"}:
            documented = document["paths"][route.path][method.lower()]["responses"]
            missing += [f"{method} {route.path}: {s}" for s in sorted(raised) if str(s) not in documented]
    assert missing == []


def test_every_operation_has_a_summary_and_every_tag_a_description(client: TestClient) -> None:
    document = client.get("/api/v1/openapi.json").json()
    described = {t["name"]: t.get("description", "") for t in document["tags"]}
    used = set()
    for path, operations in document["paths"].items():
        for method, operation in operations.items():
            summary = operation.get("summary", "")
            generated = operation["operationId"].replace("_", " ").title()
            assert summary and summary != generated and len(summary) <= 160, (method, path, summary)
            used.update(operation.get("tags", []))
    assert used <= set(described) and all(described[t] for t in used), used - set(described)
