"""Permission-matrix entries for the review workflow (see tests/auth/matrix.py).

- One comment thread on the shared matrix version per account, written by that account: editing a
  comment is for its author only, so ``{comment_id}`` is the caller's own comment (the other supplier
  gets supplier A's, which it may not see).
- A second model of supplier A's matrix equipment with a version already *submitted*: the decision
  route needs a state from which both roles that take part in a review have an action (the supplier
  withdraws, the reviewer starts the review), so ``reviews_transition`` uses that version instead of
  the shared draft.
- A third model with a version whose changes were *requested*: ``reviews_new_draft`` continues it (only
  the supplier may, once — the other personas are refused before anything is created).
- ``reviews_comments_create`` is sampled as a *reply* to supplier A's thread: the version's supplier and
  the reviewer reply, a viewer (no ``review:write``) cannot (issue #19: replies from the supplier).
"""

from __future__ import annotations

import uuid
from typing import Any

from sqlalchemy.orm import Session

from dmhub.core.sqltypes import utcnow
from dmhub.disturbance_models import schemas, service
from dmhub.disturbance_models.models import ModelVersion
from dmhub.equipment.models import Equipment
from dmhub.reviews.models import ReviewComment
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World
from tests.disturbance_models.matrix_entries import line_dicts

HIDDEN_FROM_B = PROJECT_MEMBERS - {"supplier_b"}
AUTHORS = ("supplier_a", "reviewer", "viewer", "admin", "site_admin")


def _comments(session: Session, world: World) -> None:
    version_id = world.extra["version_id"]
    comments = {}
    for key in AUTHORS:
        comment = ReviewComment(
            id=uuid.uuid4(),
            version_id=version_id,
            author_id=world.demo.user_ids[key],
            body=f"a question from {key}",
            anchor={"kind": "axis", "axis": "Fx"},
        )
        session.add(comment)
        comments[key] = comment.id
    session.flush()
    world.extra["comment_ids"] = comments


def _submitted_version(session: Session, world: World) -> None:
    equipment = session.get(Equipment, world.extra["equipment_id"])
    assert equipment is not None
    model = service.create_model(
        session=session,
        equipment=equipment,
        data=schemas.ModelCreate(item="ripple", name="Matrix model under review"),
        actor_id=world.demo.user_ids["supplier_a"],
    )
    version: ModelVersion = service.create_version(
        session=session,
        model=model,
        new=service.NewVersion(
            representations=line_dicts(),
            conditions=schemas.Conditions().model_dump(),
            variation=None,
            provenance={"method": "manual", "sources": []},
        ),
        actor_id=world.demo.user_ids["supplier_a"],
    )
    version.state = "submitted"  # as if submitted: the decisions of both roles apply from here
    version.state_changed_at = utcnow()
    session.flush()
    world.extra.update(review_model_id=model.id, review_version_id=version.id)


def _changes_requested_version(session: Session, world: World) -> None:
    equipment = session.get(Equipment, world.extra["equipment_id"])
    assert equipment is not None
    model = service.create_model(
        session=session,
        equipment=equipment,
        data=schemas.ModelCreate(item="ripple", name="Matrix model sent back"),
        actor_id=world.demo.user_ids["supplier_a"],
    )
    version: ModelVersion = service.create_version(
        session=session,
        model=model,
        new=service.NewVersion(
            representations=line_dicts(),
            conditions=schemas.Conditions().model_dump(),
            variation=None,
            provenance={"method": "manual", "sources": []},
        ),
        actor_id=world.demo.user_ids["supplier_a"],
    )
    version.state = "changes_requested"  # as if sent back: a new draft may continue it
    version.state_changed_at = utcnow()
    session.flush()
    world.extra.update(sent_back_model_id=model.id, sent_back_version_id=version.id)


WORLD_SETUP = [_comments, _submitted_version, _changes_requested_version]


def _own_comment(w: World, p: Persona) -> str:
    comments = w.extra["comment_ids"]
    return str(comments.get(p.user, comments["supplier_a"]))


PATH_TARGETS = {"comment_id": PathTarget(_own_comment, HIDDEN_FROM_B)}
ROUTE_PATH_TARGETS = {
    "reviews_transition": {
        "model_id": PathTarget(lambda w, p: str(w.extra["review_model_id"]), HIDDEN_FROM_B),
        "version_id": PathTarget(lambda w, p: str(w.extra["review_version_id"]), HIDDEN_FROM_B),
    },
    "reviews_new_draft": {
        "model_id": PathTarget(lambda w, p: str(w.extra["sent_back_model_id"]), HIDDEN_FROM_B),
        "version_id": PathTarget(lambda w, p: str(w.extra["sent_back_version_id"]), HIDDEN_FROM_B),
    },
}


def _transition(w: World, p: Persona) -> dict[str, Any]:
    if p.user == "reviewer":
        return {"json": {"action": "start_review"}}
    return {"json": {"action": "withdraw", "reason": "withdrawn in the matrix"}}


def _against(w: World, p: Persona) -> dict[str, Any]:
    return {"params": {"against": str(w.extra["version_id"])}}


SAMPLES = {
    "reviews_transition": _transition,
    "reviews_comments_create": lambda w, p: {
        "json": {"body": "a reply: Fx is right", "parent_id": str(w.extra["comment_ids"]["supplier_a"])}
    },
    "reviews_comments_update": lambda w, p: {"json": {"body": "edited in the matrix"}},
    "reviews_diff": _against,
    "reviews_diff_figure": _against,
}
