"""Compliance results: one row per finished ``compliance`` job, written in the transaction that marks the
job succeeded and never changed afterwards.

The requirement is kept as a snapshot (``requirement`` + ``requirement_sha256``), so a result still reads
the same after its requirement set was edited or deleted; the per-point arrays (value, limit, margin,
verdict per bin or line, per envelope line and axis) are in an immutable HDF5 blob (``result_sha256``).
"""

from __future__ import annotations

import uuid
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.jobs.results import ResultRow


class ComplianceResult(ResultRow, Base):
    __tablename__ = "compliance_results"
    audit_type = "compliance_result"
    __table_args__ = (sa.Index("ix_compliance_results_project_created", "project_id", "created_at"),)

    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    equipment_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("equipment.id", ondelete="CASCADE"), index=True
    )
    organisation_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("organisations.id"), index=True)
    requirement_set_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("requirement_sets.id", ondelete="SET NULL"), nullable=True, index=True
    )
    requirement: Mapped[dict[str, Any]] = mapped_column(sa.JSON)  # snapshot: Requirement.to_dict()
    requirement_sha256: Mapped[str] = mapped_column(sa.String(64))
    subject_kind: Mapped[str] = mapped_column(sa.String(32))  # analysis | model_version
    subject_id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, index=True)
    verdict: Mapped[str] = mapped_column(sa.String(16))  # fail | pass | not_assessable
    result_sha256: Mapped[str] = mapped_column(sa.String(64))  # not indexed in this table (migration 0006)
