"""The machinery of the permission matrix (``tests/test_permissions_matrix.py``): personas, the shared world,
how path parameters are filled, sample requests, and the oracle that turns a route's declaration into the
status each persona must get.

A later domain adds its part in ``tests/<domain>/matrix_entries.py`` (found automatically), defining any of:

- ``WORLD_SETUP``: functions ``(session, world) -> None`` that create the domain's objects once, owned by
  supplier A's organisation (``world.demo.organisation_ids["supplier_a"]``) in the demo project
  (``world.demo.project_id``), storing their ids in ``world.extra``;
- ``PATH_TARGETS``: ``{"equipment_id": PathTarget(lambda w, p: str(w.extra["equipment_id"]),
  PROJECT_MEMBERS - {"supplier_b"})}`` — the id to put in the path and the accounts that may see it;
- ``SAMPLES``: ``{"equipment_create": lambda w, p: {"json": {...}}}`` — keyword arguments of
  ``TestClient.request`` that make the operation succeed for an allowed persona (required for every
  route that takes a body);
- ``ROUTE_PATH_TARGETS``: ``{"reviews_transition": {"version_id": PathTarget(...)}}`` — path targets for
  one operation only, for a route whose success depends on the object's state (a review decision needs
  a version under review, not the shared draft).
"""

from __future__ import annotations

import importlib
import re
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sqlalchemy.orm import Session

from dmhub.auth.permissions import RouteDeclaration
from dmhub.auth.roles import ROLE_PERMISSIONS, Role
from dmhub.demo.service import DemoData
from dmhub.projects import service as projects_service

SAFE = frozenset({"GET", "HEAD", "OPTIONS"})


@dataclass(frozen=True)
class Persona:
    key: str
    user: str | None  # the account: a demo key or "outsider"; None: anonymous
    method: str  # none, session or token
    scope: str = "read-write"


PERSONAS = (
    Persona("anonymous", None, "none"),
    Persona("supplier_a", "supplier_a", "session"),  # the own-organisation supplier (the objects are A's)
    Persona("supplier_b", "supplier_b", "session"),  # the other-organisation supplier
    Persona("viewer", "viewer", "session"),
    Persona("reviewer", "reviewer", "session"),
    Persona("admin", "admin", "session"),
    Persona("site_admin", "site_admin", "session"),
    Persona("outsider", "outsider", "session"),  # signed in, a member of another project only
    Persona("reviewer_read_token", "reviewer", "token", "read"),
    Persona("admin_rw_token", "admin", "token", "read-write"),
)
PERSONA = {p.key: p for p in PERSONAS}

# Roles in the demo project. The outsider is a viewer of another project; the site admin of none.
PROJECT_ROLE = {
    "supplier_a": Role.SUPPLIER,
    "supplier_b": Role.SUPPLIER,
    "viewer": Role.VIEWER,
    "reviewer": Role.REVIEWER,
    "admin": Role.ADMIN,
}
SITE_ADMINS = frozenset({"site_admin"})
PROJECT_MEMBERS = frozenset(PROJECT_ROLE) | SITE_ADMINS  # who sees the demo project
EVERYONE = frozenset({"supplier_a", "supplier_b", "viewer", "reviewer", "admin", "site_admin", "outsider"})


@dataclass
class World:
    demo: DemoData
    outsider_id: uuid.UUID
    candidate_id: uuid.UUID
    candidate_email: str
    passwords: dict[str, str]
    token_ids: dict[str, uuid.UUID]  # one token per account, for {token_id}
    extra: dict[str, Any] = field(default_factory=dict)  # ids created by WORLD_SETUP functions


@dataclass(frozen=True)
class PathTarget:
    """How the matrix fills a path parameter, and which accounts may see the object it names."""

    value: Callable[[World, Persona], str]
    visible_to: frozenset[str]


def _membership_of_supplier_a(session: Session, world: World) -> None:
    membership = next(
        m
        for m in projects_service.memberships_of_user(session, user_id=world.demo.user_ids["supplier_a"])
        if m.project_id == world.demo.project_id
    )
    world.extra["membership_a"] = membership.id


WORLD_SETUP: list[Callable[[Session, World], None]] = [_membership_of_supplier_a]

PATH_TARGETS: dict[str, PathTarget] = {
    "project_id": PathTarget(lambda w, p: str(w.demo.project_id), PROJECT_MEMBERS),
    # supplier A's membership: the other supplier may not see another organisation's members.
    "membership_id": PathTarget(lambda w, p: str(w.extra["membership_a"]), PROJECT_MEMBERS - {"supplier_b"}),
    # supplier A's organisation: invisible to the other supplier and to the outsider.
    "organisation_id": PathTarget(
        lambda w, p: str(w.demo.organisation_ids["supplier_a"]), PROJECT_MEMBERS - {"supplier_b"}
    ),
    # each persona revokes its own token (someone else's is tests/auth/test_tokens.py's business).
    "token_id": PathTarget(lambda w, p: str(w.token_ids[p.user or "supplier_a"]), EVERYONE),
    "user_id": PathTarget(lambda w, p: str(w.candidate_id), EVERYONE),  # site-admin routes only
}

