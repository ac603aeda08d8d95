"""Requirement-set rows: the envelopes a project's reviewers set for one requirement item.

``lines`` holds the envelope lines as the science dicts of :class:`dmhub.science.envelope.EnvelopeLine`
(per axis: the bounded quantity with its unit and Δf, and the segments ``c·f^p`` or log-log tables);
:func:`dmhub.requirements.service.requirement_of` turns a row into a :class:`~dmhub.science.envelope.
Requirement`.
"""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class RequirementSet(Base):
    __tablename__ = "requirement_sets"
    audit_type = "requirement_set"
    __table_args__ = (
        sa.Index("ix_requirement_sets_project_created", "project_id", "created_at", "id"),
        sa.UniqueConstraint("project_id", "item", "name", name="uq_requirement_sets_item_name"),
    )

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    item: Mapped[str] = mapped_column(sa.String(32))
    name: Mapped[str] = mapped_column(sa.String(200))
    description: Mapped[str] = mapped_column(sa.Text, default="")
    source: Mapped[str] = mapped_column(sa.Text, default="")
    lines: Mapped[list[dict[str, Any]]] = mapped_column(sa.JSON)
    content_sha256: Mapped[str] = mapped_column(sa.String(64))
    created_by_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, onupdate=utcnow)
