"""The review state machine through the API: every transition for every role in every state (allowed →
200 and the new state; refused → 403 for a role without the permission, 409 in a wrong state, 404 for
the other supplier), reasons, the completeness and one-open-version checks on submit, supersession on
approval, the immutability of approved versions, and the trusted service entry point."""

from __future__ import annotations

import threading
import uuid
from typing import Any

import pytest
import sqlalchemy as sa

from dmhub.audit.models import AuditEvent
from dmhub.core.errors import ProblemError
from dmhub.disturbance_models import lifecycle
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.model_documents.models import ModelDocument
from dmhub.reviews import service
from dmhub.reviews.models import VersionTransition
from tests.conftest import BACKEND
from tests.disturbance_models.world import World, add_equipment
from tests.reviews.helpers import (
    apply,
    complete_document,
    new_model,
    new_version,
    transition,
    version_in_state,
    version_path,
)

ROLES = ("supplier_a", "supplier_b", "reviewer", "viewer", "admin")

# Written by hand from issue 9 and the contract — not derived from dmhub.disturbance_models.lifecycle. The last column
# is the state a 200 leads to.
TABLE = """
state             action           supplier_a supplier_b reviewer viewer admin  new_state
draft             submit           200        404        403      403    403    submitted
draft             start_review     403        404        409      403    403    -
draft             approve          403        404        409      403    403    -
draft             request_changes  403        404        409      403    403    -
draft             withdraw         200        404        403      403    403    withdrawn
submitted         submit           409        404        403      403    403    -
submitted         start_review     403        404        200      403    403    in_review
submitted         approve          403        404        409      403    403    -
submitted         request_changes  403        404        409      403    403    -
submitted         withdraw         200        404        403      403    403    withdrawn
in_review         submit           409        404        403      403    403    -
in_review         start_review     403        404        409      403    403    -
in_review         approve          403        404        200      403    403    approved
in_review         request_changes  403        404        200      403    403    changes_requested
in_review         withdraw         200        404        403      403    403    withdrawn
approved          submit           409        404        403      403    403    -
approved          start_review     403        404        409      403    403    -
approved          approve          403        404        409      403    403    -
approved          request_changes  403        404        409      403    403    -
approved          withdraw         409        404        403      403    403    -
changes_requested submit           409        404        403      403    403    -
changes_requested start_review     403        404        409      403    403    -
changes_requested approve          403        404        409      403    403    -
changes_requested request_changes  403        404        409      403    403    -
changes_requested withdraw         409        404        403      403    403    -
withdrawn         submit           409        404        403      403    403    -
withdrawn         start_review     403        404        409      403    403    -
withdrawn         approve          403        404        409      403    403    -
withdrawn         request_changes  403        404        409      403    403    -
withdrawn         withdraw         409        404        403      403    403    -
superseded        submit           409        404        403      403    403    -
superseded        start_review     403        404        409      403    403    -
superseded        approve          403        404        409      403    403    -
superseded        request_changes  403        404        409      403    403    -
superseded        withdraw         409        404        403      403    403    -
"""


def _table() -> dict[tuple[str, str], tuple[dict[str, int], str | None]]:
    lines = [line.split() for line in TABLE.strip().splitlines()]
    header, rows = lines[0], lines[1:]
    assert header[2:7] == list(ROLES)
    out = {}
    for row in rows:
        statuses = {role: int(v) for role, v in zip(ROLES, row[2:7], strict=True)}
        out[(row[0], row[1])] = (statuses, None if row[7] == "-" else row[7])
    return out


EXPECTED = _table()


def test_the_table_covers_every_state_and_action_of_the_workflow() -> None:
    """The cells come from the workflow's own states and actions, so a new state or action shows up here
    as a row missing from the hand-written table."""
    assert set(EXPECTED) == {(s, a) for s in lifecycle.STATES for a in lifecycle.ACTIONS}
    assert len(EXPECTED) == 35


def _allowed_by_table(role: str, state: str) -> list[str]:
    return [a for (s, a), (statuses, _) in EXPECTED.items() if s == state and statuses[role] == 200]


