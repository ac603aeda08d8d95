"""Organisations, projects and memberships through the API: who manages, who sees what, validation,
and that existence does not leak (a hidden project answers exactly like a missing one)."""

from __future__ import annotations

import uuid
from typing import Any

import sqlalchemy as sa
from fastapi import FastAPI

from dmhub.audit.models import AuditEvent


def names(resp: Any) -> set[str]:
    assert resp.status_code == 200, resp.text
    return {item["name"] for item in resp.json()["items"]}


def test_site_admin_sets_up_a_project(client_as: Any, demo: Any) -> None:
    admin = client_as("site_admin")
    org = admin.post("/api/v1/organisations", json={"name": "Corvus Gyros", "kind": "supplier"})
    assert org.status_code == 201 and org.json()["kind"] == "supplier"
    assert (
        admin.post("/api/v1/organisations", json={"name": "Corvus Gyros", "kind": "supplier"}).status_code
        == 409
    )
    project = admin.post("/api/v1/projects", json={"name": "HALO-2", "description": "a second programme"})
    assert project.status_code == 201 and project.json()["my_role"] is None
    pid = project.json()["id"]
    assert admin.post("/api/v1/projects", json={"name": "HALO-2"}).status_code == 409
    member = admin.post(
        f"/api/v1/projects/{pid}/members",
        json={
            "email": demo.account("supplier_b").email,
            "role": "supplier",
            "organisation_id": org.json()["id"],
        },
    )
    assert member.status_code == 201
    assert member.json()["organisation"]["name"] == "Corvus Gyros" and member.json()["role"] == "supplier"
    supplier_b = client_as("supplier_b")
    assert names(supplier_b.get("/api/v1/projects")) == {"DEMO-SAT", "HALO-2"}
    assert supplier_b.get(f"/api/v1/projects/{pid}").json()["my_role"] == "supplier"
    assert names(client_as("supplier_a").get("/api/v1/projects")) == {"DEMO-SAT"}
    assert names(admin.get("/api/v1/projects")) == {"DEMO-SAT", "HALO-2"}


def test_membership_validation(client_as: Any, demo: Any) -> None:
    admin = client_as("admin")
    base = f"/api/v1/projects/{demo.project_id}/members"
    new_user = client_as("site_admin").post(
        "/api/v1/users", json={"email": "new@demo.example", "display_name": "New"}
    )
    assert new_user.status_code == 201
    no_org = admin.post(base, json={"email": "new@demo.example", "role": "supplier"})
    assert no_org.status_code == 422 and no_org.json()["errors"][0]["loc"] == ["body", "organisation_id"]
    integrator = demo.organisation_ids["integrator"]
    wrong_kind = admin.post(
        base, json={"email": "new@demo.example", "role": "supplier", "organisation_id": str(integrator)}
    )
    assert wrong_kind.status_code == 422 and "not a supplier organisation" in wrong_kind.json()["detail"]
    missing = admin.post(
        base, json={"email": "new@demo.example", "role": "viewer", "organisation_id": str(uuid.uuid4())}
    )
    assert missing.status_code == 422
    unknown = admin.post(base, json={"email": "nobody@demo.example", "role": "viewer"})
    assert unknown.status_code == 422 and unknown.json()["errors"][0]["loc"] == ["body", "email"]
    bad_role = admin.post(base, json={"email": "new@demo.example", "role": "owner"})
    assert bad_role.status_code == 422
    ok = admin.post(base, json={"email": "NEW@demo.example", "role": "viewer"})
    assert ok.status_code == 201 and ok.json()["organisation"] is None
    again = admin.post(base, json={"email": "new@demo.example", "role": "reviewer"})
    assert again.status_code == 409


