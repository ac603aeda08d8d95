"""The record of a review: the audit log of a model (``GET …/audit?model_id=``) holds its whole history,
the history route tells it in order with the reasons, each version lists its transitions, and the inbox
shows each role what waits for it."""

from __future__ import annotations

import uuid
from typing import Any

import pytest

from dmhub.audit import service as audit
from dmhub.audit.models import AuditEvent
from tests.disturbance_models.world import World, add_equipment
from tests.reviews.helpers import (
    SECTION_TEXT,
    apply,
    complete_document,
    lines,
    new_model,
    new_version,
    version_path,
)


def _audit(world: World, model_id: str, **params: Any) -> list[dict[str, Any]]:
    r = world.reviewer.get(f"{world.base}/audit", params={"model_id": model_id, "limit": 500, **params})
    assert r.status_code == 200, r.text
    return list(reversed(r.json()["items"]))  # oldest first


def test_the_audit_log_shows_the_whole_history_of_a_model(world: World) -> None:
    eq = add_equipment(world, name="audited wheel")
    model_id = new_model(world, "audited", equipment_id=eq)
    other = new_model(world, "not this one", equipment_id=eq, item="ripple")
    v1 = new_version(world, model_id)
    apply(world, model_id, v1, "submit", "start_review")
    r = world.reviewer.post(f"{version_path(world, model_id, v1)}/comments", json={"body": "Fz looks low"})
    assert r.status_code == 201
    apply(world, model_id, v1, "request_changes")
    v2 = new_version(world, model_id, notes="Fz re-measured")
    apply(world, model_id, v2, "submit", "start_review", "approve")
    new_version(world, other)
    assert world.a.patch(f"{world.base}/models/{model_id}", json={"description": "final"}).status_code == 200

    events = _audit(world, model_id)
    assert [e["action"] for e in events] == [
        "model.created",
        "model_version.created",
        "model_version.submit",
        "model_version.start_review",
        "review_comment.created",
        "model_version.request_changes",
        "model_version.created",
        "model_version.submit",
        "model_version.start_review",
        "model_version.approve",
        "model.updated",
    ]
    by_action = {e["action"]: e for e in events}
    assert by_action["model.created"]["object_id"] == model_id
    assert all(e["details"]["model_id"] == model_id for e in events)
    changes = by_action["model_version.request_changes"]
    assert changes["object_type"] == "model_version" and changes["object_id"] == v1
    assert changes["actor_user_id"] == str(world.demo.user_ids["reviewer"])
    assert {k: changes["details"][k] for k in ("from_state", "to_state", "reason")} == {
        "from_state": "in_review",
        "to_state": "changes_requested",
        "reason": "because of request_changes",
    }
    assert by_action["model_version.approve"]["details"]["to_state"] == "approved"
    # the other filters still apply on top
    assert [e["action"] for e in _audit(world, model_id, action="model_version.submit")] == [
        "model_version.submit",
        "model_version.submit",
    ]
    assert [e["action"] for e in _audit(world, other)] == ["model.created", "model_version.created"]
    assert _audit(world, str(uuid.uuid4())) == []
    # a supplier does not read the audit log
    assert world.a.get(f"{world.base}/audit", params={"model_id": model_id}).status_code == 403


def test_model_id_matches_the_object_or_the_details(world: World) -> None:
    target = str(uuid.uuid4())
    with world.app.state.db.session() as s:
        for i, (obj, details) in enumerate(
            [
                (audit.ObjectRef("disturbance_model", target), {}),
                (audit.ObjectRef("model_attachment", "a1"), {"model_id": target}),
                (audit.ObjectRef("model_attachment", "a2"), {"model_id": str(uuid.uuid4())}),
                (audit.ObjectRef("model_attachment", "a3"), {"nested": {"model_id": target}}),
            ]
        ):
            audit.record(s, None, f"probe.event{i}", obj, project_id=world.demo.project_id, details=details)
    assert [e["action"] for e in _audit(world, target)] == ["probe.event0", "probe.event1"]
    with world.app.state.db.session() as s:
        rows = s.query(AuditEvent).filter(AuditEvent.action.like("probe.%")).count()
    assert rows == 4


