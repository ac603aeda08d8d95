"""Declarative, deny-by-default permissions for every route (see README.md in this package).

Every ``/api/v1`` route depends on exactly one kind of :class:`Requirement` — ``Public()``,
``SignedIn()``, ``SiteAdmin()`` or a project requirement (``require(Permission.X)`` /
``require_project_role(Role.Y)``) — directly or through a chained dependency. The permission-matrix test
walks ``app.routes``, reads these declarations with :func:`declaration` and fails for a route without one.

The checks run in a fixed order, so that a caller never learns about what they may not see:

1. not authenticated → 401;
2. a ``read`` token on a state-changing method, or a token on a session-only route → 403;
3. project not visible (no membership, no site administrator) → 404, the same answer as a project that
   does not exist;
4. an object named in the path (``{membership_id}``, later ``{equipment_id}``…) that does not exist, is in
   another project, or belongs to another organisation than a supplier's own → 404;
5. visible, but the role lacks the permission → 403.

Path parameters other than ``project_id`` must be registered with :func:`path_object` (a visibility
check); an unregistered one is refused (404) and flagged by the matrix test.
"""

from __future__ import annotations

import logging
import uuid
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, ClassVar, Literal

from fastapi import Depends, FastAPI, Request
from fastapi.dependencies.models import Dependant
from fastapi.routing import APIRoute
from sqlalchemy.orm import Session

from dmhub.auth.authentication import OptionalPrincipal, unauthenticated
from dmhub.auth.roles import Permission, Role
from dmhub.core.deps import SessionDep
from dmhub.core.errors import ProblemError
from dmhub.core.principal import SAFE_METHODS, Principal

log = logging.getLogger("dmhub.auth")


# --- objects named in the path ----------------------------------------------------------------------

#: ``(session, object_id, principal, access)``: ``access`` is the caller's
#: :class:`dmhub.projects.access.ProjectAccess` on project routes, None elsewhere.
PathObjectCheck = Callable[[Session, uuid.UUID, Principal, Any], bool]
_PATH_OBJECTS: dict[str, PathObjectCheck] = {}
PROJECT_PARAM = "project_id"


def path_object(param: str) -> Callable[[PathObjectCheck], PathObjectCheck]:
    """Register the visibility check of a path parameter (``equipment_id``…)::

        @path_object("equipment_id")
        def _equipment_visible(session, equipment_id, principal, access) -> bool:
            eq = session.get(Equipment, equipment_id)
            return eq is not None and access is not None and eq.project_id == access.project.id \\
                and access.can_see(eq.organisation_id)

    ``access`` is the caller's :class:`dmhub.projects.access.ProjectAccess` on project routes and None elsewhere. Return False
    for an object that does not exist or that the caller may not see: both answer 404.
    """

    def register(check: PathObjectCheck) -> PathObjectCheck:
        if param in _PATH_OBJECTS and _PATH_OBJECTS[param] is not check:
            raise ValueError(f"path parameter {param!r} already has a visibility check")
        _PATH_OBJECTS[param] = check
        return check

    return register


def registered_path_objects() -> frozenset[str]:
    return frozenset(_PATH_OBJECTS)


def check_path_objects(request: Request, session: Session, principal: Principal, access: Any) -> None:
    for param, raw in request.path_params.items():
        if param == PROJECT_PARAM and access is not None:
            continue
        check = _PATH_OBJECTS.get(param)
        if check is None:
            log.error("path parameter without a visibility check: refused", extra={"param": param})
            raise ProblemError(404, f"there is nothing at {request.url.path}")
        try:
            object_id = uuid.UUID(str(raw))
        except ValueError:
            raise ProblemError(404, f"there is nothing at {request.url.path}") from None
        if not check(session, object_id, principal, access):
            raise ProblemError(404, f"{param.removesuffix('_id').replace('_', ' ')} was not found")


# --- the requirements -------------------------------------------------------------------------------

Kind = Literal["public", "signed_in", "site_admin", "project"]
_PRECEDENCE: dict[str, int] = {"public": 0, "signed_in": 1, "site_admin": 2, "project": 3}


def authenticate(principal: Principal | None) -> Principal:
    if principal is None:
        raise unauthenticated()
    return principal


def check_method_scope(principal: Principal, request: Request, *, session_only: bool) -> None:
    if session_only and principal.method == "token":
        raise ProblemError(403, "this needs a signed-in browser session; API tokens cannot do it")
    if request.method not in SAFE_METHODS and not principal.can_write:
        raise ProblemError(403, "this API token has the 'read' scope and cannot change anything")


