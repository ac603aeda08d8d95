"""The audit log: written in the same transaction as the change, append-only (even for the database),
queryable by reviewers and admins with filters and pages, and never changeable through the API."""

from __future__ import annotations

import uuid
from datetime import timedelta
from typing import Any

import pytest
import sqlalchemy as sa
from fastapi import FastAPI

from dmhub.audit import service as audit
from dmhub.audit.models import AuditEvent
from dmhub.core.principal import ClientInfo
from dmhub.core.sqltypes import utcnow
from dmhub.projects.models import Project


def events(app: FastAPI, **where: Any) -> list[AuditEvent]:
    with app.state.db.session() as s:
        stmt = sa.select(AuditEvent).filter_by(**where).order_by(AuditEvent.occurred_at)
        return list(s.scalars(stmt).all())


def test_a_rolled_back_change_leaves_no_audit_row(app: FastAPI) -> None:
    db = app.state.db
    with pytest.raises(RuntimeError), db.session() as s:
        project = Project(id=uuid.uuid4(), name="Doomed", description="", created_at=utcnow())
        s.add(project)
        audit.record(s, None, "project.created", project, project_id=project.id)
        s.flush()
        raise RuntimeError("the change fails after the audit row was added")
    assert events(app, action="project.created") == []
    with db.session() as s:
        assert s.scalar(sa.select(Project).where(Project.name == "Doomed")) is None


def test_record_now_survives_the_callers_rollback(app: FastAPI) -> None:
    db = app.state.db
    with pytest.raises(RuntimeError), db.session():
        audit.record_now(
            db, None, "auth.signin_failed", audit.ObjectRef("user", "x"), client=ClientInfo("192.0.2.1", "ua")
        )
        raise RuntimeError("the request fails")
    (event,) = events(app, action="auth.signin_failed")
    assert (event.client_ip, event.user_agent, event.object_type, event.object_id) == (
        "192.0.2.1",
        "ua",
        "user",
        "x",
    )


def test_the_service_names_objects_and_redacts_secrets(app: FastAPI, demo: Any) -> None:
    with app.state.db.session() as s:
        project = s.get(Project, demo.project_id)
        e = audit.record(
            s,
            None,
            "requirement.changed",
            project,
            details={
                "limit_nm": 4e-5,
                "password": "hunter2",
                "nested": {"client_secret": "s3"},
                "ids": [uuid.UUID(int=1)],
            },
        )
        assert (e.object_type, e.object_id, e.project_id) == (
            "project",
            str(demo.project_id),
            demo.project_id,
        )
        assert e.details == {
            "limit_nm": 4e-5,
            "password": "[redacted]",
            "nested": {"client_secret": "[redacted]"},
            "ids": [str(uuid.UUID(int=1))],
        }
        for bad in ("Changed", "model", "model.", "model approved"):
            with pytest.raises(ValueError, match=r"object\.verb"):
                audit.record(s, None, bad)
        with pytest.raises(TypeError):
            audit.record(s, None, "thing.done", object())


def test_the_database_refuses_to_change_an_audit_row(app: FastAPI) -> None:
    db = app.state.db
    with db.session() as s:
        audit.record(s, None, "model.approved", audit.ObjectRef("model", "m1"))
    with pytest.raises(sa.exc.DBAPIError, match="append-only"), db.session() as s:
        s.execute(sa.update(AuditEvent).values(action="model.rejected"))
    assert [e.action for e in events(app, object_id="m1")] == ["model.approved"]


def test_actions_through_the_api_are_audited_with_who_and_where(
    app: FastAPI, client_as: Any, demo: Any
) -> None:
    admin = client_as("admin")
    r = admin.patch(
        f"/api/v1/projects/{demo.project_id}", json={"description": "x"}, headers={"User-Agent": "probe/1.0"}
    )
    assert r.status_code == 200
    (event,) = events(app, action="project.updated")
    assert event.actor_user_id == demo.user_ids["admin"] and event.actor_email == demo.account("admin").email
    assert event.auth_method == "session" and event.project_id == demo.project_id
    assert event.client_ip == "testclient" and event.user_agent == "probe/1.0"
    assert event.occurred_at.tzinfo is not None and abs(utcnow() - event.occurred_at) < timedelta(minutes=1)


