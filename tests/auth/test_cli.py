"""`dmhub user create` and `dmhub token create`, run in-process against the test database."""

from __future__ import annotations

import io
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from dmhub import cli
from dmhub.core.config import get_settings


@pytest.fixture
def dmhub(
    app: FastAPI, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> Iterator[Callable[..., Any]]:
    """Run ``dmhub …`` with the test database; returns (exit code, stdout, stderr)."""
    monkeypatch.setenv("DMHUB_DATABASE_URL", app.state.settings.database_url)
    monkeypatch.setenv("DMHUB_ENVIRONMENT", "test")

    def run(*argv: str, stdin: str = "") -> tuple[int, str, str]:
        monkeypatch.setattr("sys.stdin", io.StringIO(stdin))
        get_settings.cache_clear()
        capsys.readouterr()
        code = cli.main(list(argv))
        out, err = capsys.readouterr()
        return code, out, err

    yield run
    get_settings.cache_clear()


def sign_in(app: FastAPI, email: str, password: str) -> int:
    c = TestClient(app, base_url="http://127.0.0.1")
    return c.post("/api/v1/auth/sign-in", json={"email": email, "password": password}).status_code


def test_user_create_with_password_from_stdin(app: FastAPI, dmhub: Callable[..., Any]) -> None:
    code, out, _ = dmhub(
        "user",
        "create",
        "--email",
        "First.Admin@Example.org",
        "--name",
        "First Admin",
        "--password-stdin",
        "--site-admin",
        stdin="first-admin-password\n",
    )
    assert code == 0 and "created first.admin@example.org (site administrator)" in out
    assert sign_in(app, "first.admin@example.org", "first-admin-password") == 200
    code, _, err = dmhub("user", "create", "--email", "first.admin@example.org", "--name", "Again", stdin="")
    assert code == 1 and "already exists" in err


def test_user_create_refuses_a_short_password_or_a_bad_email(dmhub: Callable[..., Any]) -> None:
    code, _, err = dmhub(
        "user", "create", "--email", "a@example.org", "--name", "A", "--password-stdin", stdin="short\n"
    )
    assert code == 1 and "12" in err
    code, _, err = dmhub("user", "create", "--email", "not-an-email", "--name", "A", stdin="")
    assert code == 1 and "not an email address" in err


def test_user_without_password_cannot_sign_in(app: FastAPI, dmhub: Callable[..., Any]) -> None:
    code, out, _ = dmhub("user", "create", "--email", "pipeline@example.org", "--name", "Pipeline", stdin="")
    assert code == 0 and "API tokens only" in out
    assert sign_in(app, "pipeline@example.org", "") in (401, 422)


def test_token_create_prints_the_secret_once_on_stdout(app: FastAPI, dmhub: Callable[..., Any]) -> None:
    dmhub("user", "create", "--email", "pipeline@example.org", "--name", "Pipeline", stdin="")
    code, out, err = dmhub(
        "token",
        "create",
        "--email",
        "pipeline@example.org",
        "--name",
        "nightly",
        "--scope",
        "read",
        "--expires-days",
        "7",
    )
    assert code == 0
    secret = out.strip()
    assert secret.startswith("dmh_") and "\n" not in secret
    assert "scope read" in err and "shown once" in err and secret not in err
    c = TestClient(app, base_url="http://127.0.0.1", headers={"Authorization": f"Bearer {secret}"})
    assert c.get("/api/v1/me").json()["email"] == "pipeline@example.org"
    assert c.patch("/api/v1/me", json={"display_name": "x"}).status_code == 403  # a read token
    listed = c.get("/api/v1/me/tokens").json()
    assert [t["name"] for t in listed] == ["nightly"] and secret not in str(listed)


def test_token_create_for_an_unknown_account_fails(dmhub: Callable[..., Any]) -> None:
    code, out, err = dmhub("token", "create", "--email", "ghost@example.org", "--name", "x")
    assert code == 1 and out == "" and "no active account" in err


def test_token_create_bounds_the_expiry(dmhub: Callable[..., Any]) -> None:
    with pytest.raises(SystemExit):
        dmhub("token", "create", "--email", "a@example.org", "--name", "x", "--expires-days", "1000")