def test_change_and_remove_members_and_keep_an_admin(app: FastAPI, client_as: Any, demo: Any) -> None:
    admin = client_as("admin")
    base = f"/api/v1/projects/{demo.project_id}/members"
    members = {m["user"]["email"]: m for m in admin.get(base).json()["items"]}
    viewer = members[demo.account("viewer").email]
    promoted = admin.patch(f"{base}/{viewer['id']}", json={"role": "reviewer"})
    assert promoted.status_code == 200 and promoted.json()["role"] == "reviewer"
    assert client_as("viewer").get(f"/api/v1/projects/{demo.project_id}/audit").status_code == 200
    myself = members[demo.account("admin").email]
    last = admin.patch(f"{base}/{myself['id']}", json={"role": "viewer"})
    assert last.status_code == 409 and "last admin" in last.json()["detail"]
    assert admin.delete(f"{base}/{myself['id']}").status_code == 409
    assert admin.delete(f"{base}/{viewer['id']}").status_code == 204
    assert client_as("viewer").get(f"/api/v1/projects/{demo.project_id}").status_code == 404
    # a site administrator may remove the last admin (and is an admin everywhere anyway)
    assert client_as("site_admin").delete(f"{base}/{myself['id']}").status_code == 204
    with app.state.db.session() as s:
        actions = s.scalars(
            sa.select(AuditEvent.action)
            .where(AuditEvent.project_id == demo.project_id, AuditEvent.action.like("membership.%"))
            .order_by(AuditEvent.occurred_at)
        ).all()
    assert actions[-3:] == ["membership.updated", "membership.deleted", "membership.deleted"]


def test_a_supplier_sees_only_its_own_organisation(client_as: Any, demo: Any) -> None:
    base = f"/api/v1/projects/{demo.project_id}/members"
    supplier_a = client_as("supplier_a")
    emails = {m["user"]["email"] for m in supplier_a.get(base).json()["items"]}
    assert emails == {demo.account("supplier_a").email}
    assert names(supplier_a.get("/api/v1/organisations")) == {"Aster Wheels Ltd"}
    other_org = demo.organisation_ids["supplier_b"]
    assert supplier_a.get(f"/api/v1/organisations/{other_org}").status_code == 404
    reviewer = client_as("reviewer")
    assert len(reviewer.get(base).json()["items"]) == 5
    assert names(reviewer.get("/api/v1/organisations")) == {
        "Aster Wheels Ltd",
        "Borealis Cryogenics",
        "Meridian Space Systems",
    }


def test_a_hidden_project_answers_exactly_like_a_missing_one(client_as: Any, demo: Any) -> None:
    """Ids are random UUIDs, and a project one is not in is indistinguishable from none at all."""
    admin = client_as("site_admin")
    hidden = admin.post("/api/v1/projects", json={"name": "Secret programme"}).json()["id"]
    supplier = client_as("supplier_a")

    def answer(pid: str, suffix: str = "") -> tuple[int, str, str]:
        r = supplier.get(f"/api/v1/projects/{pid}{suffix}")
        return r.status_code, r.json()["title"], r.json()["detail"]

    for suffix in ("", "/members", "/audit"):
        assert (
            answer(hidden, suffix)
            == answer(str(uuid.uuid4()), suffix)
            == (404, "Not found", "project was not found")
        )


def test_the_project_admin_manages_the_project_but_not_users_or_organisations(
    client_as: Any, demo: Any
) -> None:
    admin = client_as("admin")
    r = admin.patch(f"/api/v1/projects/{demo.project_id}", json={"name": "DEMO-SAT (phase B)"})
    assert (
        r.status_code == 200 and r.json()["name"] == "DEMO-SAT (phase B)" and r.json()["my_role"] == "admin"
    )
    assert admin.post("/api/v1/projects", json={"name": "Mine"}).status_code == 403
    assert admin.post("/api/v1/organisations", json={"name": "X", "kind": "supplier"}).status_code == 403
    assert admin.get("/api/v1/users").status_code == 403
    # but it sees every organisation, to add members of new suppliers
    assert "Borealis Cryogenics" in names(admin.get("/api/v1/organisations"))


def test_me_lists_the_memberships(client_as: Any, demo: Any) -> None:
    me = client_as("supplier_b").get("/api/v1/me").json()
    assert me["email"] == demo.account("supplier_b").email
    assert me["memberships"] == [
        {
            "project_id": str(demo.project_id),
            "project_name": "DEMO-SAT",
            "role": "supplier",
            "organisation_id": str(demo.organisation_ids["supplier_b"]),
            "organisation_name": "Borealis Cryogenics",
        }
    ]
