"""Review comments: threads and replies, anchors checked against the version (each invalid case named by
its loc), resolve / reopen at the thread's root, author-only editing, frozen once the review is over, and
invisible to the other supplier."""

from __future__ import annotations

from typing import Any

import pytest

from tests.disturbance_models.world import World
from tests.reviews.helpers import apply, lines, new_model, new_version, version_path


@pytest.fixture(scope="module")
def open_version(world: World) -> str:
    """A version in review with axes Fx and Fz (line spectra)."""
    model_id = new_model(world, "commented")
    version_id = new_version(
        world, model_id, [lines("Fx", (10.0, 20.0), (0.1, 0.02)), lines("Fz", (10.0,), (0.05,))]
    )
    apply(world, model_id, version_id, "submit", "start_review")
    return version_path(world, model_id, version_id)


def _post(world: World, path: str, role: str = "reviewer", **body: Any) -> Any:
    return world.clients[role].post(f"{path}/comments", json=body)


VALID_ANCHORS = [
    ({"kind": "axis", "axis": "Fz"}, {"kind": "axis", "axis": "Fz"}),
    (
        {"kind": "frequency_range", "f_min_hz": 0, "f_max_hz": 50.5},
        {"kind": "frequency_range", "f_min_hz": 0.0, "f_max_hz": 50.5},
    ),
    (
        {"kind": "frequency_range", "axis": "Fx", "f_min_hz": 5, "f_max_hz": 15},
        {"kind": "frequency_range", "axis": "Fx", "f_min_hz": 5.0, "f_max_hz": 15.0},
    ),
    ({"kind": "line", "axis": "Fx", "freq_hz": 20.0}, {"kind": "line", "axis": "Fx", "freq_hz": 20.0}),
    ({"kind": "section", "section": "usage"}, {"kind": "section", "section": "usage"}),
]


@pytest.mark.parametrize(
    ("anchor", "stored"), VALID_ANCHORS, ids=[a["kind"] + str(i) for i, (a, _) in enumerate(VALID_ANCHORS)]
)
def test_valid_anchors_are_stored_in_normal_form(
    world: World, open_version: str, anchor: dict[str, Any], stored: dict[str, Any]
) -> None:
    r = _post(world, open_version, body="look here", anchor=anchor)
    assert r.status_code == 201, r.text
    want = {
        "figure": None,
        "axis": None,
        "f_min_hz": None,
        "f_max_hz": None,
        "freq_hz": None,
        "section": None,
        **stored,
    }
    assert r.json()["anchor"] == want


INVALID_ANCHORS = [
    ({"kind": "axis", "axis": "My"}, ["body", "anchor", "axis"]),  # not an axis of the version
    ({"kind": "axis"}, ["body", "anchor", "axis"]),  # required
    ({"kind": "axis", "axis": "Fx", "f_min_hz": 1.0}, ["body", "anchor", "f_min_hz"]),  # not of this kind
    (
        {"kind": "frequency_range", "f_min_hz": 10, "f_max_hz": 10},
        ["body", "anchor", "f_max_hz"],
    ),  # f_min < f_max
    ({"kind": "frequency_range", "f_min_hz": 20, "f_max_hz": 10}, ["body", "anchor", "f_max_hz"]),
    (
        {"kind": "frequency_range", "f_min_hz": -1, "f_max_hz": 10},
        ["body", "anchor", "f_min_hz"],
    ),  # 0 ≤ f_min
    ({"kind": "frequency_range", "f_max_hz": 10}, ["body", "anchor", "f_min_hz"]),
    ({"kind": "frequency_range", "axis": "Mz", "f_min_hz": 1, "f_max_hz": 10}, ["body", "anchor", "axis"]),
    ({"kind": "line", "axis": "Fx"}, ["body", "anchor", "freq_hz"]),
    ({"kind": "line", "axis": "Fx", "freq_hz": 0}, ["body", "anchor", "freq_hz"]),
    ({"kind": "line", "freq_hz": 10}, ["body", "anchor", "axis"]),
    ({"kind": "section", "section": "appendix"}, ["body", "anchor", "section"]),
    ({"kind": "section"}, ["body", "anchor", "section"]),
    ({"kind": "margin", "axis": "Fx"}, ["body", "anchor", "kind"]),
    ({"kind": "axis", "axis": "Fx", "colour": "red"}, ["body", "anchor", "colour"]),
]


