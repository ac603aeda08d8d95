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
    assert code == 2 and "already exists" in err


def test_user_create_refuses_a_short_password_or_a_bad_email(dmhub: Callable[..., Any]) -> None:
    code, _, err = dmhub(
        "user", "create", "--email", "a@example.org", "--name", "A", "--password-stdin", stdin="short\n"
    )
    assert code == 2 and "12" in err
    code, _, err = dmhub("user", "create", "--email", "not-an-email", "--name", "A", stdin="")
    assert code == 2 and "not an email address" in err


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
    listed = c.get("/api/v1/me/tokens").json()["items"]
    assert [t["name"] for t in listed] == ["nightly"] and secret not in str(listed)


def test_token_create_for_an_unknown_account_fails(dmhub: Callable[..., Any]) -> None:
    code, out, err = dmhub("token", "create", "--email", "ghost@example.org", "--name", "x")
    assert code == 2 and out == "" and "no active account" in err


def test_token_create_bounds_the_expiry(dmhub: Callable[..., Any]) -> None:
    with pytest.raises(SystemExit):
        dmhub("token", "create", "--email", "a@example.org", "--name", "x", "--expires-days", "1000")


# --- administration: list, deactivate/activate, reset-password, token list/revoke, memberships ---------


def audit_rows(app: FastAPI, action: str) -> list[Any]:
    import sqlalchemy as sa

    from dmhub.audit.models import AuditEvent

    with app.state.db.session() as session:
        rows = session.scalars(
            sa.select(AuditEvent).where(AuditEvent.action == action).order_by(AuditEvent.occurred_at)
        ).all()
        session.expunge_all()
        return list(rows)


def test_user_list_shows_every_account_and_no_secret(demo: Any, dmhub: Callable[..., Any]) -> None:
    code, out, err = dmhub("user", "list")
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0].split() == ["EMAIL", "NAME", "ACTIVE", "SITE-ADMIN", "PASSWORD", "CREATED"]
    assert lines[-1] == f"{len(demo.accounts)} account(s)"
    for account in demo.accounts:
        row = next(line for line in lines if line.startswith(account.email + " "))
        assert account.password not in out
        assert ("yes" if account.key == "site_admin" else "no") in row.split()[-5:-3]


def test_deactivate_refuses_sign_in_and_tokens_then_activate(
    app: FastAPI, demo: Any, dmhub: Callable[..., Any]
) -> None:
    viewer = demo.account("viewer")
    code, secret, _ = dmhub("token", "create", "--email", viewer.email, "--name", "ci")
    secret = secret.strip()
    assert sign_in(app, viewer.email, viewer.password) == 200

    code, out, _ = dmhub("user", "deactivate", viewer.email.upper())  # emails are matched normalised
    assert code == 0 and out.strip().startswith(f"{viewer.email} is now deactivated")
    assert sign_in(app, viewer.email, viewer.password) == 401
    c = TestClient(app, base_url="http://127.0.0.1", headers={"Authorization": f"Bearer {secret}"})
    assert c.get("/api/v1/me").status_code == 401
    code, out, _ = dmhub("user", "deactivate", viewer.email)
    assert code == 0 and "was already deactivated" in out

    code, out, _ = dmhub("user", "activate", viewer.email)
    assert code == 0 and out.strip() == f"{viewer.email} is now active"
    assert sign_in(app, viewer.email, viewer.password) == 200
    events = audit_rows(app, "user.updated")
    assert [e.details.get("is_active") for e in events] == [False, True]  # the no-op is not audited
    assert {e.auth_method for e in events} == {"cli"} and events[0].actor_user_id is None
    assert events[0].user_agent.startswith("dmhub cli (os user ")
    assert events[0].details["sessions_ended"] >= 1


def test_reset_password_from_stdin(app: FastAPI, demo: Any, dmhub: Callable[..., Any]) -> None:
    reviewer = demo.account("reviewer")
    code, out, err = dmhub(
        "user", "reset-password", reviewer.email, "--password-stdin", stdin="a-brand-new-password\n"
    )
    assert (
        code == 0 and out.strip() == f"new password set for {reviewer.email}; its browser sessions were ended"
    )
    assert "a-brand-new-password" not in out + err
    assert sign_in(app, reviewer.email, reviewer.password) == 401
    assert sign_in(app, reviewer.email, "a-brand-new-password") == 200
    [event] = audit_rows(app, "user.updated")
    assert "password_reset" in event.details and event.auth_method == "cli"  # (its value is redacted)
    assert "a-brand-new-password" not in str(event.details)

    code, out, err = dmhub("user", "reset-password", reviewer.email, "--password-stdin", stdin="short\n")
    assert code == 2 and out == "" and "12" in err and "Traceback" not in err
    code, _, err = dmhub("user", "reset-password", reviewer.email, "--password-stdin", stdin="\n")
    assert code == 2 and "no password given" in err
    assert sign_in(app, reviewer.email, "a-brand-new-password") == 200  # the refusals changed nothing


