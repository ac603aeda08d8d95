"""Budget rows (issue #21): the spacecraft configuration of a project — installations, operating
scenarios, evaluation points —, its uploaded transfer functions, and the results of ``budget.analyse``.

An installation names a disturbance model and, optionally, one version of it; without a version the
analysis takes the model's approved version at the time it runs (a chosen version that is not approved is
used as chosen and flagged ``draft`` in every result). ``rotation`` is the interface → spacecraft rotation
R (row-major 3×3, checked proper when written) and ``position_m`` the interface point r in the spacecraft
frame; together they give T = [[R, 0], [[r]×R, R]] (:func:`dmhub.science.budget.frames.wrench_transform`).
"""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow
from dmhub.jobs.results import ResultRow


class _Owned:
    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    created_by_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, onupdate=utcnow)


class BudgetInstallation(_Owned, Base):
    """One source on the spacecraft (one of four identical wheels is one installation)."""

    __tablename__ = "budget_installations"
    audit_type = "budget_installation"
    __table_args__ = (
        sa.UniqueConstraint("project_id", "label", name="uq_budget_installations_label"),
        sa.Index("ix_budget_installations_project_created", "project_id", "created_at", "id"),
    )

    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    label: Mapped[str] = mapped_column(sa.String(64))
    group: Mapped[str] = mapped_column(sa.String(64), default="")  # identical units ("RWA")
    model_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("disturbance_models.id", ondelete="CASCADE"), index=True
    )
    model_version_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("model_versions.id", ondelete="SET NULL"), nullable=True
    )
    position_m: Mapped[list[float]] = mapped_column(sa.JSON)
    rotation: Mapped[list[list[float]]] = mapped_column(sa.JSON)
    description: Mapped[str] = mapped_column(sa.Text, default="")


class BudgetScenario(_Owned, Base):
    """An operating scenario: per installation on/off, a speed or a speed range with a step, a duty."""

    __tablename__ = "budget_scenarios"
    audit_type = "budget_scenario"
    __table_args__ = (
        sa.UniqueConstraint("project_id", "name", name="uq_budget_scenarios_name"),
        sa.Index("ix_budget_scenarios_project_created", "project_id", "created_at", "id"),
    )

    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    name: Mapped[str] = mapped_column(sa.String(200))
    description: Mapped[str] = mapped_column(sa.Text, default="")
    # [{installation_id, on, speed_rpm, speed_range_rpm, speed_step_rpm, duty}]
    entries: Mapped[list[dict[str, Any]]] = mapped_column(sa.JSON)


class BudgetEvaluationPoint(_Owned, Base):
    """A point whose response is judged: its outputs (LOS angles [rad], accelerations [m/s²]) and the
    pointing-stability requirements of each output."""

    __tablename__ = "budget_evaluation_points"
    audit_type = "budget_evaluation_point"
    __table_args__ = (
        sa.UniqueConstraint("project_id", "name", name="uq_budget_evaluation_points_name"),
        sa.Index("ix_budget_evaluation_points_project_created", "project_id", "created_at", "id"),
    )

    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    name: Mapped[str] = mapped_column(sa.String(64))
    description: Mapped[str] = mapped_column(sa.Text, default="")
    # [{name, quantity, unit, requirements: [{metric, window_s, averaging_window_s, limit}]}]
    outputs: Mapped[list[dict[str, Any]]] = mapped_column(sa.JSON)


class BudgetTransferFunction(_Owned, Base):
    """Uploaded H(f) (and optionally ˢM(f), ᴰM(f)), stored as a canonical HDF5 blob (``sha256``)."""

    __tablename__ = "budget_transfer_functions"
    audit_type = "budget_transfer_function"
    __table_args__ = (
        sa.UniqueConstraint("project_id", "name", name="uq_budget_transfer_functions_name"),
        sa.Index("ix_budget_transfer_functions_project_created", "project_id", "created_at", "id"),
    )

    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    name: Mapped[str] = mapped_column(sa.String(200))
    description: Mapped[str] = mapped_column(sa.Text, default="")
    source_format: Mapped[str] = mapped_column(sa.String(16))  # hdf5 | mat | uff
    filename: Mapped[str] = mapped_column(sa.String(255), default="")
    sha256: Mapped[str] = mapped_column(sa.String(64), index=True)
    size_bytes: Mapped[int] = mapped_column(sa.BigInteger)
    n_freq: Mapped[int] = mapped_column(sa.Integer)
    f_min_hz: Mapped[float] = mapped_column(sa.Float)
    f_max_hz: Mapped[float] = mapped_column(sa.Float)
    outputs: Mapped[list[str]] = mapped_column(sa.JSON)  # "point.output", in H's row order
    inputs: Mapped[list[str]] = mapped_column(sa.JSON)  # "label.DOF", in H's column order
    units: Mapped[list[list[str]]] = mapped_column(sa.JSON)  # (M, 6N) unit of each entry of H
    has_structure_mass: Mapped[bool] = mapped_column(sa.Boolean, default=False)
    has_source_mass: Mapped[bool] = mapped_column(sa.Boolean, default=False)


class BudgetResult(ResultRow, Base):
    """One finished ``budget.analyse`` job; never changed afterwards (``stale`` is computed on read)."""

    __tablename__ = "budget_results"
    audit_type = "budget_result"
    __table_args__ = (sa.Index("ix_budget_results_project_created", "project_id", "created_at", "id"),)

    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    scenario_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("budget_scenarios.id", ondelete="SET NULL"), nullable=True, index=True
    )
    transfer_function_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("budget_transfer_functions.id", ondelete="SET NULL"), nullable=True
    )
    verdict: Mapped[str] = mapped_column(sa.String(16))  # pass | fail
    draft: Mapped[bool] = mapped_column(sa.Boolean, default=False)  # a draft model version was used
    version_ids: Mapped[list[str]] = mapped_column(sa.JSON)  # the model versions used (for staleness)