def test_every_transition_for_every_role_in_every_state(world: World) -> None:
    probes = {state: version_in_state(world, state, f"probe {state}") for state in lifecycle.STATES}
    for state, (model_id, version_id) in probes.items():
        r = world.a.get(version_path(world, model_id, version_id))
        assert r.json()["state"] == state
    refused = allowed = 0
    # refusals first, on one probe per state (nothing changes)
    for (state, action), (statuses, _) in EXPECTED.items():
        model_id, version_id = probes[state]
        for role, want in statuses.items():
            if want == 200:
                continue
            r = transition(world.clients[role], world, model_id, version_id, action, "a reason")
            assert r.status_code == want, (state, action, role, r.text)
            assert r.headers["content-type"].startswith("application/problem+json")
            if want == 409:
                body = r.json()
                assert body["state"] == state
                assert body["allowed_actions"] == _allowed_by_table(role, state), (state, action, role)
            refused += 1
    for state, (model_id, version_id) in probes.items():
        assert world.a.get(version_path(world, model_id, version_id)).json()["state"] == state
    # each allowed cell on a version of its own in that state
    for (state, action), (statuses, new_state) in EXPECTED.items():
        for role, want in statuses.items():
            if want != 200:
                continue
            model_id, version_id = version_in_state(world, state, f"cell {state} {action} {role}")
            if action == "submit":
                complete_document(world, version_id)
            r = transition(world.clients[role], world, model_id, version_id, action, "a reason")
            assert r.status_code == 200, (state, action, role, r.text)
            body = r.json()
            assert body["state"] == new_state and body["id"] == version_id
            assert body["state_changed_at"] is not None
            assert body["allowed_actions"] == _allowed_by_table(role, new_state)
            assert world.reviewer.get(version_path(world, model_id, version_id)).json()["state"] == new_state
            allowed += 1
    assert (refused, allowed) == (35 * 5 - 7, 7)


def test_allowed_actions_are_the_callers(world: World) -> None:
    model_id, version_id = version_in_state(world, "in_review", "allowed actions")
    path = version_path(world, model_id, version_id)
    want = {
        "supplier_a": ["withdraw"],
        "reviewer": ["approve", "request_changes"],
        "viewer": [],
        "admin": [],
    }
    for role, actions in want.items():
        assert world.clients[role].get(path).json()["allowed_actions"] == actions, role
        listed = world.clients[role].get(f"{world.base}/models/{model_id}/versions").json()["items"]
        assert [v["allowed_actions"] for v in listed] == [actions], role
    assert world.clients["supplier_b"].get(path).status_code == 404
    draft = new_version(world, model_id)
    assert world.a.get(version_path(world, model_id, draft)).json()["allowed_actions"] == [
        "submit",
        "withdraw",
    ]


@pytest.mark.parametrize("action", ["approve", "request_changes"])
def test_decisions_need_a_reason(world: World, action: str) -> None:
    model_id, version_id = version_in_state(world, "in_review", f"reason {action}")
    for reason in ("", "   \n\t"):
        r = transition(world.reviewer, world, model_id, version_id, action, reason)
        assert r.status_code == 422, r.text
        assert [e["loc"] for e in r.json()["errors"]] == [["body", "reason"]]
    r = transition(world.reviewer, world, model_id, version_id, action, "x" * 10_001)
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "reason"]
    r = world.reviewer.post(
        f"{version_path(world, model_id, version_id)}/transitions", json={"action": action}
    )
    assert r.status_code == 422
    assert world.reviewer.get(version_path(world, model_id, version_id)).json()["state"] == "in_review"
    r = transition(world.reviewer, world, model_id, version_id, action, "  " + "y" * 9_998)
    assert r.status_code == 200
    (last,) = [
        t
        for t in world.reviewer.get(f"{version_path(world, model_id, version_id)}/transitions").json()[
            "items"
        ]
        if t["action"] == action
    ]
    assert last["reason"] == "y" * 9_998  # stored trimmed


def test_withdraw_needs_a_reason_and_submit_does_not(world: World) -> None:
    model_id = new_model(world, "withdraw reason")
    version_id = new_version(world, model_id)
    r = transition(world.a, world, model_id, version_id, "withdraw", " ")
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "reason"]
    complete_document(world, version_id)
    r = transition(world.a, world, model_id, version_id, "submit")
    assert r.status_code == 200 and r.json()["state"] == "submitted"


def test_an_unknown_action_is_422(world: World) -> None:
    model_id = new_model(world, "unknown action")
    version_id = new_version(world, model_id)
    r = transition(world.a, world, model_id, version_id, "publish", "why not")
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "action"]


