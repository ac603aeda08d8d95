"""Review comments: threads on a model version, optionally anchored to an axis, a frequency range, a line or
a document section; resolved and reopened at the thread's first comment.

Anchors are structured (the UI makes them from a click on a figure point or a document section; nobody
types them) and checked against the version they are written on (an axis must be one of its axes, a range
must have ``0 ≤ f_min_hz < f_max_hz``, a line's or a figure point's frequency > 0, a section one of the
four of the description document, a figure one of the version page's) and stored in a normal form
holding only the keys of their kind. The column is JSON: the ``figure`` kind added no column and every
stored anchor of the older kinds reads as before (no migration). A reply belongs to its thread: its parent is always
the thread's root (a reply to a reply is attached to the root) and it carries no anchor of its own.
Nothing about the comments of a version whose review is over (:data:`~dmhub.disturbance_models.lifecycle.
CLOSED_STATES`) changes any more: 409. Only a comment's author may edit its text.
"""

from __future__ import annotations

import math
import uuid
from collections.abc import Sequence
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.audit import service as audit
from dmhub.core.errors import ProblemError
from dmhub.core.principal import Principal
from dmhub.core.sqltypes import utcnow
from dmhub.disturbance_models import lifecycle
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.reviews.models import ReviewComment
from dmhub.reviews.schemas import DOCUMENT_SECTIONS, AnchorIn, CommentCreate

#: The fields each anchor kind needs (required) and may have (optional).
ANCHOR_FIELDS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "axis": (("axis",), ()),
    "frequency_range": (("f_min_hz", "f_max_hz"), ("axis",)),
    "line": (("axis", "freq_hz"), ()),
    "section": (("section",), ()),
    "figure": (("figure", "axis", "freq_hz"), ()),
}
_ALL_FIELDS = ("figure", "axis", "f_min_hz", "f_max_hz", "freq_hz", "section")


def _invalid(errors: list[dict[str, Any]]) -> ProblemError:
    first = errors[0]
    where = ".".join(str(p) for p in first["loc"])
    return ProblemError(422, f"{where}: {first['msg']}", errors=errors)


def normalised_anchor(anchor: AnchorIn, version: ModelVersion) -> dict[str, Any]:
    """The anchor as stored, or 422 naming each offending field (``["body", "anchor", field]``)."""
    loc = ["body", "anchor"]
    required, optional = ANCHOR_FIELDS[anchor.kind]
    given = {name: getattr(anchor, name) for name in _ALL_FIELDS if getattr(anchor, name) is not None}
    errors: list[dict[str, Any]] = []
    for name in required:
        if name not in given:
            errors.append({"loc": [*loc, name], "msg": f"a {anchor.kind} anchor needs {name}"})
    for name in given:
        if name not in required and name not in optional:
            errors.append({"loc": [*loc, name], "msg": f"{name} does not belong to a {anchor.kind} anchor"})
    axes = [str(d.get("axis")) for d in version.representations]
    if "axis" in given and given["axis"] not in axes:
        errors.append(
            {
                "loc": [*loc, "axis"],
                "msg": f"axis {given['axis']!r} is not an axis of version {version.number} "
                f"(it has {', '.join(axes)})",
            }
        )
    for name in ("f_min_hz", "f_max_hz", "freq_hz"):
        value = given.get(name)
        if value is not None and not math.isfinite(value):
            errors.append({"loc": [*loc, name], "msg": f"{name} must be a finite number of hertz"})
    f_min, f_max = given.get("f_min_hz"), given.get("f_max_hz")
    if f_min is not None and math.isfinite(f_min) and f_min < 0:
        errors.append({"loc": [*loc, "f_min_hz"], "msg": f"f_min_hz={f_min:g} must be ≥ 0 Hz"})
    if (
        f_min is not None
        and f_max is not None
        and math.isfinite(f_min)
        and math.isfinite(f_max)
        and not f_min < f_max
    ):
        errors.append(
            {"loc": [*loc, "f_max_hz"], "msg": f"f_max_hz={f_max:g} must be above f_min_hz={f_min:g}"}
        )
    freq = given.get("freq_hz")
    if freq is not None and math.isfinite(freq) and (freq <= 0 if anchor.kind == "line" else freq < 0):
        errors.append(
            {
                "loc": [*loc, "freq_hz"],
                "msg": f"freq_hz={freq:g} must be > 0 Hz (a line's frequency)"
                if anchor.kind == "line"
                else f"freq_hz={freq:g} must be ≥ 0 Hz (the frequency of the point clicked)",
            }
        )
    if "section" in given and given["section"] not in DOCUMENT_SECTIONS:
        errors.append(
            {
                "loc": [*loc, "section"],
                "msg": f"section {given['section']!r} is not one of {', '.join(DOCUMENT_SECTIONS)}",
            }
        )
    if errors:
        raise _invalid(errors)
    return {"kind": anchor.kind, **{k: v for k, v in given.items()}}