class Requirement:
    """Base of the declarations; instances are FastAPI dependencies (``Depends(requirement)``)."""

    kind: ClassVar[Kind]
    session_only: bool = False
    #: what a project requirement asks for (``dmhub.projects.access.ProjectRequirement``); None elsewhere
    permission: Permission | None = None
    roles: frozenset[Role] | None = None

    def describe(self) -> str:
        return self.kind


class Public(Requirement):
    """Anyone, signed in or not (sign-in itself, sign-out)."""

    kind = "public"

    def __call__(self) -> None:
        return None


class SignedIn(Requirement):
    """Any signed-in user, on their own things (their account, their tokens). Objects in the path are
    checked with their registered visibility check (e.g. a token of someone else → 404)."""

    kind = "signed_in"

    def __init__(self, *, session_only: bool = False) -> None:
        self.session_only = session_only

    def __call__(self, request: Request, principal: OptionalPrincipal, session: SessionDep) -> Principal:
        user = authenticate(principal)
        check_method_scope(user, request, session_only=self.session_only)
        check_path_objects(request, session, user, None)
        return user

    def describe(self) -> str:
        return "signed in" + (" (browser session only)" if self.session_only else "")


class SiteAdmin(Requirement):
    """Site administrators only (users, organisations, creating projects); 403 for everyone else, whatever
    the path: the answer does not depend on what exists."""

    kind = "site_admin"

    def __init__(self, *, session_only: bool = False) -> None:
        self.session_only = session_only

    def __call__(self, request: Request, principal: OptionalPrincipal) -> Principal:
        user = authenticate(principal)
        check_method_scope(user, request, session_only=self.session_only)
        if not user.user.is_site_admin:
            raise ProblemError(403, "only a site administrator can do this")
        return user

    def describe(self) -> str:
        return "site administrator"


PUBLIC = Depends(Public())  # dependencies=[PUBLIC] on a route anyone may call


# --- reading the declarations back (the permission matrix, docs) -------------------------------------


@dataclass(frozen=True)
class RouteDeclaration:
    """What a route requires, combined over every requirement found among its dependencies."""

    kind: Kind
    permissions: frozenset[Permission]
    roles: frozenset[Role] | None
    session_only: bool
    requirements: tuple[Requirement, ...]

    def describe(self) -> str:
        return "; ".join(r.describe() for r in self.requirements)


def _walk(dependant: Dependant) -> Iterator[object]:
    for dep in dependant.dependencies:
        yield dep.call
        yield from _walk(dep)


def route_requirements(route: Any) -> list[Requirement]:
    return [call for call in _walk(route.dependant) if isinstance(call, Requirement)]


def declaration(route: Any) -> RouteDeclaration | None:
    """The combined declaration of a route, or None when it has none (deny-by-default: the matrix fails)."""
    found = route_requirements(route)
    if not found:
        return None
    kind = max((r.kind for r in found), key=_PRECEDENCE.__getitem__)
    permissions = frozenset(r.permission for r in found if r.permission is not None)
    role_sets = [r.roles for r in found if r.roles is not None]
    roles = frozenset.intersection(*role_sets) if role_sets else None
    return RouteDeclaration(
        kind=kind,
        permissions=permissions,
        roles=roles,
        session_only=any(r.session_only for r in found),
        requirements=tuple(found),
    )


def api_routes(app: FastAPI, prefix: str = "/api/v1") -> list[Any]:
    """The effective API routes (path with prefixes, methods, ``dependant``…), including those of
    included routers (which FastAPI ≥ 0.16x keeps nested instead of copying into ``app.routes``)."""
    try:
        from fastapi.routing import iter_route_contexts
    except ImportError:  # older FastAPI: included routes are copied into app.routes
        contexts: list[Any] = list(app.routes)
    else:
        contexts = list(iter_route_contexts(app.routes))
    return [
        r
        for r in contexts
        if isinstance(getattr(r, "original_route", r), APIRoute) and (r.path or "").startswith(prefix)
    ]


def undeclared_routes(app: FastAPI, prefix: str = "/api/v1") -> list[str]:
    """``"METHOD /path"`` of every API route without a permission declaration."""
    return [
        f"{','.join(sorted(r.methods))} {r.path}" for r in api_routes(app, prefix) if declaration(r) is None
    ]


def unchecked_path_params(app: FastAPI, prefix: str = "/api/v1") -> list[str]:
    """Path parameters of non-public API routes that have no visibility check registered."""
    problems = []
    for route in api_routes(app, prefix):
        decl = declaration(route)
        if decl is None or decl.kind in ("public", "site_admin"):
            continue
        for param in route.param_convertors:
            if param == PROJECT_PARAM and decl.kind == "project":
                continue
            if param not in _PATH_OBJECTS:
                problems.append(f"{route.path}: {{{param}}}")
    return problems
