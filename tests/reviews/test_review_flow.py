"""The review flow of issue #19 item 4: figure anchors (a point clicked in a figure), replies by the
version's supplier and the reviewers (never a viewer), "start a new draft from this version" carrying the
document and every attachment over while the old version stays as it was, and the approval preflight —
a version whose latest compliance verdict is fail needs ``acknowledge_verdict`` (409 naming the verdict)."""

from __future__ import annotations

import io
import uuid
from typing import Any

import pytest
from pypdf import PdfWriter

from dmhub.model_documents.models import ModelAttachment, ModelDocument
from tests.disturbance_models.world import World, comply
from tests.reviews.helpers import (
    apply,
    complete_document,
    lines,
    new_model,
    new_version,
    transition,
    version_path,
)


def _in_review(world: World, name: str, reps: list[dict[str, Any]] | None = None) -> tuple[str, str, str]:
    model_id = new_model(world, name)
    version_id = new_version(world, model_id, reps)
    apply(world, model_id, version_id, "submit", "start_review")
    return model_id, version_id, version_path(world, model_id, version_id)


# --- figure anchors ------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def open_version(world: World) -> str:
    return _in_review(world, "figure anchors")[2]


def test_a_figure_point_anchor_is_stored_as_clicked(world: World, open_version: str) -> None:
    anchor = {"kind": "figure", "figure": "lines", "axis": "Fx", "freq_hz": 20.0}
    r = world.reviewer.post(f"{open_version}/comments", json={"body": "this line?", "anchor": anchor})
    assert r.status_code == 201, r.text
    want = {"f_min_hz": None, "f_max_hz": None, "section": None, **anchor}
    assert r.json()["anchor"] == want
    listed = world.reviewer.get(f"{open_version}/comments").json()["items"]
    assert any(t["anchor"] == want for t in listed)


@pytest.mark.parametrize(
    ("anchor", "loc"),
    [
        ({"kind": "figure", "axis": "Fx", "freq_hz": 20.0}, ["body", "anchor", "figure"]),
        ({"kind": "figure", "figure": "lines", "freq_hz": 20.0}, ["body", "anchor", "axis"]),
        ({"kind": "figure", "figure": "lines", "axis": "Fx"}, ["body", "anchor", "freq_hz"]),
        ({"kind": "figure", "figure": "lines", "axis": "My", "freq_hz": 1.0}, ["body", "anchor", "axis"]),
        ({"kind": "figure", "figure": "lines", "axis": "Fx", "freq_hz": -1.0}, ["body", "anchor", "freq_hz"]),
        (
            {"kind": "figure", "figure": "waterfall3d", "axis": "Fx", "freq_hz": 1.0},
            ["body", "anchor", "figure"],
        ),
        ({"kind": "line", "figure": "lines", "axis": "Fx", "freq_hz": 1.0}, ["body", "anchor", "figure"]),
    ],
)
def test_a_wrong_figure_anchor_answers_422_at_its_field(
    world: World, open_version: str, anchor: dict[str, Any], loc: list[str]
) -> None:
    r = world.reviewer.post(f"{open_version}/comments", json={"body": "here", "anchor": anchor})
    assert r.status_code == 422, r.text
    assert loc in [e["loc"] for e in r.json()["errors"]]


def test_old_anchors_written_before_the_figure_kind_still_read(world: World, open_version: str) -> None:
    """Rows stored by the earlier code (no ``figure`` key in the JSON) read back unchanged."""
    from dmhub.reviews.models import ReviewComment

    version_id = open_version.rsplit("/", 1)[1]
    with world.app.state.db.session() as s:
        s.add(
            ReviewComment(
                id=uuid.uuid4(),
                version_id=uuid.UUID(version_id),
                author_id=None,
                body="written by the older release",
                anchor={"kind": "line", "axis": "Fx", "freq_hz": 10.0},
            )
        )
    listed = world.reviewer.get(f"{open_version}/comments").json()["items"]
    old = next(t for t in listed if t["body"] == "written by the older release")
    assert old["anchor"] == {
        "kind": "line",
        "figure": None,
        "axis": "Fx",
        "f_min_hz": None,
        "f_max_hz": None,
        "freq_hz": 10.0,
        "section": None,
    }


# --- replies -------------------------------------------------------------------------------------------


