"""Applying review transitions, and reading a model's review record back: transitions, history, the inbox,
the approved versions pipelines fetch.

:func:`apply_transition` is the one way a version changes state. In one transaction it

1. locks the rows the decision depends on (``SELECT … FOR UPDATE``: the equipment for an approval, so two
   approvals of the same equipment and item are serialised; the model, so two submissions of one model
   are; the version itself, so two concurrent decisions on it cannot both win on PostgreSQL — SQLite
   serialises writers on its own);
2. checks the caller's role (403), the state (409 with ``state`` and ``allowed_actions``), the reason
   (422), and for a submission the description document (409 listing what is missing) and that no other
   version of the model is waiting for review (409);
3. writes the new state, a :class:`~dmhub.reviews.models.VersionTransition` row (the decision record) and
   the audit record ``model_version.<action>`` with ``{model_id, from_state, to_state, reason}``;
4. on approval moves the previously approved version of the same equipment and requirement item (of any
   model) to ``superseded``, with its own transition row (action ``supersede``, actor the approver,
   ``details.superseded_by``) and audit record.
"""

from __future__ import annotations

import uuid
from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Session, aliased

from dmhub.audit import service as audit
from dmhub.audit.models import AuditEvent
from dmhub.auth.models import User
from dmhub.auth.roles import Permission
from dmhub.core.errors import ProblemError
from dmhub.core.principal import Principal
from dmhub.core.sqltypes import utcnow
from dmhub.disturbance_models import lifecycle
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.equipment.models import Equipment
from dmhub.model_documents import completeness
from dmhub.model_documents.models import ModelAttachment, ModelDocument
from dmhub.projects.access import ProjectAccess
from dmhub.reviews import approval
from dmhub.reviews.models import ReviewComment, VersionTransition

# --- applying a transition -------------------------------------------------------------------------------


def _lock(session: Session, entity: Any, row_id: uuid.UUID) -> Any:
    """The row, re-read under ``SELECT … FOR UPDATE`` (a no-op on SQLite), overwriting what the session
    had loaded before the lock was taken."""
    return session.scalars(
        sa.select(entity)
        .where(entity.id == row_id)
        .with_for_update()
        .execution_options(populate_existing=True)
    ).one()


def _reason_error(msg: str) -> ProblemError:
    return ProblemError(422, f"reason: {msg}", errors=[{"loc": ["body", "reason"], "msg": msg}])


def _check_reason(rule: lifecycle.Transition, reason: str) -> str:
    if len(reason) > lifecycle.MAX_REASON_CHARS:
        raise _reason_error(f"at most {lifecycle.MAX_REASON_CHARS} characters ({len(reason)} given)")
    if rule.reason_required and not reason.strip():
        raise _reason_error(
            f"{rule.action.replace('_', ' ')} needs a reason: say why, for the decision record"
        )
    return reason.strip()


def _state_conflict(version: ModelVersion, action: str, permissions: Collection[Permission]) -> ProblemError:
    allowed = lifecycle.allowed_actions(version.state, permissions)
    possible = lifecycle.actions_from(version.state)
    rule = lifecycle.TRANSITIONS[action]
    detail = (
        f"version {version.number} is {version.state.replace('_', ' ')}: {action.replace('_', ' ')} applies "
        f"to a version that is {' or '.join(sorted(s.replace('_', ' ') for s in rule.from_states))}"
    )
    detail += f"; from here: {', '.join(possible)}" if possible else "; no further transition is possible"
    return ProblemError(409, detail, extra={"state": version.state, "allowed_actions": allowed})


def _other_open_version(session: Session, version: ModelVersion) -> ModelVersion | None:
    return session.scalars(
        sa.select(ModelVersion).where(
            ModelVersion.model_id == version.model_id,
            ModelVersion.id != version.id,
            ModelVersion.state.in_(sorted(lifecycle.OPEN_REVIEW_STATES)),
        )
    ).first()


