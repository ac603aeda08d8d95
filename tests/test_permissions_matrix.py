"""The permission matrix, generated from the route table.

One test per ``/api/v1`` route and method: every persona — anonymous, the own-organisation supplier,
the other-organisation supplier, viewer, reviewer, admin, site admin, a signed-in outsider, a reviewer
with a ``read`` token and an admin with a ``read-write`` token — must get exactly the status that follows
from the route's declaration and the policy table (see ``tests/auth/matrix.py``):

- 401 anonymous on anything not public;
- 403 a ``read`` token on a state-changing method, any token on a session-only route;
- 404 a project the caller is not in, or an object in the path the caller may not see (another
  organisation's) — the same answer as for an object that does not exist;
- 403 a visible project or object whose action the role does not allow;
- otherwise the route's success status. The request really runs, with a sample body, in a transaction
  that is rolled back, so every cell starts from the same world.

A route without a permission declaration, a path parameter without a visibility check, or a route with a
body but no sample request fails. Later domains add their objects, path parameters and sample bodies in
``tests/<domain>/matrix_entries.py`` (see ``tests/auth/matrix.py``).
"""

from __future__ import annotations

import tempfile
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from fastapi import APIRouter, Depends, FastAPI, Request
from fastapi.testclient import TestClient
from sqlalchemy import delete
from sqlalchemy.orm import Session

from dmhub.auth import service as auth_service
from dmhub.auth.authentication import SESSION_COOKIE
from dmhub.auth.permissions import api_routes, declaration, unchecked_path_params, undeclared_routes
from dmhub.auth.roles import ROLE_PERMISSIONS, Permission, Role
from dmhub.core.config import Settings
from dmhub.core.db import Base
from dmhub.core.deps import get_database, get_session
from dmhub.core.principal import Principal, TokenScope
from dmhub.demo.service import load_demo
from dmhub.main import create_app
from dmhub.models import import_all_models
from dmhub.projects import service as projects_service
from dmhub.projects.access import require
from tests.auth.matrix import (
    PATH_TARGETS,
    PERSONA,
    PERSONAS,
    SAFE,
    SAMPLES,
    WORLD_SETUP,
    Persona,
    World,
    expected_status,
    fill_path,
    load_domain_entries,
    success_status,
)

METHODS = ("GET", "POST", "PUT", "PATCH", "DELETE")
DOMAIN_ENTRIES = load_domain_entries(Path(__file__).parent)


def _route_table() -> list[tuple[str, str, str]]:
    """(operation id, method, path) of every API route, read once at collection."""
    with tempfile.TemporaryDirectory() as tmp:
        app = create_app(
            Settings(
                environment="test", var_dir=Path(tmp), database_url="sqlite:///:memory:", blob_dir=Path(tmp)
            )
        )
        table = [(r.unique_id, m, str(r.path)) for r in api_routes(app) for m in sorted(r.methods - {"HEAD"})]
        app.state.db.dispose()
    return table


ROUTES = _route_table()


# --- the shared world ------------------------------------------------------------------------------


def _matrix_session(request: Request) -> Iterator[Session]:
    """Every matrix request runs for real but is never committed: each cell sees the same world. A
    service's own short transactions (``Database.session()``, e.g. the upload life cycle) and an early
    end of the request's reads (``session.commit()``) only flush into this one session."""
    session: Session = request.app.state.db.session_factory()
    session.commit = session.flush  # type: ignore[method-assign]
    try:
        yield session
    finally:
        session.rollback()
        session.close()


def _rollback_session(session: Session = Depends(_matrix_session)) -> Session:
    return session


class _OneSessionDatabase:
    """Stands in for :class:`dmhub.core.db.Database` in a matrix request: every ``session()`` is the
    request's rolled-back session."""

    def __init__(self, session: Session) -> None:
        self._session = session

    @contextmanager
    def session(self) -> Iterator[Session]:
        yield self._session
        self._session.flush()


def _rollback_database(session: Session = Depends(_matrix_session)) -> _OneSessionDatabase:
    return _OneSessionDatabase(session)


@dataclass
class Matrix:
    app: FastAPI
    world: World
    clients: dict[str, TestClient]
    cookies: dict[str, str]
    csrf: dict[str, str]

    def request(self, persona: Persona, method: str, path: str, *, csrf: bool = True, **kwargs: Any) -> Any:
        client = self.clients[persona.key]
        client.cookies.clear()  # a sign-in or sign-out in an earlier cell must not change who this is
        if persona.key in self.cookies:
            client.cookies.set(SESSION_COOKIE, self.cookies[persona.key])
        headers = {"X-CSRF-Token": self.csrf[persona.key]} if csrf and persona.key in self.csrf else {}
        return client.request(method, path, headers=headers, **kwargs)

    def route(self, operation_id: str) -> Any:
        return next(r for r in api_routes(self.app) if r.unique_id == operation_id)


