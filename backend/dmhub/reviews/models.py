"""Review rows: every state transition of a model version (the decision record) and the comment threads.

A version's current state is ``ModelVersion.state``; ``model_version_transitions`` keeps every change of
it with the actor and the reason, in order, so a version's history (and a model's) can be read back
without the audit log. The states and who may move between them are in :mod:`dmhub.disturbance_models.lifecycle`.
"""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class VersionTransition(Base):
    """One state change of a model version: ``action`` moved it from ``from_state`` to ``to_state``.

    ``reason`` is the decision record's text (required for approval, requested changes and withdrawal);
    ``details`` holds what else the decision recorded (e.g. the version an approval superseded)."""

    __tablename__ = "model_version_transitions"
    audit_type = "model_version_transition"

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    version_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("model_versions.id", ondelete="CASCADE"), index=True
    )
    model_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("disturbance_models.id", ondelete="CASCADE"), index=True
    )
    action: Mapped[str] = mapped_column(sa.String(32))
    from_state: Mapped[str] = mapped_column(sa.String(24))
    to_state: Mapped[str] = mapped_column(sa.String(24))
    reason: Mapped[str] = mapped_column(sa.Text, default="")
    details: Mapped[dict[str, Any]] = mapped_column(sa.JSON, default=dict)
    actor_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)


class ReviewComment(Base):
    """A comment on a model version; ``parent_id`` makes threads (a reply's parent is the thread's root).

    ``anchor`` is null (the whole version) or one of ``{"kind": "axis", "axis"}``, ``{"kind":
    "frequency_range", "axis"?, "f_min_hz", "f_max_hz"}``, ``{"kind": "line", "axis", "freq_hz"}``,
    ``{"kind": "section", "section"}``. A thread is resolved (and reopened) at its root."""

    __tablename__ = "review_comments"
    audit_type = "review_comment"

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    version_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("model_versions.id", ondelete="CASCADE"), index=True
    )
    parent_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("review_comments.id", ondelete="CASCADE"), nullable=True, index=True
    )
    author_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    body: Mapped[str] = mapped_column(sa.Text)
    anchor: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON, nullable=True)
    resolved_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
    resolved_by_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, onupdate=utcnow)