@pytest.mark.parametrize(
    ("anchor", "loc"),
    INVALID_ANCHORS,
    ids=[f"{a.get('kind')}-{loc[-1]}-{i}" for i, (a, loc) in enumerate(INVALID_ANCHORS)],
)
def test_invalid_anchors_are_422_naming_the_field(
    world: World, open_version: str, anchor: dict[str, Any], loc: list[str]
) -> None:
    before = len(world.reviewer.get(f"{open_version}/comments").json()["items"])
    r = _post(world, open_version, body="look here", anchor=anchor)
    assert r.status_code == 422, r.text
    assert loc in [e["loc"] for e in r.json()["errors"]], r.json()["errors"]
    assert len(world.reviewer.get(f"{open_version}/comments").json()["items"]) == before  # nothing half-saved


def test_a_frequency_must_be_finite(world: World, open_version: str) -> None:
    r = world.reviewer.post(
        f"{open_version}/comments",
        content=b'{"body": "x", "anchor": {"kind": "line", "axis": "Fx", "freq_hz": Infinity}}',
        headers={"content-type": "application/json"},
    )
    assert r.status_code == 422


@pytest.mark.parametrize("body", ["", "   \n", "x" * 20_001])
def test_the_body_must_say_something(world: World, open_version: str, body: str) -> None:
    r = _post(world, open_version, body=body)
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "body"]


def test_threads_replies_and_resolution(world: World) -> None:
    model_id = new_model(world, "threads")
    version_id = new_version(world, model_id)
    apply(world, model_id, version_id, "submit", "start_review")
    path = version_path(world, model_id, version_id)
    root = _post(
        world, path, body="Fx 20 Hz: which bearing?", anchor={"kind": "line", "axis": "Fx", "freq_hz": 20.0}
    ).json()
    other = _post(
        world, path, body="usage: which speeds?", anchor={"kind": "section", "section": "usage"}
    ).json()
    reply = _post(world, path, "supplier_a", body="the cage, 0.4 × shaft", parent_id=root["id"]).json()
    assert reply["parent_id"] == root["id"] and reply["anchor"] is None
    # a reply to a reply hangs on the root
    again = _post(world, path, "reviewer", body="thanks", parent_id=reply["id"]).json()
    assert again["parent_id"] == root["id"]
    r = _post(
        world, path, "supplier_a", body="x", parent_id=reply["id"], anchor={"kind": "axis", "axis": "Fx"}
    )
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "anchor"]
    elsewhere = new_version(world, model_id)
    foreign = _post(world, version_path(world, model_id, elsewhere), body="on the draft").json()
    r = _post(world, path, body="x", parent_id=foreign["id"])
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "parent_id"]

    threads = world.clients["viewer"].get(f"{path}/comments").json()["items"]
    assert [t["id"] for t in threads] == [root["id"], other["id"]]
    assert [r["id"] for r in threads[0]["replies"]] == [reply["id"], again["id"]]
    assert threads[0]["author"]["id"] == str(world.demo.user_ids["reviewer"])
    assert threads[0]["replies"][0]["author"]["id"] == str(world.demo.user_ids["supplier_a"])
    assert threads[1]["replies"] == [] and threads[0]["resolved_at"] is None

    # resolve / reopen at the root (the supplier may resolve too); idempotent
    r = world.a.post(f"{world.base}/comments/{root['id']}/resolve")
    assert r.status_code == 200, r.text
    resolved = r.json()
    assert resolved["resolved_at"] and resolved["resolved_by"]["id"] == str(world.demo.user_ids["supplier_a"])
    assert [x["id"] for x in resolved["replies"]] == [reply["id"], again["id"]]
    assert (
        world.reviewer.post(f"{world.base}/comments/{root['id']}/resolve").json()["resolved_at"]
        == resolved["resolved_at"]
    )
    r = world.reviewer.post(f"{world.base}/comments/{reply['id']}/resolve")
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["path", "comment_id"]
    r = world.reviewer.post(f"{world.base}/comments/{root['id']}/reopen")
    assert r.status_code == 200 and r.json()["resolved_at"] is None and r.json()["resolved_by"] is None
    assert world.reviewer.post(f"{world.base}/comments/{root['id']}/reopen").status_code == 200
    for role in ("viewer", "admin"):
        assert world.clients[role].post(f"{world.base}/comments/{root['id']}/resolve").status_code == 403
    assert world.reviewer.post(f"{world.base}/comments/{root['id']}/resolve").status_code == 200
    # the audit log has every change, with the model's id
    audit = world.reviewer.get(
        f"{world.base}/audit", params={"model_id": model_id, "action": "review_comment.*", "limit": 100}
    ).json()
    assert sorted(e["action"] for e in audit["items"]) == sorted(
        ["review_comment.created"] * 5 + ["review_comment.resolved"] * 2 + ["review_comment.reopened"]
    )