def _empty(app: FastAPI) -> None:
    import_all_models()
    with app.state.db.session() as s:
        for table in reversed(Base.metadata.sorted_tables):
            s.execute(delete(table))
    app.state.db.dispose()


def _build_world(s: Session, settings: Settings) -> tuple[World, dict[str, uuid.UUID], dict[str, str]]:
    demo = load_demo(s, settings=settings)
    passwords = {a.key: a.password for a in demo.accounts}
    passwords["outsider"] = "outsider-password"
    outsider = auth_service.create_user(
        s,
        email="outsider@matrix.example",
        display_name="Out Sider",
        password=passwords["outsider"],
        settings=settings,
        actor=None,
    )
    candidate = auth_service.create_user(
        s, email="candidate@matrix.example", display_name="Candidate", settings=settings, actor=None
    )
    other = projects_service.create_project(s, name="Other programme", description="", actor=None)
    projects_service.create_membership(
        s, project=other, user=outsider, role=Role.VIEWER, organisation_id=None, actor=None
    )
    user_ids = {**demo.user_ids, "outsider": outsider.id}
    token_ids = {}
    for key, user_id in user_ids.items():
        user = auth_service.get_user_or_raise(s, user_id=user_id)
        token, _ = auth_service.create_token(
            s, user=user, name="matrix target", scope=TokenScope.READ, expires_days=1, actor=None
        )
        token_ids[key] = token.id
    world = World(demo, outsider.id, candidate.id, candidate.email, passwords, token_ids)
    world.extra["settings"] = settings  # for domains whose objects have blobs (the app's blob folder)
    for setup in WORLD_SETUP:
        setup(s, world)
    bearer = {}
    for persona in PERSONAS:
        if persona.method == "token" and persona.user is not None:
            user = auth_service.get_user_or_raise(s, user_id=user_ids[persona.user])
            _, bearer[persona.key] = auth_service.create_token(
                s,
                user=user,
                name=persona.key,
                scope=TokenScope(persona.scope),
                expires_days=1,
                actor=Principal.cli(user),
            )
    emails = {a.key: a.email for a in demo.accounts} | {"outsider": outsider.email}
    return world, user_ids, bearer | {f"email:{k}": v for k, v in emails.items()}


@pytest.fixture(scope="module")
def matrix(tmp_path_factory: pytest.TempPathFactory, database_url: str) -> Iterator[Matrix]:
    tmp: Path = tmp_path_factory.mktemp("matrix")
    settings = Settings(
        environment="test", var_dir=tmp, database_url=database_url, blob_dir=tmp / "blobs", log_format="text"
    )
    app = create_app(settings)
    try:
        with app.state.db.session() as s:
            world, _, secrets = _build_world(s, settings)
        clients, cookies, csrf = {}, {}, {}
        for persona in PERSONAS:
            headers = {"Authorization": f"Bearer {secrets[persona.key]}"} if persona.method == "token" else {}
            client = TestClient(app, base_url="http://127.0.0.1", headers=headers)
            if persona.method == "session" and persona.user is not None:
                r = client.post(
                    "/api/v1/auth/sign-in",
                    json={
                        "email": secrets[f"email:{persona.user}"],
                        "password": world.passwords[persona.user],
                    },
                )
                assert r.status_code == 200, r.text
                cookies[persona.key] = r.cookies[SESSION_COOKIE]
                csrf[persona.key] = r.json()["csrf_token"]
            clients[persona.key] = client
        app.dependency_overrides[get_session] = _rollback_session
        app.dependency_overrides[get_database] = _rollback_database
        yield Matrix(app, world, clients, cookies, csrf)
    finally:
        app.dependency_overrides.clear()
        _empty(app)


def _complete(route: Any) -> bool:
    """The matrix knows how to call this route (else ``test_matrix`` reports what is missing)."""
    has_targets = all(p in PATH_TARGETS for p in route.param_convertors)
    return has_targets and (route.body_field is None or route.unique_id in SAMPLES)


def _call(matrix: Matrix, route: Any, method: str, persona: Persona, **extra: Any) -> Any:
    kwargs = SAMPLES[route.unique_id](matrix.world, persona) if route.unique_id in SAMPLES else {}
    return matrix.request(persona, method, fill_path(route, matrix.world, persona), **kwargs, **extra)


# --- the matrix ------------------------------------------------------------------------------------


def test_every_route_declares_its_permission(matrix: Matrix) -> None:
    """Deny by default: a route without a declaration or a path parameter without a visibility check
    fails here (and ``test_a_route_without_a_declaration_is_caught`` shows that it would)."""
    assert undeclared_routes(matrix.app) == [], "routes without a permission declaration"
    assert unchecked_path_params(matrix.app) == [], "path parameters without a visibility check (path_object)"
    assert len(ROUTES) >= 28


