"""Browser sessions: the cookie, CSRF, sign-out, idle and absolute expiry, password change."""

from __future__ import annotations

import hashlib
from datetime import timedelta
from typing import Any

import sqlalchemy as sa
from fastapi import FastAPI, Response
from fastapi.testclient import TestClient

from dmhub.auth.authentication import SESSION_COOKIE, set_session_cookie
from dmhub.auth.models import BrowserSession
from dmhub.core.config import Settings
from dmhub.core.sqltypes import utcnow

SIGN_IN = "/api/v1/auth/sign-in"


def sign_in(app: FastAPI, email: str, password: str) -> tuple[TestClient, Any]:
    c = TestClient(app, base_url="http://127.0.0.1")
    r = c.post(SIGN_IN, json={"email": email, "password": password})
    return c, r


def session_rows(app: FastAPI) -> list[BrowserSession]:
    with app.state.db.session() as s:
        return list(s.scalars(sa.select(BrowserSession)).all())


def shift_session(app: FastAPI, **deltas: timedelta) -> None:
    """Move every session's timestamps into the past (time travel without sleeping)."""
    with app.state.db.session() as s:
        for row in s.scalars(sa.select(BrowserSession)):
            for name, delta in deltas.items():
                setattr(row, name, getattr(row, name) - delta)


def test_sign_in_sets_an_httponly_samesite_cookie_and_returns_the_csrf_token(app: FastAPI, demo: Any) -> None:
    account = demo.account("reviewer")
    c, r = sign_in(app, account.email.upper(), account.password)  # emails are case-insensitive
    assert r.status_code == 200
    body = r.json()
    assert body["user"]["email"] == account.email and len(body["csrf_token"]) >= 40
    cookie = r.headers["set-cookie"]
    assert cookie.startswith(f"{SESSION_COOKIE}=")
    assert "HttpOnly" in cookie and "SameSite=lax" in cookie and "Path=/" in cookie
    assert "Secure" not in cookie  # plain http in development and test
    # the database keeps only the SHA-256 of the cookie's secret
    secret = r.cookies[SESSION_COOKIE]
    (row,) = session_rows(app)
    assert row.id == hashlib.sha256(secret.encode()).hexdigest() and row.id != secret
    assert row.client_ip == "testclient" and row.user_agent
    # GET /auth/session returns the same token, and the expiry times
    s = c.get("/api/v1/auth/session").json()
    assert s["csrf_token"] == body["csrf_token"]
    assert s["expires_at"] > s["idle_expires_at"] > s["created_at"]


def test_signing_in_again_ends_the_previous_session(app: FastAPI, client_as: Any, demo: Any) -> None:
    c = client_as("viewer")
    old = c.cookies[SESSION_COOKIE]
    account = demo.account("viewer")
    assert c.post(SIGN_IN, json={"email": account.email, "password": account.password}).status_code == 200
    assert c.cookies[SESSION_COOKIE] != old
    assert [r.id for r in session_rows(app)] == [
        hashlib.sha256(c.cookies[SESSION_COOKIE].encode()).hexdigest()
    ]


def test_the_cookie_is_secure_outside_development_and_test() -> None:
    response = Response()
    set_session_cookie(response, "s3cret", Settings(environment="production", secret_key="k" * 48))
    assert "Secure" in response.headers["set-cookie"]


def test_csrf_token_is_required_for_state_changes_with_the_cookie(client_as: Any) -> None:
    c = client_as("reviewer", csrf=False)
    token = c.get("/api/v1/auth/session").json()["csrf_token"]
    assert c.get("/api/v1/me").status_code == 200  # safe methods need no token
    no_token = c.patch("/api/v1/me", json={"display_name": "X"})
    assert no_token.status_code == 403 and no_token.json()["type"].endswith("/csrf")
    wrong = c.patch(
        "/api/v1/me",
        json={"display_name": "X"},
        headers={"X-CSRF-Token": token[:-1] + ("A" if token[-1] != "A" else "B")},
    )
    assert wrong.status_code == 403
    right = c.patch("/api/v1/me", json={"display_name": "Rei R."}, headers={"X-CSRF-Token": token})
    assert right.status_code == 200 and right.json()["display_name"] == "Rei R."


def test_another_sessions_csrf_token_does_not_work(client_as: Any) -> None:
    mine = client_as("reviewer", csrf=False)
    other = client_as("viewer")
    r = mine.patch(
        "/api/v1/me", json={"display_name": "X"}, headers={"X-CSRF-Token": other.headers["X-CSRF-Token"]}
    )
    assert r.status_code == 403


def test_bearer_tokens_are_exempt_from_csrf(bearer_as: Any) -> None:
    r = bearer_as("reviewer", "read-write").patch("/api/v1/me", json={"display_name": "Pipeline"})
    assert r.status_code == 200


def test_sign_out_ends_the_session(app: FastAPI, client_as: Any) -> None:
    c = client_as("viewer")
    stolen_cookie = c.cookies[SESSION_COOKIE]
    r = c.post("/api/v1/auth/sign-out")
    assert r.status_code == 204
    assert f'{SESSION_COOKIE}=""' in r.headers["set-cookie"] and "Max-Age=0" in r.headers["set-cookie"]
    assert session_rows(app) == []
    replay = TestClient(app, base_url="http://127.0.0.1", cookies={SESSION_COOKIE: stolen_cookie})
    assert replay.get("/api/v1/me").status_code == 401  # the old cookie is worthless
    assert c.post("/api/v1/auth/sign-out").status_code == 204  # idempotent, also when signed out