def test_the_history_route_tells_the_story_in_order(world: World) -> None:
    model_id = new_model(world, "storied")
    v1 = new_version(world, model_id)
    complete_document(world, v1)
    apply(world, model_id, v1, "submit", "start_review")
    r = world.reviewer.post(
        f"{version_path(world, model_id, v1)}/comments",
        json={"body": "is 20 Hz a bearing line?", "anchor": {"kind": "line", "axis": "Fx", "freq_hz": 20.0}},
    )
    root = r.json()["id"]
    world.a.post(
        f"{version_path(world, model_id, v1)}/comments", json={"body": "yes, cage", "parent_id": root}
    )
    world.a.post(f"{world.base}/comments/{root}/resolve")
    apply(world, model_id, v1, "request_changes")
    v2 = new_version(world, model_id)
    apply(world, model_id, v2, "withdraw")

    for client in (world.a, world.reviewer, world.clients["viewer"]):
        r = client.get(f"{world.base}/models/{model_id}/history")
        assert r.status_code == 200, r.text
    history = r.json()["items"]
    assert [(e["event"], e["version_number"]) for e in history] == [
        ("model_created", None),
        ("version_created", 1),
        ("document_edited", 1),
        ("submit", 1),
        ("start_review", 1),
        ("comment", 1),
        ("reply", 1),
        ("thread_resolved", 1),
        ("request_changes", 1),
        ("version_created", 2),
        ("withdraw", 2),
    ]
    assert [e["at"] for e in history] == sorted(e["at"] for e in history)
    decision = history[8]
    assert (
        decision["actor"]["id"] == str(world.demo.user_ids["reviewer"]) and decision["actor"]["display_name"]
    )
    assert decision["details"]["reason"] == "because of request_changes"
    assert decision["details"]["from_state"] == "in_review"
    assert history[5]["details"]["anchor"] == {"kind": "line", "axis": "Fx", "freq_hz": 20.0}
    assert history[0]["actor"]["id"] == str(world.demo.user_ids["supplier_a"])
    assert world.clients["supplier_b"].get(f"{world.base}/models/{model_id}/history").status_code == 404


def test_each_version_lists_its_transitions(world: World) -> None:
    model_id = new_model(world, "transitions")
    v1 = new_version(world, model_id)
    apply(world, model_id, v1, "submit", "start_review", "approve")
    rows = world.clients["viewer"].get(f"{version_path(world, model_id, v1)}/transitions").json()["items"]
    assert [(t["action"], t["from_state"], t["to_state"]) for t in rows] == [
        ("submit", "draft", "submitted"),
        ("start_review", "submitted", "in_review"),
        ("approve", "in_review", "approved"),
    ]
    assert [t["actor"]["id"] for t in rows] == [
        str(world.demo.user_ids[k]) for k in ("supplier_a", "reviewer", "reviewer")
    ]
    assert rows[2]["reason"] == "because of approve"
    assert (
        world.clients["supplier_b"].get(f"{version_path(world, model_id, v1)}/transitions").status_code == 404
    )


def _inbox(world: World, role: str) -> dict[str, list[tuple[str, int, str]]]:
    r = world.clients[role].get(f"{world.base}/inbox")
    assert r.status_code == 200, r.text
    return {
        box: [
            (i["model_name"], i["number"], i["state"]) for i in items if i["model_name"].startswith("inbox")
        ]
        for box, items in r.json().items()
    }