def _actor_id(actor: Principal | None) -> uuid.UUID | None:
    return actor.user.id if actor is not None else None


def _record(
    session: Session,
    *,
    actor: Principal | None,
    version: ModelVersion,
    model: DisturbanceModel,
    action: str,
    from_state: str,
    reason: str,
    at: datetime,
    details: dict[str, Any],
) -> VersionTransition:
    version.state = lifecycle.TRANSITIONS[action].to_state if action != lifecycle.SUPERSEDE else "superseded"
    version.state_changed_at = at
    row = VersionTransition(
        id=uuid.uuid4(),
        version_id=version.id,
        model_id=model.id,
        action=action,
        from_state=from_state,
        to_state=version.state,
        reason=reason,
        details=details,
        actor_id=_actor_id(actor),
        created_at=at,
    )
    session.add(row)
    audit.record(
        session,
        actor,
        f"model_version.{action}",
        version,
        project_id=model.project_id,
        details={
            "model_id": str(model.id),
            "version_id": str(version.id),
            "number": version.number,
            "from_state": from_state,
            "to_state": version.state,
            "reason": reason,
            **details,
        },
    )
    return row


def _supersede(
    session: Session,
    *,
    approved: ModelVersion,
    model: DisturbanceModel,
    actor: Principal | None,
    at: datetime,
) -> list[ModelVersion]:
    """Move every other approved version of the same equipment and item to ``superseded`` (normally one;
    the equipment row is locked, so there cannot be two approvals racing here)."""
    previous = session.execute(
        sa.select(ModelVersion, DisturbanceModel)
        .join(DisturbanceModel, DisturbanceModel.id == ModelVersion.model_id)
        .where(
            DisturbanceModel.equipment_id == model.equipment_id,
            DisturbanceModel.item == model.item,
            ModelVersion.state == "approved",
            ModelVersion.id != approved.id,
        )
        .order_by(ModelVersion.state_changed_at, ModelVersion.id)
        .with_for_update(of=ModelVersion)
    ).all()
    out = []
    for old, old_model in previous:
        _record(
            session,
            actor=actor,
            version=old,
            model=old_model,
            action=lifecycle.SUPERSEDE,
            from_state="approved",
            reason=f"superseded by the approval of {model.name} v{approved.number}",
            at=at,
            details={"superseded_by": str(approved.id)},
        )
        out.append(old)
    return out