@pytest.mark.parametrize(
    ("operation_id", "method"), [(op, m) for op, m, _ in ROUTES], ids=[f"{op}-{m}" for op, m, _ in ROUTES]
)
def test_matrix(matrix: Matrix, operation_id: str, method: str) -> None:
    route = matrix.route(operation_id)
    decl = declaration(route)
    assert decl is not None, f"{route.path} has no permission declaration"
    missing = [p for p in route.param_convertors if p not in PATH_TARGETS]
    assert not missing, f"{route.path}: add {missing} to PATH_TARGETS (tests/<domain>/matrix_entries.py)"
    if route.body_field is not None:
        assert operation_id in SAMPLES, f"{operation_id} takes a body: add a sample request to SAMPLES"
    mismatches = []
    for persona in PERSONAS:
        resp = _call(matrix, route, method, persona)
        want = expected_status(decl, route, method, persona)
        if resp.status_code != want:
            mismatches.append(f"  {persona.key}: {resp.status_code}, expected {want}: {resp.text[:200]}")
        if resp.status_code >= 400:
            assert resp.headers["content-type"].startswith("application/problem+json"), resp.text
    assert not mismatches, f"{method} {route.path} ({decl.describe()}):\n" + "\n".join(mismatches)


# A few cells spelled out by hand, so that the oracle cannot drift from the issue unnoticed.
SPOT_CHECKS = [
    ("projects_get", "outsider", 404),
    ("projects_get", "supplier_b", 200),
    ("memberships_get", "supplier_b", 404),  # a member of another organisation
    ("memberships_get", "supplier_a", 200),
    ("memberships_update", "viewer", 403),
    ("memberships_update", "supplier_b", 404),  # not visible beats not allowed
    ("memberships_update", "admin", 200),
    ("memberships_update", "site_admin", 200),
    ("memberships_update", "reviewer_read_token", 403),
    ("projects_update", "reviewer", 403),
    ("audit_list_project_events", "supplier_a", 403),
    ("audit_list_project_events", "viewer", 403),
    ("audit_list_project_events", "reviewer", 200),
    ("audit_list_project_events", "outsider", 404),
    ("audit_list_project_events", "anonymous", 401),
    ("audit_list_events", "admin", 403),
    ("audit_list_events", "site_admin", 200),
    ("organisations_get", "supplier_b", 404),
    ("organisations_get", "supplier_a", 200),
    ("me_update", "reviewer_read_token", 403),
    ("me_update", "admin_rw_token", 200),
    ("tokens_create", "admin_rw_token", 403),
    ("tokens_create", "anonymous", 401),
    ("users_list", "admin", 403),
    ("auth_sign_in", "anonymous", 200),
    # replies (issue #19): the version's supplier and the reviewer reply; a viewer cannot
    ("reviews_comments_create", "supplier_a", 201),
    ("reviews_comments_create", "reviewer", 201),
    ("reviews_comments_create", "viewer", 403),
    ("reviews_comments_create", "supplier_b", 404),
    ("reviews_new_draft", "reviewer", 403),
    ("reviews_new_draft", "viewer", 403),
]


@pytest.mark.parametrize(("operation_id", "persona_key", "status"), SPOT_CHECKS)
def test_spot_checks(matrix: Matrix, operation_id: str, persona_key: str, status: int) -> None:
    route = matrix.route(operation_id)
    (method,) = route.methods - {"HEAD"}
    decl = declaration(route)
    assert decl is not None
    assert expected_status(decl, route, method, PERSONA[persona_key]) == status
    assert _call(matrix, route, method, PERSONA[persona_key]).status_code == status


def test_undefined_methods_are_405_and_never_run(matrix: Matrix) -> None:
    """Nothing can change or delete audit entries (or anything else not routed): PUT/PATCH/DELETE/POST
    answer 405, and so does a GET on a path without GET (an API path never falls into the web interface's
    fallback), with the path's methods in ``Allow``."""
    by_path: dict[str, set[str]] = {}
    for route in api_routes(matrix.app):
        by_path.setdefault(str(route.path), set()).update(route.methods)
    checked = 0
    for path, methods in by_path.items():
        route = next(r for r in api_routes(matrix.app) if r.path == path)
        if not all(p in PATH_TARGETS for p in route.param_convertors):
            continue
        for method in METHODS:
            if method in methods:
                continue
            for persona in (PERSONA["anonymous"], PERSONA["site_admin"]):
                resp = matrix.request(persona, method, fill_path(route, matrix.world, persona), json={})
                assert resp.status_code == 405, (method, path, persona.key)
                assert set(resp.headers["allow"].split(", ")) - {"HEAD"} == methods - {"HEAD"}
                checked += 1
    audit_paths = ["/api/v1/audit", f"/api/v1/projects/{matrix.world.demo.project_id}/audit"]
    for method in ("PUT", "PATCH", "DELETE", "POST"):
        for path in audit_paths:
            assert matrix.request(PERSONA["site_admin"], method, path, json={}).status_code == 405
            assert matrix.request(PERSONA["site_admin"], method, f"{path}/{uuid.uuid4()}").status_code == 404
    assert checked > 20


