"""Personal API tokens: shown once, stored as a hash, listed without the secret, revocable; a read token
cannot write; revoked, expired and unknown tokens are refused; the secret never shows up again."""

from __future__ import annotations

import hashlib
import json
import logging
import uuid
from datetime import timedelta
from typing import Any

import pytest
import sqlalchemy as sa
from fastapi import FastAPI
from fastapi.testclient import TestClient

from dmhub.auth.models import ApiToken
from dmhub.core.logging import JsonFormatter

TOKENS = "/api/v1/me/tokens"


def bearer(app: FastAPI, secret: str) -> TestClient:
    return TestClient(app, base_url="http://127.0.0.1", headers={"Authorization": f"Bearer {secret}"})


def create(client: TestClient, **body: Any) -> dict[str, Any]:
    r = client.post(TOKENS, json={"name": "nightly compliance", **body})
    assert r.status_code == 201, r.text
    return dict(r.json())


def test_create_shows_the_secret_once_and_stores_only_its_hash(app: FastAPI, client_as: Any) -> None:
    c = client_as("reviewer")
    made = create(c, scope="read", expires_days=30)
    secret = made["secret"]
    assert secret.startswith("dmh_") and len(secret) >= 40
    assert made["prefix"] == secret[:12] and made["status"] == "active" and made["scope"] == "read"
    listed = c.get(TOKENS)
    assert listed.status_code == 200
    assert [t["id"] for t in listed.json()["items"]] == [made["id"]]
    assert "secret" not in listed.json()["items"][0] and secret not in listed.text
    with app.state.db.session() as s:
        row = s.get(ApiToken, uuid.UUID(made["id"]))
        assert row is not None
        assert row.token_hash == hashlib.sha256(secret.encode()).hexdigest()
        columns = [str(getattr(row, c.key)) for c in ApiToken.__table__.columns]
    assert not any(secret in value for value in columns)
    assert (row.expires_at - row.created_at) == timedelta(days=30)


def test_read_token_reads_but_cannot_write(app: FastAPI, client_as: Any, demo: Any) -> None:
    secret = create(client_as("admin"), scope="read")["secret"]
    pipeline = bearer(app, secret)
    assert pipeline.get("/api/v1/me").json()["email"] == demo.account("admin").email
    assert pipeline.get(f"/api/v1/projects/{demo.project_id}/members").status_code == 200
    for method, path, body in [
        ("PATCH", "/api/v1/me", {"display_name": "x"}),
        ("PATCH", f"/api/v1/projects/{demo.project_id}", {"description": "x"}),
        ("DELETE", f"{TOKENS}/{demo.user_ids['admin']}", None),
    ]:
        r = pipeline.request(method, path, json=body)
        assert r.status_code == 403 and "read" in r.json()["detail"], (method, path)


def test_read_write_token_writes(app: FastAPI, client_as: Any, demo: Any) -> None:
    secret = create(client_as("admin"), scope="read-write")["secret"]
    r = bearer(app, secret).patch(
        f"/api/v1/projects/{demo.project_id}", json={"description": "from a pipeline"}
    )
    assert r.status_code == 200 and r.json()["description"] == "from a pipeline"


def test_a_token_cannot_create_tokens(app: FastAPI, client_as: Any) -> None:
    secret = create(client_as("admin"), scope="read-write")["secret"]
    assert bearer(app, secret).post(TOKENS, json={"name": "child"}).status_code == 403


def test_revoked_token_is_refused(app: FastAPI, client_as: Any) -> None:
    c = client_as("viewer")
    made = create(c)
    pipeline = bearer(app, made["secret"])
    assert pipeline.get("/api/v1/me").status_code == 200
    assert c.delete(f"{TOKENS}/{made['id']}").status_code == 204
    r = pipeline.get("/api/v1/me")
    assert r.status_code == 401 and 'error="invalid_token"' in r.headers["www-authenticate"]
    assert c.delete(f"{TOKENS}/{made['id']}").status_code == 204  # idempotent
    (listed,) = c.get(TOKENS).json()["items"]
    assert listed["status"] == "revoked" and listed["revoked_at"]


