"""The audit log table. Rows are only ever inserted: the service has no update or delete, the API has no
route to change them, and the migration adds a trigger that makes the database refuse any UPDATE."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class AuditEvent(Base):
    __tablename__ = "audit_events"
    __table_args__ = (
        sa.Index("ix_audit_events_project_time", "project_id", "occurred_at"),
        sa.Index("ix_audit_events_object", "object_type", "object_id"),
    )

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    occurred_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, index=True)
    # No foreign keys: the log outlives what it talks about and must never block or cascade a delete.
    actor_user_id: Mapped[uuid.UUID | None] = mapped_column(sa.Uuid, index=True)
    actor_email: Mapped[str | None] = mapped_column(sa.String(254))
    auth_method: Mapped[str | None] = mapped_column(sa.String(16))  # session, token, cli or None
    token_id: Mapped[uuid.UUID | None] = mapped_column(sa.Uuid)
    action: Mapped[str] = mapped_column(sa.String(64), index=True)
    object_type: Mapped[str | None] = mapped_column(sa.String(64))
    object_id: Mapped[str | None] = mapped_column(sa.String(64))
    project_id: Mapped[uuid.UUID | None] = mapped_column(sa.Uuid)
    client_ip: Mapped[str | None] = mapped_column(sa.String(64))
    user_agent: Mapped[str | None] = mapped_column(sa.String(400))
    details: Mapped[dict[str, Any]] = mapped_column(sa.JSON, default=dict)
