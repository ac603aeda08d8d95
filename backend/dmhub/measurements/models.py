"""Campaigns, runs, recordings (with their channel rows) and staged uploads."""

from __future__ import annotations

import datetime as dt
import uuid
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column, relationship

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class Campaign(Base):
    __tablename__ = "campaigns"
    __table_args__ = (sa.Index("ix_campaigns_equipment_date", "equipment_id", "date", "name"),)

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    equipment_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("equipment.id", ondelete="CASCADE"), index=True
    )
    name: Mapped[str] = mapped_column(sa.String(200))
    date: Mapped[dt.date] = mapped_column(sa.Date)
    facility: Mapped[str] = mapped_column(sa.String(200), default="")
    method: Mapped[str] = mapped_column(sa.String(32))
    setup: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    notes: Mapped[str] = mapped_column(sa.Text, default="")
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, onupdate=utcnow)


class Run(Base):
    __tablename__ = "runs"
    __table_args__ = (sa.Index("ix_runs_campaign_created", "campaign_id", "created_at", "id"),)

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    campaign_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("campaigns.id", ondelete="CASCADE"), index=True
    )
    name: Mapped[str] = mapped_column(sa.String(200))
    role: Mapped[str] = mapped_column(sa.String(16))
    condition: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    speed_rad_s: Mapped[float | None] = mapped_column(sa.Float, nullable=True)  # from condition, for queries
    acquisition: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    background_before_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("runs.id", ondelete="SET NULL"), nullable=True
    )
    background_after_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("runs.id", ondelete="SET NULL"), nullable=True
    )
    notes: Mapped[str] = mapped_column(sa.Text, default="")
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)


class Recording(Base):
    """An immutable recording: a canonical HDF5 blob plus these metadata rows."""

    __tablename__ = "recordings"
    __table_args__ = (
        sa.Index("ix_recordings_run_created", "run_id", "created_at", "id"),
        sa.UniqueConstraint("run_id", "content_sha256", name="uq_recordings_run_content"),
    )

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    run_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("runs.id", ondelete="CASCADE"), index=True)
    kind: Mapped[str] = mapped_column(sa.String(16))  # uploaded | interface
    original_filename: Mapped[str] = mapped_column(sa.String(255))
    source_format: Mapped[str] = mapped_column(sa.String(32))
    fs_hz: Mapped[float] = mapped_column(sa.Float)
    n_samples: Mapped[int] = mapped_column(sa.BigInteger)
    t0_s: Mapped[float] = mapped_column(sa.Float, default=0.0)
    start_time: Mapped[datetime | None] = mapped_column(UTCDateTime, nullable=True)
    """Absolute time of the first sample (UTC) when the file states it (UFF id3, TDMS wf_start_time …)."""
    content_sha256: Mapped[str] = mapped_column(sa.String(64), index=True)
    original_sha256: Mapped[str | None] = mapped_column(sa.String(64), nullable=True, index=True)
    size_bytes: Mapped[int] = mapped_column(sa.BigInteger)
    source_metadata: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    provenance: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    #: Where the samples lie in the canonical blob when they are one block of plain bytes
    #: (:func:`dmhub.ingest.canonical.sample_layout`), else None.
    sample_layout: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON, nullable=True)
    created_by_id: Mapped[uuid.UUID | None] = mapped_column(sa.ForeignKey("users.id"), nullable=True)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)

    channels: Mapped[list[RecordingChannel]] = relationship(
        order_by="RecordingChannel.index", cascade="all, delete-orphan", lazy="selectin"
    )

    @property
    def duration_s(self) -> float:
        return self.n_samples / self.fs_hz


class RecordingChannel(Base):
    __tablename__ = "recording_channels"
    __table_args__ = (sa.UniqueConstraint("recording_id", "index", name="uq_recording_channels_index"),)

    id: Mapped[int] = mapped_column(sa.Integer, primary_key=True, autoincrement=True)
    recording_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("recordings.id", ondelete="CASCADE"), index=True
    )
    index: Mapped[int] = mapped_column(sa.Integer)
    name: Mapped[str] = mapped_column(sa.String(128))
    quantity: Mapped[str] = mapped_column(sa.String(32))
    unit: Mapped[str] = mapped_column(sa.String(32))
    original_unit: Mapped[str] = mapped_column(sa.String(32))
    scale_to_si: Mapped[float] = mapped_column(sa.Float)
    sensor: Mapped[str | None] = mapped_column(sa.String(50), nullable=True)
    axis: Mapped[str | None] = mapped_column(sa.String(4), nullable=True)


class Upload(Base):
    """A staged upload: bytes received into the blob store's staging folder (one file per row, living as long
    as the row), then inspected and either ingested into a recording or kept waiting for a channel mapping. A
    rejected upload is deleted with its file, so nothing of it remains. ``resumable`` is False for a
    single-request upload (its client never learnt the id, so a server killed mid-request leaves a row that
    the next start removes)."""

    __tablename__ = "uploads"
    __table_args__ = (sa.Index("ix_uploads_run_created", "run_id", "created_at"),)

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    run_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("runs.id", ondelete="CASCADE"), index=True)
    filename: Mapped[str] = mapped_column(sa.String(255))
    size_bytes: Mapped[int | None] = mapped_column(sa.BigInteger, nullable=True)
    received_bytes: Mapped[int] = mapped_column(sa.BigInteger, default=0)
    staging_path: Mapped[str] = mapped_column(sa.String(1024))
    sha256: Mapped[str | None] = mapped_column(sa.String(64), nullable=True)
    state: Mapped[str] = mapped_column(sa.String(16), default="receiving")
    resumable: Mapped[bool] = mapped_column(sa.Boolean, default=True, server_default=sa.true())
    inspection: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON, nullable=True)
    fs_hz: Mapped[float | None] = mapped_column(sa.Float, nullable=True)
    recording_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("recordings.id", ondelete="SET NULL"), nullable=True
    )
    created_by_id: Mapped[uuid.UUID | None] = mapped_column(sa.ForeignKey("users.id"), nullable=True)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, onupdate=utcnow)


class JigCorrection(Base):
    """A measured FRF set of the dynamometer + jig and the correction Q(ω) = S·R#(ω) computed from it
    (§7.2.1.1(2), App. III), kept for the analyses of the campaign."""

    __tablename__ = "jig_corrections"
    __table_args__ = (sa.Index("ix_jig_corrections_campaign_created", "campaign_id", "created_at", "id"),)

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    campaign_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("campaigns.id", ondelete="CASCADE"), index=True
    )
    name: Mapped[str] = mapped_column(sa.String(200))
    original_filename: Mapped[str] = mapped_column(sa.String(255))
    source_format: Mapped[str] = mapped_column(sa.String(16))
    frf_sha256: Mapped[str] = mapped_column(sa.String(64))
    q_sha256: Mapped[str] = mapped_column(sa.String(64))
    n_points: Mapped[int] = mapped_column(sa.Integer)
    n_freq: Mapped[int] = mapped_column(sa.Integer)
    f_min_hz: Mapped[float] = mapped_column(sa.Float)
    f_max_hz: Mapped[float] = mapped_column(sa.Float)
    summary: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    provenance: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    created_by_id: Mapped[uuid.UUID | None] = mapped_column(sa.ForeignKey("users.id"), nullable=True)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