def test_the_inbox_per_role(world: World) -> None:
    eq_b = add_equipment(world, name="B's wheel", organisation="supplier_b")
    waiting = new_model(world, "inbox waiting")
    w1 = new_version(world, waiting)
    apply(world, waiting, w1, "submit")
    reviewing = new_model(world, "inbox in review")
    r1 = new_version(world, reviewing)
    apply(world, reviewing, r1, "submit", "start_review")
    thread = world.reviewer.post(
        f"{version_path(world, reviewing, r1)}/comments", json={"body": "why?"}
    ).json()
    world.reviewer.post(f"{version_path(world, reviewing, r1)}/comments", json={"body": "and this?"})
    world.reviewer.post(f"{world.base}/comments/{thread['id']}/resolve")
    sent_back = new_model(world, "inbox sent back")
    s1 = new_version(world, sent_back)
    apply(world, sent_back, s1, "submit", "start_review", "request_changes")
    continued = new_model(world, "inbox continued")
    c1 = new_version(world, continued)
    apply(world, continued, c1, "submit", "start_review", "request_changes")
    new_version(world, continued)  # the supplier continues in a new draft: no longer waiting on it
    done = new_model(world, "inbox done")
    apply(world, done, new_version(world, done), "submit", "start_review", "approve")
    # supplier B's model, submitted by B
    client_b = world.clients["supplier_b"]
    r = client_b.post(f"{world.base}/equipment/{eq_b}/models", json={"item": "ripple", "name": "inbox of B"})
    b_model = r.json()["id"]
    b1 = client_b.post(
        f"{world.base}/models/{b_model}/versions", json={"representations": [lines("Fx", (5.0,), (1.0,))]}
    ).json()["id"]
    complete_document(world, b1)
    assert (
        client_b.post(
            f"{version_path(world, b_model, b1)}/transitions", json={"action": "submit"}
        ).status_code
        == 200
    )

    assert _inbox(world, "reviewer") == {
        "awaiting_review": [
            ("inbox waiting", 1, "submitted"),
            ("inbox in review", 1, "in_review"),
            ("inbox of B", 1, "submitted"),
        ],
        "sent_back": [],
        "submitted": [],
    }
    assert _inbox(world, "supplier_a") == {
        "awaiting_review": [],
        "sent_back": [("inbox sent back", 1, "changes_requested")],
        "submitted": [("inbox waiting", 1, "submitted"), ("inbox in review", 1, "in_review")],
    }
    assert _inbox(world, "supplier_b") == {
        "awaiting_review": [],
        "sent_back": [],
        "submitted": [("inbox of B", 1, "submitted")],
    }
    for role in ("viewer", "admin"):
        assert _inbox(world, role) == {"awaiting_review": [], "sent_back": [], "submitted": []}
    items = {i["model_name"]: i for i in world.reviewer.get(f"{world.base}/inbox").json()["awaiting_review"]}
    item = items["inbox in review"]
    assert item["open_threads"] == 1  # two threads, one resolved
    assert item["model_id"] == reviewing and item["version_id"] == r1
    assert item["equipment_id"] == str(world.campaign.equipment_id) and item["equipment_name"]
    assert item["item"] == "disturbance_vibration" and item["state_changed_at"]


def test_document_edits_through_the_documents_api_are_in_the_history(world: World) -> None:
    from dmhub.auth.permissions import api_routes

    if not any(
        r.path.endswith("/versions/{version_id}/document") and "PUT" in r.methods
        for r in api_routes(world.app)
    ):
        pytest.skip("PUT …/document (the documents helper's route) is not there yet")
    model_id = new_model(world, "edited through the API")
    v1 = new_version(world, model_id)
    path = f"{version_path(world, model_id, v1)}/document"
    for usage in ("first words", "second thoughts"):
        body = {"title": "RW-1", "sections": {**SECTION_TEXT, "usage": usage}, "fields": []}
        r = world.a.put(path, json=body)
        assert r.status_code == 200, r.text
    history = world.reviewer.get(f"{world.base}/models/{model_id}/history").json()["items"]
    edits = [e for e in history if e["event"] == "document_edited"]
    assert [(e["version_number"], e["details"]["action"]) for e in edits] == [
        (1, "model_document.created"),
        (1, "model_document.updated"),
    ]
    assert all(e["actor"]["id"] == str(world.demo.user_ids["supplier_a"]) for e in edits)
    actions = [e["action"] for e in _audit(world, model_id)]
    assert actions[-2:] == ["model_document.created", "model_document.updated"]
