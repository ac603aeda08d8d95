"""Disturbance-model rows: a model per equipment and requirement item, and its numbered versions.

A version is immutable once written: its per-axis representations (the science dicts of
:mod:`dmhub.science.representations`), conditions of use, variation record and provenance never change,
and ``content_sha256`` is the SHA-256 of their canonical JSON (:func:`dmhub.disturbance_models.service.
content_hash`). Versions are created as ``draft``; the review workflow (issue 9) owns the other states.
"""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class DisturbanceModel(Base):
    """One disturbance model of an equipment for one requirement item (disturbance vibration, ripple …).

    ``organisation_id`` is the equipment's (copied for visibility checks and filtered lists)."""

    __tablename__ = "disturbance_models"
    audit_type = "disturbance_model"
    __table_args__ = (
        sa.Index("ix_disturbance_models_project_created", "project_id", "created_at", "id"),
        sa.UniqueConstraint("equipment_id", "item", "name", name="uq_disturbance_models_equipment_item_name"),
    )

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    equipment_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("equipment.id", ondelete="CASCADE"), index=True
    )
    organisation_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("organisations.id"), index=True)
    item: Mapped[str] = mapped_column(sa.String(32))
    name: Mapped[str] = mapped_column(sa.String(200))
    description: Mapped[str] = mapped_column(sa.Text, default="")
    created_by_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, onupdate=utcnow)


class ModelVersion(Base):
    """Version ``number`` (1, 2, …) of a model: what the supplier delivers (§9.1 A, the electronic data)."""

    __tablename__ = "model_versions"
    audit_type = "model_version"
    __table_args__ = (
        sa.Index("ix_model_versions_model_state", "model_id", "state"),
        sa.UniqueConstraint("model_id", "number", name="uq_model_versions_model_number"),
    )

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    model_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("disturbance_models.id", ondelete="CASCADE"), index=True
    )
    number: Mapped[int] = mapped_column(sa.Integer)
    # draft, submitted, in_review, approved, changes_requested, withdrawn, superseded (dmhub.disturbance_models.lifecycle)
    state: Mapped[str] = mapped_column(sa.String(24), default="draft")
    state_changed_at: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
    # conditions of use (§9.1 ④): speed range [rpm], mode, temperature range [°C], notes
    conditions: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    # one science dict per axis (representation_from_dict reads each back)
    representations: Mapped[list[dict[str, Any]]] = mapped_column(sa.JSON)
    # how unit/run variation was covered (§6.3.5): the VariationRecord and its inputs, or null
    variation: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON, nullable=True)
    # the n×n cross-spectral matrix of a continuous model (CrossSpectralMatrix.to_dict), or null
    cross_spectra: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON, nullable=True)
    # where it came from: {"method": ..., "sources": [{kind, id, sha256, ...}], "parameters": {...}}
    provenance: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    notes: Mapped[str] = mapped_column(sa.Text, default="")
    software_version: Mapped[str] = mapped_column(sa.String(200))
    content_sha256: Mapped[str] = mapped_column(sa.String(64), index=True)
    created_by_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