def test_submit_refuses_an_incomplete_document_listing_what_is_missing(world: World) -> None:
    model_id = new_model(world, "incomplete")
    version_id = new_version(world, model_id)
    r = transition(world.a, world, model_id, version_id, "submit")
    assert r.status_code == 409, r.text
    body = r.json()
    assert body["state"] == "draft" and body["errors"]
    assert all(e["loc"][0] == "document" for e in body["errors"])
    complete_document(world, version_id, usage="")  # the usage section left empty
    with world.app.state.db.session() as s:
        doc = s.scalars(
            sa.select(ModelDocument).where(ModelDocument.version_id == uuid.UUID(version_id))
        ).one()
        doc.sections = {**doc.sections, "usage": "  "}
    r = transition(world.a, world, model_id, version_id, "submit")
    assert r.status_code == 409
    assert ["document", "sections", "usage"] in [e["loc"] for e in r.json()["errors"]]
    assert world.a.get(version_path(world, model_id, version_id)).json()["state"] == "draft"
    with world.app.state.db.session() as s:
        assert (
            s.scalars(
                sa.select(VersionTransition).where(VersionTransition.version_id == uuid.UUID(version_id))
            ).all()
            == []
        )


def test_one_version_of_a_model_under_review_at_a_time(world: World) -> None:
    model_id = new_model(world, "one at a time")
    first = new_version(world, model_id)
    second = new_version(world, model_id)
    apply(world, model_id, first, "submit")
    complete_document(world, second)
    r = transition(world.a, world, model_id, second, "submit")
    assert (
        r.status_code == 409
        and r.json()["other_version_id"] == first
        and r.json()["other_state"] == "submitted"
    )
    apply(world, model_id, first, "start_review")
    assert transition(world.a, world, model_id, second, "submit").status_code == 409
    apply(world, model_id, first, "request_changes")
    assert transition(world.a, world, model_id, second, "submit").status_code == 200


def _state(world: World, version_id: str) -> str:
    with world.app.state.db.session() as s:
        v = s.get(ModelVersion, uuid.UUID(version_id))
        assert v is not None
        return v.state


def test_approval_supersedes_the_previous_approved_version_of_the_equipment_and_item(world: World) -> None:
    eq = add_equipment(world, name="supersede wheel")
    other_eq = add_equipment(world, name="another wheel")
    a = new_model(world, "A", equipment_id=eq)
    b = new_model(world, "B", equipment_id=eq)  # another model, same equipment and item
    ripple = new_model(world, "ripple", item="ripple", equipment_id=eq)  # another item
    elsewhere = new_model(world, "A", equipment_id=other_eq)  # another equipment
    a1 = new_version(world, a)
    apply(world, a, a1, "submit", "start_review", "approve")
    r1 = new_version(world, ripple)
    apply(world, ripple, r1, "submit", "start_review", "approve")
    e1 = new_version(world, elsewhere)
    apply(world, elsewhere, e1, "submit", "start_review", "approve")
    a2 = new_version(world, a)
    apply(world, a, a2, "submit", "start_review", "approve")
    assert (_state(world, a1), _state(world, a2)) == ("superseded", "approved")
    assert (_state(world, r1), _state(world, e1)) == ("approved", "approved")
    b1 = new_version(world, b)
    body = apply(world, b, b1, "submit", "start_review", "approve")
    assert body["state"] == "approved"
    assert (_state(world, a2), _state(world, r1), _state(world, e1)) == ("superseded", "approved", "approved")
    # the decision records: a supersede row on a2 (actor the approver), and the approval naming it
    rows = world.reviewer.get(f"{version_path(world, a, a2)}/transitions").json()["items"]
    assert [t["action"] for t in rows] == ["submit", "start_review", "approve", "supersede"]
    sup = rows[-1]
    assert (sup["from_state"], sup["to_state"]) == ("approved", "superseded")
    assert sup["details"] == {"superseded_by": b1}
    assert sup["actor"]["id"] == str(world.demo.user_ids["reviewer"])
    approve = world.reviewer.get(f"{version_path(world, b, b1)}/transitions").json()["items"][-1]
    assert approve["action"] == "approve" and approve["details"] == {"supersedes": [a2]}
    # the models say which version is approved
    models = {
        m["id"]: m
        for m in world.a.get(f"{world.base}/models", params={"equipment_id": str(eq)}).json()["items"]
    }
    assert (models[a]["approved_version_number"], models[a]["latest_state"]) == (None, "superseded")
    assert (models[b]["approved_version_number"], models[b]["latest_state"]) == (1, "approved")
    assert world.a.get(f"{world.base}/models/{ripple}").json()["approved_version_number"] == 1
    # what pipelines fetch: one approved version per item
    approved = world.reviewer.get(f"{world.base}/equipment/{eq}/approved-models").json()["items"]
    assert sorted((m["item"], m["model_name"], m["id"]) for m in approved) == [
        ("disturbance_vibration", "B", b1),
        ("ripple", "ripple", r1),
    ]
    only = world.reviewer.get(
        f"{world.base}/equipment/{eq}/approved-models", params={"item": "ripple"}
    ).json()["items"]
    assert [m["id"] for m in only] == [r1] and only[0]["model_id"] == ripple
    assert only[0]["representations"] and only[0]["equipment_id"] == str(eq)


