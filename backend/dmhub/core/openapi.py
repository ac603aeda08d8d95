"""Every route's possible error statuses in the OpenAPI document, with the one problem schema.

FastAPI documents only a 422 of its own ``HTTPValidationError`` shape (``application/json``), while every
error this API sends is an ``application/problem+json`` :mod:`dmhub.core.errors` document. A generated
client, and a fuzzer checking responses against the document (``tests/fuzz``), would then meet statuses
and bodies the document does not describe. :func:`install_problem_openapi` rewrites the generated
document once: a ``Problem`` component, the 422 as a problem with ``errors``, and the statuses any API
operation may answer (not signed in, forbidden, not found — an object the caller may not see is a 404 —
and, for the operations that change something, a conflict with the object's state) on every operation
under the API prefix. A route's own ``responses=`` (413, 429, 503 …) are kept; their bodies become
problems too.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from typing import Any

from fastapi import FastAPI

from dmhub.core.errors import PROBLEM_JSON

PROBLEM_REF = {"$ref": "#/components/schemas/Problem"}

PROBLEM_SCHEMA: dict[str, Any] = {
    "title": "Problem",
    "type": "object",
    "description": "RFC 9457 problem details: every error of this API",
    "required": ["type", "title", "status", "detail"],
    "properties": {
        "type": {"type": "string", "description": "a URI naming the kind of problem"},
        "title": {"type": "string"},
        "status": {"type": "integer", "minimum": 400, "maximum": 599},
        "detail": {"type": "string", "description": "what is wrong, and how to fix it"},
        "request_id": {"type": "string", "description": "quote it when reporting a problem"},
        "errors": {
            "type": "array",
            "description": "validation problems: one item per invalid field",
            "items": {
                "type": "object",
                "required": ["loc", "msg"],
                "properties": {
                    "loc": {"type": "array", "items": {"anyOf": [{"type": "string"}, {"type": "integer"}]}},
                    "msg": {"type": "string"},
                },
            },
        },
    },
    "additionalProperties": True,
}

COMMON_ERRORS: dict[str, str] = {
    "401": "not signed in (no session, or an unknown, expired or revoked token)",
    "403": "signed in, but not allowed (role, token scope, CSRF token)",
    "404": "no such object, or one the caller may not see",
    "422": "invalid request: the body, a parameter (an unknown query parameter too) or a limit; `errors` "
    "names each field",
    "500": "an unexpected server error: nothing was changed; quote the `request_id` when reporting it",
}
#: the statuses a route declares itself, with :func:`problem_responses`, where it can answer them
ROUTE_ERRORS: dict[int, str] = {
    409: "the object's current state does not allow this",
    413: "the request or the file is larger than a limit of this server (the detail names it)",
    415: "the file's type is not one this operation takes",
    429: "too many attempts: wait for the Retry-After seconds",
    503: "a service this operation needs is not available now; retry later",
}
CHANGING_ERRORS: dict[str, str] = {"409": "the object's current state does not allow this"}
CHANGING_METHODS = frozenset({"post", "put", "patch", "delete"})


def problem_content() -> dict[str, Any]:
    return {PROBLEM_JSON: {"schema": PROBLEM_REF}}


def problem_responses(*statuses: int, **descriptions: str) -> dict[int | str, dict[str, Any]]:
    """``responses=`` of a route for the problems it can answer besides the common ones:
    ``problem_responses(413, 415)``; ``descriptions`` (``s413="…"``) say more than the standard text."""
    return {
        status: {
            "description": descriptions.get(f"s{status}", ROUTE_ERRORS[status]),
            "content": problem_content(),
        }
        for status in statuses
    }


def first_sentence(text: str) -> str:
    """The first sentence of a docstring, on one line (a summary for people)."""
    paragraph = " ".join(text.strip().split("\n\n", 1)[0].split())
    paragraph = _SENTENCE_END.split(paragraph, maxsplit=1)[0]
    for aside in ("; ", " (", " — ", ", "):  # a long sentence: its main clause
        if len(paragraph) > 120 and aside in paragraph:
            paragraph = paragraph.split(aside, 1)[0]
    if paragraph.count("(") > paragraph.count(")"):  # cut inside an aside: end before it
        paragraph = paragraph[: paragraph.rfind("(")].rstrip(" ,;")
    return paragraph.rstrip(".").replace("``", "`")


# a full stop followed by a space, but not of "eq. 8.2-3", "eqs. …", "e.g. …", "i.e. …"
_SENTENCE_END = re.compile(r"(?<!\beq)(?<!\beqs)(?<!\be\.g)(?<!\bi\.e)\. ")


def _is_plain_error(response: dict[str, Any]) -> bool:
    """No body documented, or FastAPI's own validation error: the body is in fact a problem."""
    content = response.get("content") or {}
    schemas = [media.get("schema", {}) for media in content.values()]
    return all(s in ({}, {"$ref": "#/components/schemas/HTTPValidationError"}) for s in schemas)


def _is_generated_summary(operation: dict[str, Any]) -> bool:
    """FastAPI's summary made from the function name (``Jobs Create``), not one written for people."""
    summary = operation.get("summary")
    op_id = str(operation.get("operationId", ""))
    # the operation id is the function name, or ``<tag>_<function name>`` (dmhub.main.operation_id)
    names = {op_id, op_id.split("_", 1)[-1]}
    return not summary or summary in {n.replace("_", " ").title() for n in names}


def add_problem_responses(document: dict[str, Any], *, api_prefix: str) -> dict[str, Any]:
    """``document`` (modified in place, and returned) with the problem schema on every error response."""
    schemas = document.setdefault("components", {}).setdefault("schemas", {})
    schemas["Problem"] = PROBLEM_SCHEMA
    for unused in ("HTTPValidationError", "ValidationError"):
        schemas.pop(unused, None)
    for path, item in document.get("paths", {}).items():
        for method, operation in item.items():
            if not isinstance(operation, dict) or "responses" not in operation:
                continue
            if operation.get("description") and _is_generated_summary(operation):
                operation["summary"] = first_sentence(operation["description"])
            responses: dict[str, Any] = operation["responses"]
            if path.startswith(api_prefix):
                wanted = dict(COMMON_ERRORS)
                if method in CHANGING_METHODS:
                    wanted.update(CHANGING_ERRORS)
                for status, description in wanted.items():
                    responses.setdefault(status, {"description": description})
                responses["422"]["description"] = COMMON_ERRORS["422"]
            for status, response in responses.items():
                if status.startswith(("4", "5")) and _is_plain_error(response):
                    response["content"] = problem_content()
            operation["responses"] = dict(sorted(responses.items()))
    return document


DocumentTransform = Callable[[dict[str, Any]], None]


def install_problem_openapi(
    app: FastAPI,
    *,
    api_prefix: str,
    transforms: Sequence[DocumentTransform] = (),
    tags: Sequence[dict[str, str]] = (),
) -> None:
    """Make ``app.openapi()`` return the document with problem responses (built once, then cached).

    ``transforms`` then edit the document in place, in order (the domains' schemas that FastAPI cannot
    derive from a route's signature, such as the job request union of the job registry)."""

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            document = add_problem_responses(FastAPI.openapi(app), api_prefix=api_prefix)
            for transform in transforms:
                transform(document)
            if tags:
                document["tags"] = list(tags)
            app.openapi_schema = document
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