# operation id → path parameter → target, overriding PATH_TARGETS for that operation only
ROUTE_PATH_TARGETS: dict[str, dict[str, PathTarget]] = {}


def path_target(route: Any, param: str) -> PathTarget:
    return ROUTE_PATH_TARGETS.get(route.unique_id, {}).get(param) or PATH_TARGETS[param]


NEW_PASSWORD = "matrix-new-password-1"

SAMPLES: dict[str, Callable[[World, Persona], dict[str, Any]]] = {
    "auth_sign_in": lambda w, p: {
        "json": {"email": w.demo.account("supplier_a").email, "password": w.passwords["supplier_a"]}
    },
    "auth_change_password": lambda w, p: {
        "json": {"current_password": w.passwords.get(p.user or "", "x" * 12), "new_password": NEW_PASSWORD}
    },
    "me_update": lambda w, p: {"json": {"display_name": "Renamed in the matrix"}},
    "tokens_create": lambda w, p: {"json": {"name": "matrix", "scope": "read"}},
    "users_create": lambda w, p: {"json": {"email": "new-user@matrix.example", "display_name": "New User"}},
    "users_update": lambda w, p: {"json": {"display_name": "Renamed"}},
    "organisations_create": lambda w, p: {"json": {"name": "New Supplier Ltd", "kind": "supplier"}},
    "organisations_update": lambda w, p: {"json": {"name": "Renamed Supplier Ltd"}},
    "projects_create": lambda w, p: {"json": {"name": "New programme"}},
    "projects_update": lambda w, p: {"json": {"description": "changed in the matrix"}},
    "memberships_create": lambda w, p: {"json": {"email": w.candidate_email, "role": "viewer"}},
    "memberships_update": lambda w, p: {"json": {"role": "viewer"}},
}


def load_domain_entries(tests_dir: Path) -> list[str]:
    """Merge every ``tests/<domain>/matrix_entries.py`` into the tables above; returns the module names."""
    loaded = []
    for path in sorted(tests_dir.glob("*/matrix_entries.py")):
        name = f"{tests_dir.name}.{path.parent.name}.matrix_entries"
        module = importlib.import_module(name)
        for param, target in getattr(module, "PATH_TARGETS", {}).items():
            if param in PATH_TARGETS and PATH_TARGETS[param] is not target:
                raise ValueError(f"{name}: path parameter {param!r} is already defined")
            PATH_TARGETS[param] = target
        SAMPLES.update(getattr(module, "SAMPLES", {}))
        for operation_id, targets in getattr(module, "ROUTE_PATH_TARGETS", {}).items():
            ROUTE_PATH_TARGETS.setdefault(operation_id, {}).update(targets)
        WORLD_SETUP.extend(s for s in getattr(module, "WORLD_SETUP", []) if s not in WORLD_SETUP)
        loaded.append(name)
    return loaded


# --- the oracle ------------------------------------------------------------------------------------


def success_status(route: Any) -> int:
    return int(route.status_code or 200)


def expected_status(decl: RouteDeclaration, route: Any, method: str, persona: Persona) -> int:
    """The status a persona must get, from the route's declaration and the policy table only."""
    if decl.kind == "public":
        return success_status(route)
    if persona.user is None:
        return 401
    if decl.session_only and persona.method == "token":
        return 403
    if method not in SAFE and persona.scope == "read":
        return 403
    site_admin = persona.user in SITE_ADMINS
    if decl.kind == "site_admin":
        return success_status(route) if site_admin else 403
    params = list(route.param_convertors)
    if decl.kind == "project":
        if persona.user not in PROJECT_ROLE and not site_admin:
            return 404
        params = [p for p in params if p != "project_id"]
    if any(persona.user not in path_target(route, p).visible_to for p in params):
        return 404
    if decl.kind == "project":
        role = PROJECT_ROLE.get(persona.user)
        granted = set(ROLE_PERMISSIONS[role]) if role else set()
        if site_admin:
            granted |= ROLE_PERMISSIONS[Role.ADMIN]
        if not decl.permissions <= granted:
            return 403
        if (
            decl.roles is not None
            and role not in decl.roles
            and not (site_admin and Role.ADMIN in decl.roles)
        ):
            return 403
    return success_status(route)


def fill_path(route: Any, world: World, persona: Persona) -> str:
    return re.sub(
        r"{(\w+)(:[^}]*)?}", lambda m: path_target(route, m.group(1)).value(world, persona), str(route.path)
    )