def test_who_may_query_the_project_log(client_as: Any, bearer_as: Any, demo: Any) -> None:
    path = f"/api/v1/projects/{demo.project_id}/audit"
    for key, status in [
        ("reviewer", 200),
        ("admin", 200),
        ("site_admin", 200),
        ("viewer", 403),
        ("supplier_a", 403),
    ]:
        assert client_as(key).get(path).status_code == status, key
    assert bearer_as("reviewer", "read").get(path).status_code == 200
    assert client_as("reviewer").get("/api/v1/audit").status_code == 403


def test_filters_and_pages(app: FastAPI, client_as: Any, demo: Any) -> None:
    t0 = utcnow()
    db = app.state.db
    with db.session() as s:
        project = s.get(Project, demo.project_id)
        for i in range(7):
            e = audit.record(
                s,
                None,
                "model.submitted" if i % 2 else "model.approved",
                audit.ObjectRef("model", f"m{i}"),
                project_id=demo.project_id,
            )
            e.occurred_at = t0 + timedelta(seconds=i + 1)
        other = audit.record(
            s, None, "model.approved", audit.ObjectRef("model", "elsewhere"), project_id=uuid.uuid4()
        )
        other.occurred_at = t0 + timedelta(seconds=3)
        assert project is not None
    reviewer = client_as("reviewer")
    path = f"/api/v1/projects/{demo.project_id}/audit"

    def ids(**params: Any) -> list[str]:
        r = reviewer.get(path, params=params)
        assert r.status_code == 200, r.text
        return [e["object_id"] for e in r.json()["items"] if e["object_type"] == "model"]

    assert ids(object_type="model") == [
        f"m{i}" for i in reversed(range(7))
    ]  # newest first, this project only
    assert ids(action="model.approved") == ["m6", "m4", "m2", "m0"]
    assert ids(action="model.*") == [f"m{i}" for i in reversed(range(7))]
    assert ids(object_type="model", object_id="m3") == ["m3"]
    since, until = (t0 + timedelta(seconds=2)).isoformat(), (t0 + timedelta(seconds=5)).isoformat()
    assert ids(object_type="model", since=since, until=until) == ["m3", "m2", "m1"]  # [since, until)
    page = reviewer.get(path, params={"object_type": "model", "limit": 3, "offset": 3}).json()
    assert page["total"] == 7 and page["limit"] == 3 and page["offset"] == 3
    assert [e["object_id"] for e in page["items"]] == ["m3", "m2", "m1"]
    admin_id = str(demo.user_ids["admin"])
    client_as("admin").patch(f"/api/v1/projects/{demo.project_id}", json={"description": "y"})
    by_actor = reviewer.get(path, params={"actor_id": admin_id}).json()["items"]
    assert [e["action"] for e in by_actor] == ["project.updated"]
    # the site-wide log sees the other project's event and the sign-ins, and filters by project too
    site = client_as("site_admin")
    everything = site.get("/api/v1/audit", params={"object_id": "elsewhere"}).json()
    assert everything["total"] == 1
    signins = site.get("/api/v1/audit", params={"action": "auth.signin"}).json()
    assert signins["total"] >= 3 and all(e["project_id"] is None for e in signins["items"])
    only = site.get(
        "/api/v1/audit", params={"project_id": str(demo.project_id), "object_type": "model"}
    ).json()
    assert only["total"] == 7


def test_bad_filters_are_422(client_as: Any, demo: Any) -> None:
    path = f"/api/v1/projects/{demo.project_id}/audit"
    c = client_as("reviewer")
    for params in (
        {"since": "2026-12-13T10:00:00"},
        {"limit": 0},
        {"limit": 501},
        {"actor_id": "me"},
        {"colour": "red"},
        # issue #15 (fuzzing): a number was read as Unix time; the OpenAPI says date-time
        {"until": "0.5"},
        {"since": "1700000000"},
        {"until": "-1e3"},
    ):
        r = c.get(path, params=params)
        assert r.status_code == 422, params
        assert r.json()["errors"][0]["loc"] == ["query", next(iter(params))], params
    assert c.get(path, params={"until": "2026-12-13T10:00:00Z"}).status_code == 200