def test_expired_token_is_refused(app: FastAPI, client_as: Any) -> None:
    c = client_as("viewer")
    made = create(c, expires_days=1)
    with app.state.db.session() as s:
        for row in s.scalars(sa.select(ApiToken)):
            row.expires_at -= timedelta(days=1, seconds=1)
    assert bearer(app, made["secret"]).get("/api/v1/me").status_code == 401
    assert c.get(TOKENS).json()["items"][0]["status"] == "expired"


@pytest.mark.parametrize(
    "authorization",
    ["Bearer dmh_" + "A" * 43, "Bearer not-a-dmhub-token", "Bearer ", "Basic dXNlcjpwYXNz", "dmh_abc"],
)
def test_unknown_or_malformed_tokens_are_refused(client: TestClient, authorization: str) -> None:
    r = client.get("/api/v1/me", headers={"Authorization": authorization})
    assert r.status_code == 401 and r.headers["content-type"].startswith("application/problem+json")


def test_a_token_of_an_inactive_account_is_refused(app: FastAPI, client_as: Any, demo: Any) -> None:
    secret = create(client_as("viewer"))["secret"]
    client_as("site_admin").patch(f"/api/v1/users/{demo.user_ids['viewer']}", json={"is_active": False})
    assert bearer(app, secret).get("/api/v1/me").status_code == 401


def test_someone_elses_token_cannot_be_revoked_or_seen(client_as: Any) -> None:
    mine = create(client_as("supplier_a"))
    other = client_as("supplier_b")
    assert other.delete(f"{TOKENS}/{mine['id']}").status_code == 404
    assert other.get(TOKENS).json()["items"] == []
    assert client_as("site_admin").delete(f"{TOKENS}/{mine['id']}").status_code == 404


def test_token_use_updates_last_used_at(app: FastAPI, client_as: Any) -> None:
    c = client_as("viewer")
    made = create(c)
    assert c.get(TOKENS).json()["items"][0]["last_used_at"] is None
    bearer(app, made["secret"]).get("/api/v1/me")
    assert c.get(TOKENS).json()["items"][0]["last_used_at"] is not None


def test_the_secret_never_appears_in_logs_or_later_responses(
    app: FastAPI, client_as: Any, caplog: pytest.LogCaptureFixture
) -> None:
    """Everything logged while a token is created, listed, used, audited and revoked — with SQL statement
    logging switched on too — is searched for the secret."""
    formatter = JsonFormatter()
    with caplog.at_level(logging.DEBUG):
        logging.getLogger("sqlalchemy.engine").setLevel(logging.INFO)  # statements and their parameters
        try:
            c = client_as("site_admin")
            created = c.post(TOKENS, json={"name": "pipeline", "scope": "read-write"})
            secret = created.json()["secret"]
            pipeline = bearer(app, secret)
            later = [
                c.get(TOKENS),
                pipeline.get("/api/v1/me"),
                pipeline.get(TOKENS),
                pipeline.patch("/api/v1/me", json={"display_name": "Sam"}),
                c.get("/api/v1/audit", params={"limit": 500}),
                pipeline.delete(f"{TOKENS}/{created.json()['id']}"),
                pipeline.get("/api/v1/me"),
                c.get("/api/v1/audit", params={"action": "token.*"}),
            ]
        finally:
            logging.getLogger("sqlalchemy.engine").setLevel(logging.WARNING)
    assert [r.status_code for r in later] == [200, 200, 200, 200, 200, 204, 401, 200]
    token_events = later[-1].json()["items"]
    assert {e["action"] for e in token_events} == {"token.created", "token.revoked"}
    for response in later:
        assert secret not in response.text and secret not in json.dumps(dict(response.headers))
    assert any("INSERT INTO api_tokens" in r.getMessage() for r in caplog.records)  # the logging was on
    for record in caplog.records:
        assert secret not in formatter.format(record), record.getMessage()