def test_the_supplier_and_the_reviewer_reply_a_viewer_cannot(world: World, open_version: str) -> None:
    root = world.reviewer.post(
        f"{open_version}/comments",
        json={
            "body": "why 20 Hz?",
            "anchor": {"kind": "figure", "figure": "lines", "axis": "Fx", "freq_hz": 20.0},
        },
    )
    assert root.status_code == 201, root.text
    root_id = root.json()["id"]
    for role, status in (("supplier_a", 201), ("reviewer", 201), ("viewer", 403), ("supplier_b", 404)):
        r = world.clients[role].post(
            f"{open_version}/comments", json={"body": f"a reply by {role}", "parent_id": root_id}
        )
        assert r.status_code == status, (role, r.text)
        if status == 201:
            assert r.json()["parent_id"] == root_id and r.json()["anchor"] is None
    thread = next(
        t for t in world.reviewer.get(f"{open_version}/comments").json()["items"] if t["id"] == root_id
    )
    assert [c["body"] for c in thread["replies"]] == ["a reply by supplier_a", "a reply by reviewer"]


# --- a new draft from a version ------------------------------------------------------------------------


def _pdf() -> bytes:
    writer = PdfWriter()
    writer.add_blank_page(width=200, height=200)
    out = io.BytesIO()
    writer.write(out)
    return out.getvalue()


def test_a_new_draft_carries_the_document_and_every_attachment_over(world: World) -> None:
    model_id = new_model(world, "continued")
    version_id = new_version(world, model_id, notes="first try")
    url = version_path(world, model_id, version_id)
    sections = {
        "overview": "RW-1, **6 N m s**, ball bearings.",
        "requirements": "TYPE-M: Fx, Fz lines.",
        "representation": "Lines per axis (eq. 6.3.1.2-1).",
        "usage": "At 3000 rpm.",
    }
    complete_document(world, version_id, **sections)
    files = [
        ("report.pdf", _pdf(), "application/pdf"),
        ("notes.txt", b"Calibration 2026-12-01\n", "text/plain"),
    ]
    for name, data, media in files:
        r = world.a.post(
            f"{url}/attachments", files={"file": (name, data, media)}, data={"description": f"the {name}"}
        )
        assert r.status_code == 201, r.text
    apply(world, model_id, version_id, "submit", "start_review", "request_changes")
    before_doc = world.a.get(f"{url}/document").json()
    before_att = world.a.get(f"{url}/attachments").json()["items"]
    before_version = world.a.get(url).json()

    # the reviewer cannot start the supplier's draft; a viewer neither; the other supplier does not see it
    assert world.reviewer.post(f"{url}/new-draft").status_code == 403
    assert world.clients["viewer"].post(f"{url}/new-draft").status_code == 403
    assert world.clients["supplier_b"].post(f"{url}/new-draft").status_code == 404

    r = world.a.post(f"{url}/new-draft")
    assert r.status_code == 201, r.text
    draft = r.json()
    assert draft["state"] == "draft" and draft["number"] == before_version["number"] + 1
    assert draft["provenance"]["continued_from"] == {
        "version_id": version_id,
        "number": before_version["number"],
    }
    assert draft["representations"] == before_version["representations"]
    assert draft["conditions"] == before_version["conditions"]
    assert draft["content_sha256"] == before_version["content_sha256"]
    assert draft["notes"] == "first try"
    new_url = version_path(world, model_id, draft["id"])

    doc = world.a.get(f"{new_url}/document").json()
    assert doc["source"] == "stored" and doc["editable"] is True
    for name in ("overview", "requirements", "representation", "usage"):
        assert doc["sections"][name] == sections[name] == before_doc["sections"][name]
    assert doc["title"] == before_doc["title"] and doc["fields"] == before_doc["fields"]
    att = world.a.get(f"{new_url}/attachments").json()["items"]
    key = ("filename", "media_type", "kind", "description", "size_bytes", "sha256")
    assert [{k: a[k] for k in key} for a in att] == [{k: a[k] for k in key} for a in before_att]
    assert {a["filename"] for a in att} == {"report.pdf", "notes.txt"}
    for a_new, a_old in zip(att, before_att, strict=True):
        assert a_new["id"] != a_old["id"]
        got = world.a.get(f"{new_url}/attachments/{a_new['id']}/content")
        want = world.a.get(f"{url}/attachments/{a_old['id']}/content")
        assert got.status_code == want.status_code == 200 and got.content == want.content

    # the old version is unchanged: state, document, attachments
    assert world.a.get(url).json()["state"] == "changes_requested"
    assert world.a.get(f"{url}/document").json() == before_doc
    assert world.a.get(f"{url}/attachments").json()["items"] == before_att
    with world.app.state.db.session() as s:
        assert s.query(ModelDocument).filter_by(version_id=uuid.UUID(version_id)).count() == 1
        assert s.query(ModelAttachment).filter_by(version_id=uuid.UUID(version_id)).count() == 2

    # the draft is editable on its own: changing it leaves the old document as it was
    doc["sections"]["overview"] = "RW-1, revised after review."
    put = world.a.put(f"{new_url}/document", json={k: doc[k] for k in ("title", "sections", "fields")})
    assert put.status_code == 200, put.text
    assert world.a.get(f"{url}/document").json()["sections"]["overview"] == sections["overview"]

    # continued once: a second request names the draft
    again = world.a.post(f"{url}/new-draft")
    assert again.status_code == 409 and again.json()["continued_in"] == draft["id"]
    # the inbox no longer lists the version as sent back
    sent_back = world.a.get(f"{world.base}/inbox").json()["sent_back"]
    assert version_id not in [i["version_id"] for i in sent_back]