def apply_transition(
    *,
    session: Session,
    version: ModelVersion,
    model: DisturbanceModel,
    action: str,
    actor: Principal | None,
    reason: str = "",
    access: ProjectAccess | None = None,
    acknowledge_verdict: bool = False,
) -> VersionTransition:
    """Apply ``action`` to ``version`` (of ``model``) and return its transition row (see the module).

    ``access`` None is a trusted caller (the demo loader, tests): no role check and no verdict
    acknowledgement asked for, but the state, reason and completeness checks and the audit record are
    the same; ``actor`` None records the system. An approval of a version whose latest compliance
    verdict is fail or not assessable needs ``acknowledge_verdict`` (409 otherwise,
    :func:`dmhub.reviews.approval.ensure_acknowledged`)."""
    rule = lifecycle.TRANSITIONS.get(action)
    if rule is None:
        raise ProblemError(
            422,
            f"action: {action!r} is not one of {', '.join(lifecycle.ACTIONS)}",
            errors=[{"loc": ["body", "action"], "msg": f"one of {', '.join(lifecycle.ACTIONS)}"}],
        )
    if access is not None:
        access.require(rule.permission)
    permissions: Collection[Permission] = access.permissions if access is not None else set(Permission)
    if action == "approve":
        _lock(session, Equipment, model.equipment_id)
    model = _lock(session, DisturbanceModel, model.id)
    version = _lock(session, ModelVersion, version.id)
    if version.state not in rule.from_states:
        raise _state_conflict(version, action, permissions)
    reason = _check_reason(rule, reason)
    if action == "approve" and access is not None:
        approval.ensure_acknowledged(session, version, acknowledge_verdict)
    if action == "submit":
        missing = completeness.missing(session, version)
        if missing:
            raise ProblemError(
                409,
                f"version {version.number} cannot be submitted: its description document is incomplete "
                f"({len(missing)} item{'s' if len(missing) != 1 else ''} missing, listed in errors)",
                errors=missing,
                extra={
                    "state": version.state,
                    "allowed_actions": lifecycle.allowed_actions(version.state, permissions),
                },
            )
        other = _other_open_version(session, version)
        if other is not None:
            raise ProblemError(
                409,
                f"version {other.number} of this model is already {other.state.replace('_', ' ')}: a model has "
                "one version under review at a time — withdraw it first or wait for the decision",
                extra={"state": version.state, "other_version_id": str(other.id), "other_state": other.state},
            )
    at = utcnow()
    from_state = version.state
    details: dict[str, Any] = {}
    superseded: list[ModelVersion] = []
    if action == "approve":
        superseded = _supersede(session, approved=version, model=model, actor=actor, at=at)
        details["supersedes"] = [str(v.id) for v in superseded]
        verdict = approval.worst(approval.latest_verdicts(session, version))
        if verdict is not None:
            details["verdict"] = verdict
        if acknowledge_verdict and verdict in approval.NEEDS_ACKNOWLEDGEMENT:
            details["verdict_acknowledged"] = True
    row = _record(
        session,
        actor=actor,
        version=version,
        model=model,
        action=action,
        from_state=from_state,
        reason=reason,
        at=at,
        details=details,
    )
    session.flush()
    return row


# --- reading the record back -----------------------------------------------------------------------------


def user_refs(session: Session, ids: Iterable[uuid.UUID | None]) -> dict[uuid.UUID, User]:
    wanted = {i for i in ids if i is not None}
    if not wanted:
        return {}
    return {u.id: u for u in session.scalars(sa.select(User).where(User.id.in_(sorted(wanted))))}


def list_transitions(*, session: Session, version: ModelVersion) -> Sequence[VersionTransition]:
    return session.scalars(
        sa.select(VersionTransition)
        .where(VersionTransition.version_id == version.id)
        .order_by(VersionTransition.created_at, VersionTransition.id)
    ).all()


@dataclass(frozen=True)
class HistoryEvent:
    at: datetime
    event: str
    version_number: int | None
    actor_id: uuid.UUID | None
    details: dict[str, Any]
    order: int = 0  # tie-break between events at the same instant (a version before its transitions)


def _document_events(
    session: Session, model: DisturbanceModel, numbers: dict[uuid.UUID, int]
) -> list[HistoryEvent]:
    """Document and attachment changes from the audit log (every edit), or — for a document written
    without an audit record — the document row's last change."""
    rows = session.scalars(
        sa.select(AuditEvent)
        .where(
            AuditEvent.project_id == model.project_id,
            sa.or_(
                AuditEvent.action.like("model\\_document.%", escape="\\"),
                AuditEvent.action.like("model\\_attachment.%", escape="\\"),
            ),
            AuditEvent.details["model_id"].as_string() == str(model.id),
        )
        .order_by(AuditEvent.occurred_at, AuditEvent.id)
    ).all()
    docs = {
        d.id: d
        for d in session.scalars(sa.select(ModelDocument).where(ModelDocument.version_id.in_(list(numbers))))
    }
    attachment_versions = {
        row[0]: row[1]
        for row in session.execute(
            sa.select(ModelAttachment.id, ModelAttachment.version_id).where(
                ModelAttachment.version_id.in_(list(numbers))
            )
        )
    }
    out: list[HistoryEvent] = []
    audited: set[uuid.UUID] = set()
    for e in rows:
        version_id = _version_of_event(e, docs, attachment_versions)
        if version_id is not None and e.action.startswith("model_document."):
            audited.add(version_id)
        kind, _, verb = e.action.partition(".")
        event = "document_edited" if kind == "model_document" else f"attachment_{verb}"
        out.append(
            HistoryEvent(
                at=e.occurred_at,
                event=event,
                version_number=numbers.get(version_id) if version_id else None,
                actor_id=e.actor_user_id,
                details={k: v for k, v in (e.details or {}).items() if k != "model_id"}
                | {"action": e.action},
                order=2,
            )
        )
    for doc in docs.values():
        if doc.version_id not in audited:
            out.append(
                HistoryEvent(
                    at=doc.updated_at,
                    event="document_edited",
                    version_number=numbers.get(doc.version_id),
                    actor_id=doc.updated_by_id,
                    details={"title": doc.title},
                    order=2,
                )
            )
    return out


