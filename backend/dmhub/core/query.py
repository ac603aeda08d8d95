"""Unknown query parameters are refused (422 naming them), never ignored.

``GET /models?state=approved`` once answered every model, drafts too, because the route had no ``state``
parameter: a pipeline's typo or an unsupported filter must fail loudly. :func:`refuse_unknown_query` is a
dependency of every API router (``include_router(..., dependencies=[REFUSE_UNKNOWN_QUERY])``); it compares
the request's query parameter names with those the matched route declares (its own, its dependencies',
and the fields of a query parameter model).
"""

from __future__ import annotations

from typing import Any

from fastapi import Depends, Request
from pydantic import BaseModel

from dmhub.core.errors import ProblemError


def declared_query_names(route: Any) -> frozenset[str]:
    """The query parameter names ``route`` (an ``APIRoute``) accepts (worked out once per route)."""
    known: frozenset[str] | None = getattr(route, "_dmhub_query_names", None)
    if known is None:
        known = _query_names(route.dependant)
        route._dmhub_query_names = known
    return known


def _query_names(root: Any) -> frozenset[str]:
    names: set[str] = set()
    pending = [root]
    while pending:
        dependant = pending.pop()
        pending.extend(dependant.dependencies)
        for field in dependant.query_params:
            annotation = field.field_info.annotation
            if isinstance(annotation, type) and issubclass(annotation, BaseModel):
                names.update(info.alias or name for name, info in annotation.model_fields.items())
            else:
                names.add(field.alias)
    return frozenset(names)


async def refuse_unknown_query(request: Request) -> None:
    route = request.scope.get("route")
    if route is None or getattr(route, "dependant", None) is None or not request.query_params:
        return
    known = declared_query_names(route)
    unknown = sorted({name for name in request.query_params} - known)
    if not unknown:
        return
    accepted = ", ".join(sorted(known)) or "none"
    raise ProblemError(
        422,
        f"unknown query parameter{'s' if len(unknown) > 1 else ''} {', '.join(unknown)}; "
        f"this operation accepts: {accepted}",
        errors=[
            {"loc": ["query", name], "msg": f"unknown query parameter; this operation accepts: {accepted}"}
            for name in unknown
        ],
    )


REFUSE_UNKNOWN_QUERY = Depends(refuse_unknown_query)