def test_token_list_and_revoke(app: FastAPI, demo: Any, dmhub: Callable[..., Any]) -> None:
    a, b = demo.account("supplier_a"), demo.account("supplier_b")
    _, secret_a, _ = dmhub("token", "create", "--email", a.email, "--name", "nightly", "--scope", "read")
    dmhub("token", "create", "--email", b.email, "--name", "other")
    secret_a = secret_a.strip()

    code, out, _ = dmhub("token", "list")
    assert code == 0 and out.splitlines()[-1] == "2 token(s)"
    assert secret_a not in out
    code, out, _ = dmhub("token", "list", "--email", a.email)
    header, row, total = out.splitlines()
    assert header.split()[:4] == ["ID", "OWNER", "NAME", "SCOPE"] and total == "1 token(s)"
    token_id, owner, name, scope, prefix, status = row.split()[:6]
    assert (owner, name, scope, status) == (a.email, "nightly", "read", "active")
    assert secret_a.startswith(prefix.rstrip("…"))

    code, out, _ = dmhub("token", "revoke", token_id)
    assert code == 0 and out.strip() == f"token 'nightly' of {a.email} revoked"
    c = TestClient(app, base_url="http://127.0.0.1", headers={"Authorization": f"Bearer {secret_a}"})
    assert c.get("/api/v1/me").status_code == 401
    assert "revoked" in dmhub("token", "list", "--email", a.email)[1]
    code, out, _ = dmhub("token", "revoke", token_id)
    assert code == 0 and "was already revoked" in out
    [event] = audit_rows(app, "token.revoked")
    assert event.object_id == token_id and event.auth_method == "cli"
    assert event.details == {"name": "nightly", "owner": a.email}

    code, out, err = dmhub("token", "revoke", "not-a-uuid")
    assert code == 2 and "is not a token id" in err and "Traceback" not in err
    code, _, err = dmhub("token", "revoke", "00000000-0000-0000-0000-000000000000")
    assert code == 2 and "was not found" in err
    code, _, err = dmhub("token", "list", "--email", "ghost@example.org")
    assert code == 2 and "account ghost@example.org was not found" in err


def test_membership_add_list_remove(app: FastAPI, demo: Any, dmhub: Callable[..., Any]) -> None:
    dmhub("user", "create", "--email", "new.engineer@example.org", "--name", "New Engineer", stdin="")
    code, out, _ = dmhub(
        "membership",
        "add",
        "--email",
        "new.engineer@example.org",
        "--project",
        "DEMO-SAT",
        "--role",
        "reviewer",
    )
    assert code == 0 and out.strip() == "new.engineer@example.org is now reviewer in DEMO-SAT"
    code, out, _ = dmhub("membership", "list", "--email", "new.engineer@example.org")
    assert code == 0 and out.splitlines()[1].split() == [
        "DEMO-SAT",
        "new.engineer@example.org",
        "reviewer",
        "-",
    ]
    code, out, _ = dmhub("membership", "list", "--project", str(demo.project_id))  # by id too
    assert code == 0 and "new.engineer@example.org" in out
    assert out.splitlines()[-1] == f"{len(out.splitlines()) - 2} membership(s)"

    code, _, err = dmhub(
        "membership",
        "add",
        "--email",
        "new.engineer@example.org",
        "--project",
        "DEMO-SAT",
        "--role",
        "viewer",
    )
    assert code == 2 and "already a member of this project (as reviewer)" in err
    code, _, err = dmhub(
        "membership", "add", "--email", "new.engineer@example.org", "--project", "NOPE", "--role", "viewer"
    )
    assert code == 2 and "no project named 'NOPE'" in err
    dmhub("user", "create", "--email", "wheel.tester@example.org", "--name", "Tester", stdin="")
    code, _, err = dmhub(
        "membership",
        "add",
        "--email",
        "wheel.tester@example.org",
        "--project",
        "DEMO-SAT",
        "--role",
        "supplier",
    )
    assert code == 2 and "give organisation_id" in err  # the service's own message
    code, out, _ = dmhub(
        "membership", "add", "--email", "wheel.tester@example.org", "--project", "DEMO-SAT",
        "--role", "supplier", "--organisation", "Aster Wheels Ltd",
    )  # fmt: skip
    assert (
        code == 0
        and out.strip() == "wheel.tester@example.org is now supplier for Aster Wheels Ltd in DEMO-SAT"
    )

    code, out, _ = dmhub(
        "membership", "remove", "--email", "new.engineer@example.org", "--project", "DEMO-SAT"
    )
    assert code == 0 and out.strip() == "new.engineer@example.org (reviewer) removed from DEMO-SAT"
    code, _, err = dmhub(
        "membership", "remove", "--email", "new.engineer@example.org", "--project", "DEMO-SAT"
    )
    assert code == 2 and "is not a member of DEMO-SAT" in err
    created = audit_rows(app, "membership.created")
    created = [e for e in created if e.auth_method == "cli"]
    assert [e.details["user"] for e in created] == ["new.engineer@example.org", "wheel.tester@example.org"]
    assert created[1].details["organisation"] == "Aster Wheels Ltd"
    assert created[0].project_id == demo.project_id
    [deleted] = audit_rows(app, "membership.deleted")
    assert deleted.auth_method == "cli" and deleted.details == {
        "user": "new.engineer@example.org",
        "role": "reviewer",
    }


def test_removing_the_last_project_admin_is_refused(demo: Any, dmhub: Callable[..., Any]) -> None:
    admin = demo.account("admin")
    code, out, err = dmhub("membership", "remove", "--email", admin.email, "--project", "DEMO-SAT")
    assert code == 2 and out == "" and "last admin" in err


def test_a_database_error_is_one_line_not_a_traceback(
    dmhub: Callable[..., Any], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("DMHUB_DATABASE_URL", "postgresql://dmhub@127.0.0.1:1/dmhub")
    code, out, err = dmhub("user", "list")
    assert code == 2 and out == ""
    assert err.startswith("dmhub user list: database error (OperationalError)") and "Traceback" not in err