def list_threads(
    *, session: Session, version: ModelVersion
) -> list[tuple[ReviewComment, list[ReviewComment]]]:
    """Every thread of the version, oldest first, each with its replies oldest first."""
    rows = session.scalars(
        sa.select(ReviewComment)
        .where(ReviewComment.version_id == version.id)
        .order_by(ReviewComment.created_at, ReviewComment.id)
    ).all()
    replies: dict[uuid.UUID, list[ReviewComment]] = {}
    for c in rows:
        if c.parent_id is not None:
            replies.setdefault(c.parent_id, []).append(c)
    return [(c, replies.get(c.id, [])) for c in rows if c.parent_id is None]


def replies_of(session: Session, root: ReviewComment) -> list[ReviewComment]:
    return list(
        session.scalars(
            sa.select(ReviewComment)
            .where(ReviewComment.parent_id == root.id)
            .order_by(ReviewComment.created_at, ReviewComment.id)
        ).all()
    )


def _audit(
    session: Session,
    actor: Principal,
    verb: str,
    comment: ReviewComment,
    version: ModelVersion,
    model: DisturbanceModel,
    **details: Any,
) -> None:
    audit.record(
        session,
        actor,
        f"review_comment.{verb}",
        comment,
        project_id=model.project_id,
        details={
            "model_id": str(model.id),
            "version_id": str(version.id),
            "number": version.number,
            **details,
        },
    )


def create(
    *,
    session: Session,
    version: ModelVersion,
    model: DisturbanceModel,
    data: CommentCreate,
    actor: Principal,
) -> ReviewComment:
    lifecycle.ensure_open_for_comments(version)
    parent_id = None
    if data.parent_id is not None:
        parent = session.get(ReviewComment, data.parent_id)
        if parent is None or parent.version_id != version.id:
            raise ProblemError(
                422,
                f"parent_id: there is no comment {data.parent_id} on version {version.number}",
                errors=[{"loc": ["body", "parent_id"], "msg": "not a comment of this version"}],
            )
        parent_id = parent.parent_id or parent.id  # a thread is one level deep: replies hang on the root
        if data.anchor is not None:
            raise ProblemError(
                422,
                "anchor: a reply belongs to its thread's anchor; anchor the thread's first comment instead",
                errors=[{"loc": ["body", "anchor"], "msg": "a reply has no anchor of its own"}],
            )
    anchor = normalised_anchor(data.anchor, version) if data.anchor is not None else None
    now = utcnow()
    comment = ReviewComment(
        id=uuid.uuid4(),
        version_id=version.id,
        parent_id=parent_id,
        author_id=actor.user.id,
        body=data.body,
        anchor=anchor,
        created_at=now,
        updated_at=now,
    )
    session.add(comment)
    session.flush()
    _audit(
        session,
        actor,
        "created",
        comment,
        version,
        model,
        parent_id=str(parent_id) if parent_id else None,
        anchor=anchor,
    )
    return comment


def update(
    *,
    session: Session,
    comment: ReviewComment,
    version: ModelVersion,
    model: DisturbanceModel,
    body: str,
    actor: Principal,
) -> ReviewComment:
    if comment.author_id != actor.user.id:
        raise ProblemError(403, "only the author of a comment can edit it; reply to it instead")
    lifecycle.ensure_open_for_comments(version)
    comment.body = body
    comment.updated_at = utcnow()
    session.flush()
    _audit(session, actor, "updated", comment, version, model)
    return comment


def _root(comment: ReviewComment, verb: str) -> None:
    if comment.parent_id is not None:
        raise ProblemError(
            422,
            f"a thread is {verb} at its first comment: this is a reply (its thread is {comment.parent_id})",
            errors=[{"loc": ["path", "comment_id"], "msg": "a reply; use the thread's first comment"}],
        )


def set_resolved(
    *,
    session: Session,
    comment: ReviewComment,
    version: ModelVersion,
    model: DisturbanceModel,
    resolved: bool,
    actor: Principal,
) -> ReviewComment:
    """Resolve or reopen a thread (idempotent: resolving a resolved thread changes nothing and records
    nothing, so two people resolving at once both succeed)."""
    _root(comment, "resolved" if resolved else "reopened")
    lifecycle.ensure_open_for_comments(version)
    if resolved == (comment.resolved_at is not None):
        return comment
    if resolved:
        comment.resolved_at = utcnow()
        comment.resolved_by_id = actor.user.id
    else:
        comment.resolved_at = None
        comment.resolved_by_id = None
    session.flush()
    _audit(session, actor, "resolved" if resolved else "reopened", comment, version, model)
    return comment


def version_and_model(session: Session, comment: ReviewComment) -> tuple[ModelVersion, DisturbanceModel]:
    version = session.get(ModelVersion, comment.version_id)
    assert version is not None
    model = session.get(DisturbanceModel, version.model_id)
    assert model is not None
    return version, model


def authors(threads: Sequence[tuple[ReviewComment, list[ReviewComment]]]) -> set[uuid.UUID | None]:
    out: set[uuid.UUID | None] = set()
    for root, replies in threads:
        for c in (root, *replies):
            out.update((c.author_id, c.resolved_by_id))
    return out
