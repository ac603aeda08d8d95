"""Passwords are never stored or logged in clear: every row of every table and every log record (with SQL
statement logging on) is searched for them after accounts are created, signed in, and passwords changed
and reset through the API and the CLI."""

from __future__ import annotations

import io
import json
import logging
from typing import Any

import pytest
import sqlalchemy as sa
from fastapi import FastAPI
from fastapi.testclient import TestClient

from dmhub.core.db import Base
from dmhub.core.logging import JsonFormatter
from dmhub.models import import_all_models

CREATED = "created-by-admin-pw"
CHANGED = "changed-by-owner-pw"
RESET = "reset-by-admin-pw-1"
TYPO = "typo-in-sign-in-pw"
CLI = "made-on-the-command-line"


def dump_database(app: FastAPI) -> str:
    import_all_models()
    parts = []
    with app.state.db.engine.connect() as conn:
        for table in Base.metadata.sorted_tables:
            for row in conn.execute(sa.select(table)):
                parts.append(json.dumps([str(v) for v in row]))
    return "\n".join(parts)


def test_passwords_are_never_stored_or_logged_in_clear(
    app: FastAPI, client_as: Any, caplog: pytest.LogCaptureFixture, monkeypatch: pytest.MonkeyPatch
) -> None:
    from dmhub import cli
    from dmhub.core.config import get_settings

    with caplog.at_level(logging.DEBUG):
        logging.getLogger("sqlalchemy.engine").setLevel(logging.INFO)
        try:
            admin = client_as("site_admin")
            r = admin.post(
                "/api/v1/users",
                json={"email": "eve@demo.example", "display_name": "Eve", "password": CREATED},
            )
            assert r.status_code == 201
            user_id = r.json()["id"]
            eve = TestClient(app, base_url="http://127.0.0.1")
            assert (
                eve.post(
                    "/api/v1/auth/sign-in", json={"email": "eve@demo.example", "password": TYPO}
                ).status_code
                == 401
            )
            signed = eve.post("/api/v1/auth/sign-in", json={"email": "eve@demo.example", "password": CREATED})
            eve.headers["X-CSRF-Token"] = signed.json()["csrf_token"]
            r = eve.post("/api/v1/auth/password", json={"current_password": CREATED, "new_password": CHANGED})
            assert r.status_code == 204
            assert admin.patch(f"/api/v1/users/{user_id}", json={"password": RESET}).status_code == 200
            # and one through `dmhub user create --password-stdin`
            monkeypatch.setenv("DMHUB_DATABASE_URL", app.state.settings.database_url)
            monkeypatch.setattr("sys.stdin", io.StringIO(CLI + "\n"))
            get_settings.cache_clear()
            try:
                assert (
                    cli.main(
                        ["user", "create", "--email", "cli@demo.example", "--name", "C", "--password-stdin"]
                    )
                    == 0
                )
            finally:
                get_settings.cache_clear()
        finally:
            logging.getLogger("sqlalchemy.engine").setLevel(logging.WARNING)
    dump = dump_database(app)
    assert "$argon2id$" in dump  # the hashes are there ...
    formatter = JsonFormatter()
    logged = "\n".join(formatter.format(r) for r in caplog.records)
    assert "INSERT INTO users" in logged  # SQL logging was really on
    for password in (CREATED, CHANGED, RESET, TYPO, CLI):
        assert password not in dump, password  # ... the passwords are not
        assert password not in logged, password
