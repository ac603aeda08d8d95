"""Writing and querying the audit log.

``record`` adds the event to the caller's session, so it is committed with the change it describes and
vanishes with it on a rollback. ``record_now`` commits at once in a transaction of its own, for events that
must be kept although the request fails (a failed sign-in). There is deliberately no update or delete.
"""

from __future__ import annotations

import re
import uuid
from collections.abc import Mapping
from dataclasses import dataclass
from datetime import date, datetime
from enum import Enum
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.audit.models import AuditEvent
from dmhub.core.db import Database
from dmhub.core.principal import Account, ClientInfo, Principal
from dmhub.core.sqltypes import utcnow

ACTION_PATTERN = re.compile(r"^[a-z][a-z0-9_]*(\.[a-z][a-z0-9_]*)+$")
_SECRET_KEY = re.compile(r"password|secret|credential", re.IGNORECASE)
REDACTED = "[redacted]"


@dataclass(frozen=True)
class ObjectRef:
    """An object named by type and id, for events about something that is not an ORM row at hand."""

    type: str
    id: str


#: Who did it: the request's principal, an account (``dmhub.auth.models.User``) or nobody (the system).
Actor = Principal | Account | None


def object_ref(obj: object) -> ObjectRef | None:
    """``audit_type`` (class attribute) or the table name, and the primary key ``id``."""
    if obj is None:
        return None
    if isinstance(obj, ObjectRef):
        return obj
    type_name = getattr(obj, "audit_type", None) or getattr(obj, "__tablename__", None)
    obj_id = getattr(obj, "id", None)
    if not type_name or obj_id is None:
        raise TypeError(f"cannot name {obj!r} in the audit log; pass an ObjectRef(type, id)")
    return ObjectRef(type=str(type_name), id=str(obj_id))


def _jsonable(value: Any, key: str = "") -> Any:
    if key and _SECRET_KEY.search(key):
        return REDACTED
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v, str(k)) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        return [_jsonable(v) for v in value]
    if isinstance(value, Enum):
        return value.value
    if isinstance(value, (uuid.UUID, datetime, date)):
        return value.isoformat() if isinstance(value, (datetime, date)) else str(value)
    if value is None or isinstance(value, (str, int, float, bool)):
        return value
    return str(value)


def record(
    session: Session,
    actor: Actor,
    action: str,
    obj: object = None,
    *,
    project_id: uuid.UUID | None = None,
    details: Mapping[str, Any] | None = None,
    client: ClientInfo | None = None,
    via: str | None = None,
) -> AuditEvent:
    """Add an audit event to ``session`` (committed or rolled back with the change it describes).

    ``action`` is ``<object>.<verb>`` in lower case (``token.created``, ``model.approved``). The project
    is taken from ``obj.project_id`` (or a project's own id) when not given. Values under keys that look
    like secrets (password, secret, credential) are replaced by ``[redacted]``.
    """
    if not ACTION_PATTERN.match(action):
        raise ValueError(f"audit action {action!r} must look like 'object.verb' in lower case")
    ref = object_ref(obj)
    if project_id is None and obj is not None and not isinstance(obj, ObjectRef):
        project_id = getattr(obj, "project_id", None)
        if project_id is None and ref is not None and ref.type == "project":
            project_id = getattr(obj, "id", None)  # an event about the project itself
    user = actor.user if isinstance(actor, Principal) else actor
    if isinstance(actor, Principal):
        client = client or actor.client
    client = client or ClientInfo()
    event = AuditEvent(
        id=uuid.uuid4(),
        occurred_at=utcnow(),
        actor_user_id=user.id if user is not None else None,
        actor_email=user.email if user is not None else None,
        auth_method=via or (actor.method if isinstance(actor, Principal) else None),
        token_id=actor.token_id if isinstance(actor, Principal) else None,
        action=action,
        object_type=ref.type if ref else None,
        object_id=ref.id if ref else None,
        project_id=project_id,
        client_ip=client.ip,
        user_agent=client.user_agent,
        details=_jsonable(dict(details or {})),
    )
    session.add(event)
    return event


def record_now(database: Database, actor: Actor, action: str, obj: object = None, **kwargs: Any) -> None:
    """Record and commit at once, in a transaction of its own (survives the caller's rollback)."""
    with database.session() as own:
        record(own, actor, action, obj, **kwargs)


def list_events(
    session: Session,
    *,
    project_id: uuid.UUID | None = None,
    actor_user_id: uuid.UUID | None = None,
    action: str | None = None,
    object_type: str | None = None,
    object_id: str | None = None,
    model_id: uuid.UUID | None = None,
    since: datetime | None = None,
    until: datetime | None = None,
    limit: int = 50,
    offset: int = 0,
) -> tuple[list[AuditEvent], int]:
    """Events matching every given filter, newest first, and the total number of matches.

    ``action`` ending in ``.*`` matches a prefix (``token.*``); ``since`` is inclusive, ``until``
    exclusive. ``model_id`` matches events whose object is that model or whose ``details.model_id`` names
    it (JSON path extraction: ``json_extract`` on SQLite, ``->>`` on PostgreSQL).
    """
    conditions: list[sa.ColumnElement[bool]] = []
    if project_id is not None:
        conditions.append(AuditEvent.project_id == project_id)
    if actor_user_id is not None:
        conditions.append(AuditEvent.actor_user_id == actor_user_id)
    if action:
        if action.endswith(".*"):
            prefix = action[:-1].replace("\\", "\\\\").replace("%", "\\%").replace("_", "\\_")
            conditions.append(AuditEvent.action.like(prefix + "%", escape="\\"))
        else:
            conditions.append(AuditEvent.action == action)
    if object_type:
        conditions.append(AuditEvent.object_type == object_type)
    if object_id:
        conditions.append(AuditEvent.object_id == object_id)
    if model_id is not None:
        conditions.append(
            sa.or_(
                AuditEvent.object_id == str(model_id),
                AuditEvent.details["model_id"].as_string() == str(model_id),
            )
        )
    if since is not None:
        conditions.append(AuditEvent.occurred_at >= since)
    if until is not None:
        conditions.append(AuditEvent.occurred_at < until)
    total = session.scalar(sa.select(sa.func.count()).select_from(AuditEvent).where(*conditions)) or 0
    rows = session.scalars(
        sa.select(AuditEvent)
        .where(*conditions)
        .order_by(AuditEvent.occurred_at.desc(), AuditEvent.id)
        .limit(limit)
        .offset(offset)
    ).all()
    return list(rows), total