def test_sign_out_needs_the_csrf_token(client_as: Any) -> None:
    c = client_as("viewer", csrf=False)
    assert c.post("/api/v1/auth/sign-out").status_code == 403
    assert c.get("/api/v1/me").status_code == 200


def test_idle_expiry(app: FastAPI, client_as: Any, settings: Settings) -> None:
    c = client_as("viewer")
    shift_session(app, last_seen_at=timedelta(minutes=settings.session_idle_minutes - 1))
    assert c.get("/api/v1/me").status_code == 200  # still within the idle time: and the use renews it
    shift_session(app, last_seen_at=timedelta(minutes=settings.session_idle_minutes - 1))
    assert c.get("/api/v1/me").status_code == 200
    shift_session(app, last_seen_at=timedelta(minutes=settings.session_idle_minutes + 1))
    r = c.get("/api/v1/me")
    assert r.status_code == 401 and r.headers["www-authenticate"].startswith("Bearer")


def test_absolute_expiry_even_when_in_use(app: FastAPI, client_as: Any, settings: Settings) -> None:
    c = client_as("viewer")
    hours = timedelta(hours=settings.session_absolute_hours)
    shift_session(app, created_at=hours, expires_at=hours)  # at the absolute end; last seen just now
    assert c.get("/api/v1/me").status_code == 401
    assert len(session_rows(app)) == 1
    client_as("reviewer")  # any sign-in sweeps ended sessions away
    (row,) = session_rows(app)
    assert row.user.email == "reviewer@demo.example"


def test_use_renews_last_seen_at_at_most_once_a_minute(app: FastAPI, client_as: Any) -> None:
    c = client_as("viewer")
    shift_session(app, last_seen_at=timedelta(minutes=5))
    before = utcnow()
    c.get("/api/v1/me")
    (row,) = session_rows(app)
    assert row.last_seen_at >= before - timedelta(seconds=1)
    seen = row.last_seen_at
    c.get("/api/v1/me")
    assert session_rows(app)[0].last_seen_at == seen


def test_password_change_reauthenticates_and_ends_the_other_sessions(
    app: FastAPI, client_as: Any, demo: Any
) -> None:
    account = demo.account("supplier_a")
    laptop, phone = client_as("supplier_a"), client_as("supplier_a")
    assert len(session_rows(app)) == 2
    wrong = laptop.post(
        "/api/v1/auth/password", json={"current_password": "not-my-password", "new_password": "x" * 12}
    )
    assert wrong.status_code == 403
    short = laptop.post(
        "/api/v1/auth/password", json={"current_password": account.password, "new_password": "short"}
    )
    assert short.status_code == 422 and short.json()["errors"][0]["loc"] == ["body", "new_password"]
    assert "short" not in short.text  # the rejected value is not echoed
    same = laptop.post(
        "/api/v1/auth/password", json={"current_password": account.password, "new_password": account.password}
    )
    assert same.status_code == 422
    ok = laptop.post(
        "/api/v1/auth/password",
        json={"current_password": account.password, "new_password": "a brand new passphrase"},
    )
    assert ok.status_code == 204
    assert laptop.get("/api/v1/me").status_code == 200  # this session lives on
    assert phone.get("/api/v1/me").status_code == 401  # the others ended
    assert len(session_rows(app)) == 1
    assert sign_in(app, account.email, account.password)[1].status_code == 401
    assert sign_in(app, account.email, "a brand new passphrase")[1].status_code == 200


def test_password_change_and_the_session_need_a_browser_session(bearer_as: Any, demo: Any) -> None:
    pipeline = bearer_as("supplier_a", "read-write")
    body = {"current_password": demo.account("supplier_a").password, "new_password": "a brand new passphrase"}
    assert pipeline.post("/api/v1/auth/password", json=body).status_code == 403
    assert pipeline.get("/api/v1/auth/session").status_code == 403


def test_anonymous_session_is_401(client: TestClient) -> None:
    r = client.get("/api/v1/auth/session")
    assert r.status_code == 401 and r.headers["content-type"].startswith("application/problem+json")
    garbage = TestClient(client.app, base_url="http://127.0.0.1", cookies={SESSION_COOKIE: "forged"})
    assert garbage.get("/api/v1/me").status_code == 401


def test_deactivating_an_account_ends_its_sessions(app: FastAPI, client_as: Any, demo: Any) -> None:
    victim = client_as("viewer")
    admin = client_as("site_admin")
    r = admin.patch(f"/api/v1/users/{demo.user_ids['viewer']}", json={"is_active": False})
    assert r.status_code == 200 and r.json()["is_active"] is False
    assert victim.get("/api/v1/me").status_code == 401
    account = demo.account("viewer")
    assert sign_in(app, account.email, account.password)[1].status_code == 401
    assert (
        admin.patch(f"/api/v1/users/{demo.user_ids['site_admin']}", json={"is_active": False}).status_code
        == 409
    )


def test_sign_out_documents_its_credentials_as_optional(client: Any) -> None:
    """Issue #15 (fuzzing): sign-out answers 204 without credentials (a no-op), so its OpenAPI security
    must include the empty requirement; every other operation that declares security refuses anonymous
    callers (tests/test_permissions_matrix.py)."""
    spec = client.get("/api/v1/openapi.json").json()
    security = spec["paths"]["/api/v1/auth/sign-out"]["post"]["security"]
    assert {} in security and {"HTTPBearer": []} in security and {"APIKeyCookie": []} in security
    optional = [
        f"{method.upper()} {path}"
        for path, operations in spec["paths"].items()
        for method, operation in operations.items()
        if {} in operation.get("security", [])
    ]
    assert optional == ["POST /api/v1/auth/sign-out"]
    assert client.post("/api/v1/auth/sign-out").status_code == 204