@pytest.mark.parametrize("state_actions", [(), ("submit",), ("submit", "start_review")])
def test_no_new_draft_from_a_draft_or_a_version_under_review(
    world: World, state_actions: tuple[str, ...]
) -> None:
    model_id = new_model(world, f"not continuable {len(state_actions)}")
    version_id = new_version(world, model_id)
    apply(world, model_id, version_id, *state_actions)
    r = world.a.post(f"{version_path(world, model_id, version_id)}/new-draft")
    assert r.status_code == 409, r.text
    assert r.json()["state"] in ("draft", "submitted", "in_review")


# --- approving against the verdict ---------------------------------------------------------------------


def test_approving_a_failing_version_needs_the_verdict_acknowledged(world: World) -> None:
    # 100 N at 50 Hz on Fx: far above any envelope of the demo requirement (a fail by construction)
    model_id, version_id, url = _in_review(world, "failing", [lines("Fx", (50.0,), (100.0,))])
    before = world.reviewer.get(f"{url}/approval-preflight")
    assert before.status_code == 200
    assert before.json() == {"verdict": None, "needs_acknowledgement": False, "results": []}

    report = comply(
        world, {"requirement_set_id": str(world.requirement_set_id), "model_version_id": version_id}
    )
    assert report["verdict"] == "fail"
    pre = world.reviewer.get(f"{url}/approval-preflight").json()
    assert pre["verdict"] == "fail" and pre["needs_acknowledgement"] is True
    assert [r["compliance_id"] for r in pre["results"]] == [report["id"]]
    assert pre["results"][0]["requirement_set_id"] == str(world.requirement_set_id)
    assert world.clients["viewer"].get(f"{url}/approval-preflight").status_code == 200

    refused = transition(world.reviewer, world, model_id, version_id, "approve", "looks fine")
    assert refused.status_code == 409, refused.text
    body = refused.json()
    assert body["verdict"] == "fail" and "fail" in body["detail"] and "acknowledge_verdict" in body["detail"]
    assert body["results"][0]["compliance_id"] == report["id"]
    assert world.reviewer.get(url).json()["state"] == "in_review"  # nothing half-done

    ok = world.reviewer.post(
        f"{url}/transitions",
        json={"action": "approve", "reason": "accepted: margin waived", "acknowledge_verdict": True},
    )
    assert ok.status_code == 200, ok.text
    assert ok.json()["state"] == "approved"
    record = world.reviewer.get(f"{url}/transitions").json()["items"][-1]
    assert record["action"] == "approve"
    assert record["details"]["verdict"] == "fail" and record["details"]["verdict_acknowledged"] is True


def test_an_unchecked_version_is_approved_without_acknowledgement(world: World) -> None:
    model_id, version_id, url = _in_review(world, "unchecked")
    r = transition(world.reviewer, world, model_id, version_id, "approve", "fine")
    assert r.status_code == 200, r.text
    assert "verdict" not in world.reviewer.get(f"{url}/transitions").json()["items"][-1]["details"]
