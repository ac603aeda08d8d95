"""Result rows of the dynamics jobs (``wheel_fit``, ``gyro_validity``): what was computed, from what, with
which parameters and software, and where the arrays are (an immutable HDF5 blob named by its SHA-256, in
the layout of :mod:`dmhub.analyses.results`)."""

from __future__ import annotations

import uuid
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.jobs.results import ResultRow


class DynamicsResult(ResultRow, Base):
    """One result of a dynamics job, written in the transaction that marks the job succeeded and never
    changed afterwards.

    Unlike an analysis, a dynamics result need not belong to an equipment: a gyro validity map of the
    memo's table-1 gyro is the project's (``equipment_id`` null) and, when a supplier asked for it, that
    supplier's organisation's (``organisation_id``); null means every non-supplier member may see it.
    ``job_id`` is not a foreign key on purpose (results outlive the job bookkeeping)."""

    __tablename__ = "dynamics_results"
    audit_type = "dynamics_result"
    __table_args__ = (sa.Index("ix_dynamics_results_project_created", "project_id", "created_at"),)

    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    equipment_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("equipment.id", ondelete="CASCADE"), nullable=True, index=True
    )
    organisation_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("organisations.id"), nullable=True, index=True
    )
    kind: Mapped[str] = mapped_column(sa.String(32), index=True)
    resolved: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