def _version_of_event(
    e: AuditEvent, docs: dict[uuid.UUID, ModelDocument], attachments: dict[uuid.UUID, uuid.UUID]
) -> uuid.UUID | None:
    raw = (e.details or {}).get("version_id")
    candidates = [raw] if raw else []
    if e.object_type == "model_version":
        candidates.append(e.object_id)
    for value in candidates:
        try:
            return uuid.UUID(str(value))
        except ValueError:
            continue
    try:
        object_id = uuid.UUID(str(e.object_id))
    except ValueError:
        return None
    if e.object_type == "model_document" and object_id in docs:
        return docs[object_id].version_id
    if e.object_type == "model_attachment":
        return attachments.get(object_id)
    return None


def history(*, session: Session, model: DisturbanceModel) -> list[HistoryEvent]:
    """The model's history, oldest first: created, each version created, document edits, every transition
    (the decision records), comments and resolutions."""
    versions = session.scalars(
        sa.select(ModelVersion).where(ModelVersion.model_id == model.id).order_by(ModelVersion.number)
    ).all()
    numbers = {v.id: v.number for v in versions}
    events = [
        HistoryEvent(
            at=model.created_at,
            event="model_created",
            version_number=None,
            actor_id=model.created_by_id,
            details={"name": model.name, "item": model.item},
        )
    ]
    for v in versions:
        events.append(
            HistoryEvent(
                at=v.created_at,
                event="version_created",
                version_number=v.number,
                actor_id=v.created_by_id,
                details={
                    "version_id": str(v.id),
                    "method": (v.provenance or {}).get("method"),
                    "content_sha256": v.content_sha256,
                },
                order=1,
            )
        )
    if numbers:
        events.extend(_document_events(session, model, numbers))
    for t in session.scalars(sa.select(VersionTransition).where(VersionTransition.model_id == model.id)):
        events.append(
            HistoryEvent(
                at=t.created_at,
                event=t.action,
                version_number=numbers.get(t.version_id),
                actor_id=t.actor_id,
                details={
                    "version_id": str(t.version_id),
                    "from_state": t.from_state,
                    "to_state": t.to_state,
                    "reason": t.reason,
                    **(t.details or {}),
                },
                order=3,
            )
        )
    if numbers:
        comments = session.scalars(
            sa.select(ReviewComment).where(ReviewComment.version_id.in_(list(numbers)))
        ).all()
        for c in comments:
            events.append(
                HistoryEvent(
                    at=c.created_at,
                    event="reply" if c.parent_id else "comment",
                    version_number=numbers.get(c.version_id),
                    actor_id=c.author_id,
                    details={
                        "comment_id": str(c.id),
                        "parent_id": str(c.parent_id) if c.parent_id else None,
                        "anchor": c.anchor,
                        "body": c.body,
                    },
                    order=4,
                )
            )
            if c.resolved_at is not None:
                events.append(
                    HistoryEvent(
                        at=c.resolved_at,
                        event="thread_resolved",
                        version_number=numbers.get(c.version_id),
                        actor_id=c.resolved_by_id,
                        details={"comment_id": str(c.id)},
                        order=5,
                    )
                )
    events.sort(key=lambda e: (e.at, e.order))
    return events