def test_only_the_author_edits(world: World) -> None:
    model_id = new_model(world, "edits")
    version_id = new_version(world, model_id)
    path = version_path(world, model_id, version_id)
    mine = _post(world, path, "supplier_a", body="draft note").json()  # a draft can be commented on
    r = world.a.patch(f"{world.base}/comments/{mine['id']}", json={"body": "draft note, corrected"})
    assert r.status_code == 200 and r.json()["body"] == "draft note, corrected"
    assert r.json()["updated_at"] >= mine["updated_at"]
    r = world.reviewer.patch(f"{world.base}/comments/{mine['id']}", json={"body": "not yours"})
    assert r.status_code == 403
    assert (
        world.clients["viewer"].patch(f"{world.base}/comments/{mine['id']}", json={"body": "x"}).status_code
        == 403
    )
    r = world.a.patch(f"{world.base}/comments/{mine['id']}", json={"body": " "})
    assert r.status_code == 422
    assert world.a.get(f"{path}/comments").json()["items"][0]["body"] == "draft note, corrected"


def test_comments_on_a_closed_version_are_409(world: World) -> None:
    model_id = new_model(world, "closed")
    version_id = new_version(world, model_id)
    apply(world, model_id, version_id, "submit", "start_review")
    path = version_path(world, model_id, version_id)
    root = _post(world, path, body="one question").json()
    mine = _post(world, path, "supplier_a", body="an answer", parent_id=root["id"]).json()
    apply(world, model_id, version_id, "request_changes")
    for r in (
        _post(world, path, body="too late"),
        _post(world, path, "supplier_a", body="too late", parent_id=root["id"]),
        world.a.patch(f"{world.base}/comments/{mine['id']}", json={"body": "changed"}),
        world.reviewer.post(f"{world.base}/comments/{root['id']}/resolve"),
        world.reviewer.post(f"{world.base}/comments/{root['id']}/reopen"),
    ):
        assert r.status_code == 409, r.text
        assert r.json()["state"] == "changes_requested"
    threads = world.reviewer.get(f"{path}/comments").json()["items"]  # still readable
    assert len(threads) == 1 and threads[0]["replies"][0]["body"] == "an answer"


def test_the_other_supplier_sees_no_comment(world: World, open_version: str) -> None:
    root = _post(world, open_version, body="for supplier A only").json()
    b = world.clients["supplier_b"]
    assert b.get(f"{open_version}/comments").status_code == 404
    assert _post(world, open_version, "supplier_b", body="hello").status_code == 404
    for r in (
        b.patch(f"{world.base}/comments/{root['id']}", json={"body": "x"}),
        b.post(f"{world.base}/comments/{root['id']}/resolve"),
        b.post(f"{world.base}/comments/{root['id']}/reopen"),
    ):
        assert r.status_code == 404
    assert (
        world.reviewer.patch(
            f"{world.base}/comments/00000000-0000-0000-0000-000000000000", json={"body": "x"}
        ).status_code
        == 404
    )