def test_approved_models_with_a_read_token(world: World) -> None:
    from fastapi.testclient import TestClient

    from dmhub.auth import service as auth_service
    from dmhub.core.principal import Principal, TokenScope

    eq = add_equipment(world, name="pipeline wheel")
    m = new_model(world, "pipeline", equipment_id=eq)
    v = new_version(world, m)
    apply(world, m, v, "submit", "start_review", "approve")
    secrets = {}
    for key in ("viewer", "supplier_b"):
        with world.app.state.db.session() as s:
            user = auth_service.get_user_or_raise(s, user_id=world.demo.user_ids[key])
            _, secrets[key] = auth_service.create_token(
                s,
                user=user,
                name="pipeline",
                scope=TokenScope.READ,
                expires_days=1,
                actor=Principal.cli(user),
            )
    pipeline = TestClient(
        world.app, base_url="http://127.0.0.1", headers={"Authorization": f"Bearer {secrets['viewer']}"}
    )
    r = pipeline.get(f"{world.base}/equipment/{eq}/approved-models")
    assert r.status_code == 200 and [x["id"] for x in r.json()["items"]] == [v]
    assert r.json()["items"][0]["allowed_actions"] == [] and r.json()["items"][0]["state"] == "approved"
    other = TestClient(
        world.app, base_url="http://127.0.0.1", headers={"Authorization": f"Bearer {secrets['supplier_b']}"}
    )
    assert other.get(f"{world.base}/equipment/{eq}/approved-models").status_code == 404
    # a read token cannot decide anything
    assert transition(pipeline, world, m, v, "withdraw", "no").status_code == 403


def test_an_approved_version_is_immutable(world: World) -> None:
    model_id, version_id = version_in_state(world, "approved", "immutable")
    path = version_path(world, model_id, version_id)
    r = world.reviewer.post(f"{path}/comments", json={"body": "one more thing"})
    assert r.status_code == 409 and r.json()["state"] == "approved"
    for role, action in (
        ("supplier_a", "withdraw"),
        ("supplier_a", "submit"),
        ("reviewer", "request_changes"),
    ):
        assert transition(world.clients[role], world, model_id, version_id, action, "r").status_code == 409
    with world.app.state.db.session() as s:
        version = s.get(ModelVersion, uuid.UUID(version_id))
        assert version is not None
        with pytest.raises(ProblemError) as exc:
            lifecycle.ensure_editable(version, "the document")
        assert exc.value.status == 409 and exc.value.extra == {"state": "approved"}
        assert "approved versions are immutable" in exc.value.detail
    assert world.a.get(path).json()["state"] == "approved"


def _document_route(world: World) -> bool:
    from dmhub.auth.permissions import api_routes

    return any(
        r.path.endswith("/versions/{version_id}/document") and "PUT" in r.methods
        for r in api_routes(world.app)
    )


def test_editing_the_document_of_an_approved_version_is_409(world: World) -> None:
    if not _document_route(world):
        pytest.skip("PUT …/document (the documents helper's route) is not there yet")
    model_id, version_id = version_in_state(world, "approved", "document immutable")
    path = version_path(world, model_id, version_id)
    current = world.a.get(f"{path}/document").json()
    r = world.a.put(
        f"{path}/document",
        json={
            "title": current["title"],
            "sections": {**current["sections"], "usage": "changed"},
            "fields": current["fields"],
        },
    )
    assert r.status_code == 409, r.text
    assert world.a.get(f"{path}/document").json()["sections"] == current["sections"]


