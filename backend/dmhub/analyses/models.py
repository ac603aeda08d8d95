"""Analysis result rows: what was computed, from what, with which parameters and software, and where the
arrays are (an immutable HDF5 blob named by its SHA-256)."""

from __future__ import annotations

import uuid
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.jobs.results import ResultRow


class Analysis(ResultRow, Base):
    """One result of an analysis job. Written in the transaction that marks the job succeeded, never
    changed afterwards.

    ``job_id`` is not a foreign key on purpose: a result outlives the bookkeeping of the job that produced
    it (jobs may be pruned); the job row, while it exists, points back with ``analysis_id``."""

    __tablename__ = "analyses"
    audit_type = "analysis"
    __table_args__ = (sa.Index("ix_analyses_project_created", "project_id", "created_at"),)

    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    equipment_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("equipment.id", ondelete="CASCADE"), index=True
    )
    organisation_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("organisations.id"), index=True)
    kind: Mapped[str] = mapped_column(sa.String(32), index=True)
    resolved: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
