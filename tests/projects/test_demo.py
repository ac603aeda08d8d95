"""`dmhub demo`: the demo project, two suppliers, the integrator and one login per role; idempotent."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import sqlalchemy as sa
from fastapi import FastAPI
from fastapi.testclient import TestClient

from dmhub.audit.models import AuditEvent
from dmhub.demo.service import ACCOUNTS, load_demo
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion


def count(app: FastAPI, table: Any) -> int:
    with app.state.db.session() as s:
        return int(s.scalar(sa.select(sa.func.count()).select_from(table)) or 0)


def test_every_demo_login_works_with_its_role(app: FastAPI, demo: Any) -> None:
    assert demo.changes > 0
    roles = {}
    for account in demo.accounts:
        c = TestClient(app, base_url="http://127.0.0.1")
        r = c.post("/api/v1/auth/sign-in", json={"email": account.email, "password": account.password})
        assert r.status_code == 200, account.email
        me = c.get("/api/v1/me").json()
        roles[account.key] = (
            me["is_site_admin"],
            [(m["role"], m["organisation_name"]) for m in me["memberships"]],
        )
    assert roles == {
        "site_admin": (True, []),
        "admin": (False, [("admin", "Meridian Space Systems")]),
        "reviewer": (False, [("reviewer", "Meridian Space Systems")]),
        "viewer": (False, [("viewer", "Meridian Space Systems")]),
        "supplier_a": (False, [("supplier", "Aster Wheels Ltd")]),
        "supplier_b": (False, [("supplier", "Borealis Cryogenics")]),
    }


def test_loading_twice_changes_nothing(app: FastAPI, demo: Any) -> None:
    audit_rows = count(app, AuditEvent)
    with app.state.db.session() as s:
        again = load_demo(s, settings=app.state.settings)
    assert again.changes == 0
    assert (again.project_id, again.organisation_ids, again.user_ids) == (
        demo.project_id,
        demo.organisation_ids,
        demo.user_ids,
    )
    assert count(app, AuditEvent) == audit_rows


def test_loading_repairs_a_changed_demo(app: FastAPI, client_as: Any, demo: Any) -> None:
    viewer = demo.account("viewer")
    c = client_as("viewer")
    c.post(
        "/api/v1/auth/password",
        json={"current_password": viewer.password, "new_password": "someone changed it"},
    )
    with app.state.db.session() as s:
        repaired = load_demo(s, settings=app.state.settings)
    assert repaired.changes == 1
    r = TestClient(app, base_url="http://127.0.0.1").post(
        "/api/v1/auth/sign-in", json={"email": viewer.email, "password": viewer.password}
    )
    assert r.status_code == 200


def test_the_command_prints_the_logins_and_refuses_production(
    tmp_path: Path, database_url: str, app: FastAPI
) -> None:
    dmhub = str(Path(sys.executable).with_name("dmhub"))
    env = {"PATH": "/usr/bin:/bin", "DMHUB_DATABASE_URL": database_url, "DMHUB_VAR_DIR": str(tmp_path)}
    env.update({k: v for k, v in os.environ.items() if k.startswith("DMHUB_ARGON2")})
    first = subprocess.run(
        [dmhub, "demo"], env={**env, "DMHUB_ENVIRONMENT": "test"}, capture_output=True, text=True
    )
    assert first.returncode == 0, first.stderr
    for account in ACCOUNTS:
        assert account.email in first.stdout and account.password in first.stdout
    # The budget's sources are approved models of their own item (the wheel's harmonic model is
    # ``imbalance``): approving them supersedes none of the demo's models (one approved version per
    # equipment and item) — the demo wheel's line model keeps v1 approved and v2 in review.
    with app.state.db.session() as s:
        states = {
            (name, number): state
            for name, number, state in s.execute(
                sa.select(DisturbanceModel.name, ModelVersion.number, ModelVersion.state).join(
                    ModelVersion, ModelVersion.model_id == DisturbanceModel.id
                )
            )
        }
    assert states[("RW-A disturbance lines", 1)] == "approved"
    assert states[("RW-A disturbance lines", 2)] == "in_review"
    assert "superseded" not in states.values(), states
    second = subprocess.run(
        [dmhub, "demo"], env={**env, "DMHUB_ENVIRONMENT": "test"}, capture_output=True, text=True
    )
    assert second.returncode == 0 and "already complete" in second.stdout
    prod = subprocess.run(
        [dmhub, "demo"],
        env={**env, "DMHUB_ENVIRONMENT": "production", "DMHUB_SECRET_KEY": "k" * 48},
        capture_output=True,
        text=True,
    )
    assert prod.returncode == 2 and "refusing" in prod.stderr