def test_the_trusted_entry_point_checks_states_and_audits_the_system(world: World) -> None:
    model_id = new_model(world, "trusted")
    version_id = new_version(world, model_id)
    complete_document(world, version_id)
    with world.app.state.db.session() as s:
        version = s.get(ModelVersion, uuid.UUID(version_id))
        model = s.get(DisturbanceModel, uuid.UUID(model_id))
        assert version is not None and model is not None
        with pytest.raises(ProblemError) as exc:
            service.apply_transition(
                session=s, version=version, model=model, action="approve", actor=None, reason="r"
            )
        assert exc.value.status == 409 and exc.value.extra["allowed_actions"] == ["submit", "withdraw"]
        row = service.apply_transition(session=s, version=version, model=model, action="submit", actor=None)
        assert (row.from_state, row.to_state, row.actor_id) == ("draft", "submitted", None)
    with world.app.state.db.session() as s:
        (event,) = s.scalars(
            sa.select(AuditEvent).where(
                AuditEvent.action == "model_version.submit", AuditEvent.object_id == version_id
            )
        ).all()
        assert event.actor_user_id is None
        assert event.details["model_id"] == model_id
        assert (event.details["from_state"], event.details["to_state"], event.details["reason"]) == (
            "draft",
            "submitted",
            "",
        )


@pytest.mark.skipif(BACKEND != "postgresql", reason="row locks: SQLite serialises writers on its own")
def test_two_concurrent_decisions_cannot_both_win(world: World) -> None:
    """Two reviewers decide on the same version at once: the second waits for the first's row lock and
    then sees the decided state (409)."""
    model_id, version_id = version_in_state(world, "in_review", "race")
    db = world.app.state.db
    outcome: dict[str, Any] = {}
    first = db.session_factory()
    version = first.get(ModelVersion, uuid.UUID(version_id))
    model = first.get(DisturbanceModel, uuid.UUID(model_id))
    service.apply_transition(
        session=first, version=version, model=model, action="approve", actor=None, reason="first"
    )

    def second() -> None:
        with db.session() as s:
            v = s.get(ModelVersion, uuid.UUID(version_id))
            m = s.get(DisturbanceModel, uuid.UUID(model_id))
            try:
                service.apply_transition(
                    session=s, version=v, model=m, action="request_changes", actor=None, reason="second"
                )
                outcome["result"] = "won"
            except ProblemError as exc:
                outcome["result"] = exc.status
                outcome["state"] = exc.extra.get("state")

    t = threading.Thread(target=second)
    t.start()
    t.join(timeout=1.0)
    assert t.is_alive(), "the second decision must wait for the first one's lock"
    first.commit()
    first.close()
    t.join(timeout=10)
    assert outcome == {"result": 409, "state": "approved"}
    assert _state(world, version_id) == "approved"


def test_the_project_models_list_filters_what_a_pipeline_needs(world: World) -> None:
    """``GET /projects/{p}/models?state=approved&requirement_item=…&equipment_id=…&updated_since=…`` (issue #17: a
    ``state`` the route did not know answered drafts too)."""
    eq = add_equipment(world, name="filtered wheel")
    approved = new_model(world, "approved one", equipment_id=eq)
    apply(world, approved, new_version(world, approved), "submit", "start_review", "approve")
    draft = new_model(world, "draft one", item="ripple", equipment_id=eq)
    new_version(world, draft)
    url = f"{world.base}/models"

    def ids(**query: str) -> set[str]:
        r = world.reviewer.get(url, params={"equipment_id": eq, **query})
        assert r.status_code == 200, r.text
        return {m["id"] for m in r.json()["items"]}

    assert ids() == {approved, draft}
    assert ids(state="approved") == {approved}
    assert ids(state="draft") == {draft}
    assert ids(state="in_review") == set()
    assert ids(requirement_item="ripple") == {draft}
    assert ids(state="approved", requirement_item="ripple") == set()
    assert ids(updated_since="2000-01-01T00:00:00Z") == {approved, draft}
    assert ids(updated_since="2999-01-01T00:00:00Z") == set()
    # the approval is a change: a pipeline polling since just before it finds the model
    with world.app.state.db.session() as s:
        approved_at = s.scalar(
            sa.select(ModelVersion.state_changed_at).where(ModelVersion.model_id == uuid.UUID(approved))
        )
    assert approved_at is not None
    assert approved in ids(updated_since=approved_at.isoformat())
    bad_queries: tuple[dict[str, str], ...] = (
        {"state": "approve"},
        {"sate": "approved"},
        {"updated_since": "yesterday"},
        {"item": "ripple"},  # the filter is requirement_item: the old name is an unknown parameter
        {"requirement_item": "vibration"},
    )
    for bad in bad_queries:
        r = world.reviewer.get(url, params=bad)
        assert r.status_code == 422, (bad, r.text)
        assert r.json()["errors"][0]["loc"] == ["query", next(iter(bad))]
