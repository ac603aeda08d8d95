"""Sign-in: one generic answer for unknown account / wrong password / disabled account, throttling of
failures per account and per client address (kept in the database, so it holds across processes), and
an audit record of every failure although the failing request rolls back."""

from __future__ import annotations

from datetime import timedelta
from typing import Any

import sqlalchemy as sa
from fastapi import FastAPI
from fastapi.testclient import TestClient

from dmhub.audit.models import AuditEvent
from dmhub.auth.models import SigninFailure
from dmhub.auth.service import SIGNIN_REFUSED
from dmhub.core.config import Settings
from dmhub.main import create_app

SIGN_IN = "/api/v1/auth/sign-in"


def attempt(app: FastAPI, email: str, password: str, ip: str = "198.51.100.7") -> Any:
    with TestClient(app, base_url="http://127.0.0.1", client=(ip, 50000)) as c:
        return c.post(SIGN_IN, json={"email": email, "password": password})


def comparable(resp: Any) -> tuple[int, dict[str, Any]]:
    body = dict(resp.json())
    body.pop("request_id")
    return resp.status_code, body


def audit_actions(app: FastAPI) -> list[tuple[str, dict[str, Any]]]:
    with app.state.db.session() as s:
        rows = s.scalars(sa.select(AuditEvent).order_by(AuditEvent.occurred_at)).all()
        return [(e.action, e.details) for e in rows if e.action.startswith("auth.")]


def test_the_same_answer_for_unknown_account_wrong_password_and_disabled_account(
    app: FastAPI, demo: Any, client_as: Any
) -> None:
    account = demo.account("viewer")
    unknown = attempt(app, "nobody@demo.example", "whatever-password", ip="198.51.100.1")
    wrong = attempt(app, account.email, "not-the-password", ip="198.51.100.2")
    client_as("site_admin").patch(f"/api/v1/users/{demo.user_ids['reviewer']}", json={"is_active": False})
    disabled = attempt(
        app, demo.account("reviewer").email, demo.account("reviewer").password, ip="198.51.100.3"
    )
    assert comparable(unknown) == comparable(wrong) == comparable(disabled)
    assert unknown.status_code == 401 and unknown.json()["detail"] == SIGNIN_REFUSED
    assert "set-cookie" not in unknown.headers
    assert attempt(app, account.email, account.password).status_code == 200


def test_many_bad_tries_are_throttled_per_account(app: FastAPI, demo: Any, settings: Settings) -> None:
    account = demo.account("supplier_a")
    limit = settings.signin_max_failures
    statuses = [
        attempt(app, account.email, f"guess-{i}", ip=f"203.0.113.{i}").status_code for i in range(limit)
    ]
    assert statuses == [401] * limit
    # from now on even the right password is refused, from any address, with the same message
    for i, password in enumerate(["guess-again", account.password]):
        r = attempt(app, account.email, password, ip=f"192.0.2.{i}")
        assert r.status_code == 429
        assert r.json()["detail"] == SIGNIN_REFUSED
        retry_after = int(r.headers["retry-after"])
        assert 0 < retry_after <= settings.signin_window_minutes * 60
    # other accounts are not affected
    other = demo.account("supplier_b")
    assert attempt(app, other.email, other.password).status_code == 200
    # throttled attempts are audited, but do not extend the lock-out
    with app.state.db.session() as s:
        assert s.scalar(sa.select(sa.func.count()).select_from(SigninFailure)) == 2 * limit
    reasons = [d["reason"] for a, d in audit_actions(app) if a == "auth.signin_failed"]
    assert reasons == ["wrong_password"] * limit + ["throttled"] * 2