def test_state_changing_requests_with_the_cookie_need_the_csrf_token(matrix: Matrix) -> None:
    """For every state-changing, non-public route, a session persona that would succeed is refused with
    403 when it leaves out X-CSRF-Token. (Bearer tokens are exempt: tests/auth/test_sessions.py.)"""
    checked = 0
    for route in api_routes(matrix.app):
        decl = declaration(route)
        assert decl is not None
        for method in route.methods - SAFE:
            if route.unique_id == "auth_sign_in" or not _complete(route):
                continue  # sign-in: there is no session yet to bind a token to
            persona = next(
                p
                for p in PERSONAS
                if p.method == "session" and expected_status(decl, route, method, p) == success_status(route)
            )
            resp = _call(matrix, route, method, persona, csrf=False)
            assert resp.status_code == 403, (method, route.path, resp.text)
            assert resp.json()["type"].endswith("/csrf")
            checked += 1
    assert checked >= 12


def test_a_route_without_a_declaration_is_caught(settings: Settings) -> None:
    """What ``test_every_route_declares_its_permission`` asserts catches a new route that forgot its
    permission, and a path parameter nobody registered a visibility check for."""
    app = create_app(settings)
    bare = APIRouter()

    @bare.get("/api/v1/_forgotten")
    def forgotten() -> dict[str, str]:
        return {"oops": "no permission"}

    @bare.get("/api/v1/projects/{project_id}/gizmos/{gizmo_id}")
    def gizmo(
        project_id: uuid.UUID, gizmo_id: uuid.UUID, _: Any = Depends(require(Permission.EQUIPMENT_READ))
    ) -> dict[str, str]:
        return {"gizmo": str(gizmo_id)}

    app.include_router(bare)
    assert undeclared_routes(app) == ["GET /api/v1/_forgotten"]
    assert unchecked_path_params(app) == ["/api/v1/projects/{project_id}/gizmos/{gizmo_id}: {gizmo_id}"]
    app.state.db.dispose()


def test_an_unregistered_path_object_is_refused_at_run_time(app: FastAPI, client_as: Any, demo: Any) -> None:
    router = APIRouter()

    @router.get("/api/v1/projects/{project_id}/gizmos/{gizmo_id}")
    def gizmo(gizmo_id: uuid.UUID, _: Any = Depends(require(Permission.EQUIPMENT_READ))) -> dict[str, str]:
        return {"gizmo": str(gizmo_id)}

    app.router.routes.insert(0, router.routes[0])
    r = client_as("site_admin").get(f"/api/v1/projects/{demo.project_id}/gizmos/{uuid.uuid4()}")
    assert r.status_code == 404


def test_the_policy_table_says_what_the_issue_says() -> None:
    """Independent of the code that enforces it: the roles of issue 3, cell by cell."""
    s, r, v, a = (ROLE_PERMISSIONS[x] for x in (Role.SUPPLIER, Role.REVIEWER, Role.VIEWER, Role.ADMIN))
    reads = {p for p in Permission if p.value.endswith(":read")} - {Permission.AUDIT_READ}
    assert v == reads  # a viewer reads everything in the project, nothing more
    assert reads - {Permission.BUDGET_READ} <= s and reads <= r and reads <= a
    # issue 21: a budget combines every organisation's models, so no supplier reads it; system engineers
    # (reviewers) write the spacecraft configuration
    assert Permission.BUDGET_READ not in s and Permission.BUDGET_WRITE not in s
    assert (
        Permission.BUDGET_WRITE in r and Permission.BUDGET_WRITE not in v and Permission.BUDGET_WRITE not in a
    )
    for p in (Permission.EQUIPMENT_WRITE, Permission.MEASUREMENT_WRITE, Permission.MODEL_WRITE):
        assert p in s and p not in r and p not in v and p not in a  # suppliers edit their own data
    for p in (Permission.MODEL_REVIEW, Permission.REQUIREMENT_WRITE):
        assert p in r and p not in s and p not in v and p not in a  # reviewers review, own requirements
    for p in (Permission.PROJECT_MANAGE, Permission.MEMBERSHIP_MANAGE):
        assert p in a and p not in s and p not in r and p not in v  # admins manage project and members
    assert Permission.AUDIT_READ in r and Permission.AUDIT_READ in a
    assert Permission.AUDIT_READ not in s and Permission.AUDIT_READ not in v