# --- what pipelines fetch, and the inbox -----------------------------------------------------------------


def approved_versions(
    *, session: Session, equipment: Equipment, item: str | None = None
) -> list[tuple[ModelVersion, DisturbanceModel]]:
    """The current approved version of each model of ``equipment`` (one per requirement item: approving
    supersedes the previous one), by item and model name."""
    where = [DisturbanceModel.equipment_id == equipment.id, ModelVersion.state == "approved"]
    if item is not None:
        where.append(DisturbanceModel.item == item)
    rows = session.execute(
        sa.select(ModelVersion, DisturbanceModel)
        .join(DisturbanceModel, DisturbanceModel.id == ModelVersion.model_id)
        .where(*where)
        .order_by(DisturbanceModel.item, DisturbanceModel.name, ModelVersion.number)
    ).all()
    return [(v, m) for v, m in rows]


@dataclass(frozen=True)
class InboxEntry:
    version: ModelVersion
    model: DisturbanceModel
    equipment: Equipment
    open_threads: int


def open_thread_counts(session: Session, version_ids: Sequence[uuid.UUID]) -> dict[uuid.UUID, int]:
    if not version_ids:
        return {}
    rows = session.execute(
        sa.select(ReviewComment.version_id, sa.func.count())
        .where(
            ReviewComment.version_id.in_(list(version_ids)),
            ReviewComment.parent_id.is_(None),
            ReviewComment.resolved_at.is_(None),
        )
        .group_by(ReviewComment.version_id)
    ).all()
    return {row[0]: int(row[1]) for row in rows}


def _entries(
    session: Session,
    *,
    project_id: uuid.UUID,
    organisation_id: uuid.UUID | None,
    states: Collection[str],
    latest_only: bool = False,
) -> list[InboxEntry]:
    where = [DisturbanceModel.project_id == project_id, ModelVersion.state.in_(sorted(states))]
    if organisation_id is not None:
        where.append(DisturbanceModel.organisation_id == organisation_id)
    if latest_only:
        later = aliased(ModelVersion)
        newer = (
            sa.select(later.id)
            .where(later.model_id == ModelVersion.model_id, later.number > ModelVersion.number)
            .exists()
        )
        where.append(~newer)
    rows = session.execute(
        sa.select(ModelVersion, DisturbanceModel, Equipment)
        .join(DisturbanceModel, DisturbanceModel.id == ModelVersion.model_id)
        .join(Equipment, Equipment.id == DisturbanceModel.equipment_id)
        .where(*where)
        .order_by(ModelVersion.state_changed_at, ModelVersion.id)
    ).all()
    counts = open_thread_counts(session, [v.id for v, _, _ in rows])
    return [InboxEntry(v, m, e, counts.get(v.id, 0)) for v, m, e in rows]


def inbox(*, session: Session, access: ProjectAccess) -> dict[str, list[InboxEntry]]:
    """What waits for the caller, oldest first: for reviewers (``model:review``) every version submitted
    or in review; for suppliers (``model:write``, their organisation's) the versions sent back that have no
    newer version yet, and their own versions waiting for a decision. Other roles have nothing to act on."""
    project_id = access.project.id
    scope = access.organisation_scope
    out: dict[str, list[InboxEntry]] = {"awaiting_review": [], "sent_back": [], "submitted": []}
    if access.has(Permission.MODEL_REVIEW):
        out["awaiting_review"] = _entries(
            session, project_id=project_id, organisation_id=scope, states=lifecycle.OPEN_REVIEW_STATES
        )
    if access.has(Permission.MODEL_WRITE):
        out["sent_back"] = _entries(
            session,
            project_id=project_id,
            organisation_id=scope,
            states={"changes_requested"},
            latest_only=True,
        )
        out["submitted"] = _entries(
            session, project_id=project_id, organisation_id=scope, states=lifecycle.OPEN_REVIEW_STATES
        )
    return out