def test_an_unknown_email_is_throttled_exactly_like_a_real_one(
    app: FastAPI, demo: Any, settings: Settings
) -> None:
    """So a 429 says nothing about whether an account exists."""
    answers = {}
    for email in ("ghost@demo.example", demo.account("viewer").email):
        seq = [
            attempt(app, email, "bad-password", ip=f"203.0.113.{i}")
            for i in range(settings.signin_max_failures + 1)
        ]
        answers[email] = [comparable(r) for r in seq]
    ghost, real = answers.values()
    assert ghost == real
    assert [s for s, _ in ghost] == [401] * settings.signin_max_failures + [429]


def test_many_bad_tries_are_throttled_per_client_address(app: FastAPI, demo: Any, settings: Settings) -> None:
    limited = create_app(settings.model_copy(update={"signin_max_failures_per_address": 8}))
    for i in range(8):  # a password spray: one try per account, all from one address
        assert attempt(limited, f"user{i}@demo.example", "Winter2026!", ip="192.0.2.99").status_code == 401
    account = demo.account("admin")
    assert attempt(limited, account.email, account.password, ip="192.0.2.99").status_code == 429
    assert attempt(limited, account.email, account.password, ip="192.0.2.100").status_code == 200


def test_the_throttle_is_shared_by_processes_through_the_database(
    app: FastAPI, demo: Any, settings: Settings
) -> None:
    account = demo.account("reviewer")
    for i in range(settings.signin_max_failures):
        assert attempt(app, account.email, f"wrong-{i}", ip=f"203.0.113.{i}").status_code == 401
    second_process = create_app(settings)  # its own engine and connection pool, the same database
    assert attempt(second_process, account.email, account.password).status_code == 429
    second_process.state.db.dispose()


def test_the_window_slides_and_success_clears_the_account_counter(
    app: FastAPI, demo: Any, settings: Settings
) -> None:
    account = demo.account("viewer")
    for i in range(settings.signin_max_failures):
        attempt(app, account.email, f"wrong-{i}", ip=f"203.0.113.{i}")
    assert attempt(app, account.email, account.password).status_code == 429
    with app.state.db.session() as s:  # the window passes
        for row in s.scalars(sa.select(SigninFailure)):
            row.occurred_at -= timedelta(minutes=settings.signin_window_minutes, seconds=1)
    assert attempt(app, account.email, account.password).status_code == 200
    for i in range(settings.signin_max_failures - 1):
        attempt(app, account.email, f"wrong-{i}", ip=f"203.0.113.{i}")
    assert attempt(app, account.email, account.password).status_code == 200  # clears the account's count
    for i in range(settings.signin_max_failures - 1):
        assert attempt(app, account.email, f"wrong-{i}", ip=f"203.0.113.{i}").status_code == 401


def test_failures_are_audited_although_the_request_fails(app: FastAPI, demo: Any) -> None:
    account = demo.account("viewer")
    attempt(app, account.email, "wrong-password", ip="198.51.100.23")
    attempt(app, "ghost@demo.example", "wrong-password", ip="198.51.100.24")
    attempt(app, account.email, account.password, ip="198.51.100.25")
    with app.state.db.session() as s:
        events = s.scalars(
            sa.select(AuditEvent).where(AuditEvent.action.like("auth.%")).order_by(AuditEvent.occurred_at)
        ).all()
        seen = [(e.action, e.actor_email, e.client_ip, e.details.get("reason")) for e in events]
    assert seen == [
        ("auth.signin_failed", account.email, "198.51.100.23", "wrong_password"),
        ("auth.signin_failed", None, "198.51.100.24", "unknown_account"),  # the typed email is not kept
        ("auth.signin", account.email, "198.51.100.25", None),
    ]
    with app.state.db.session() as s:  # nor is it in the throttle table: only hashes
        keys = s.scalars(sa.select(SigninFailure.key)).all()
    assert keys and all(len(k) == 64 and "ghost" not in k for k in keys)


def test_malformed_sign_in_is_a_422_problem(client: TestClient) -> None:
    r = client.post(SIGN_IN, json={"email": "x@demo.example"})
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "password"]
