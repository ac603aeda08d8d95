"""Equipment rows: one supplier device in a project, owned by a supplier organisation."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class Equipment(Base):
    __tablename__ = "equipment"
    __table_args__ = (sa.UniqueConstraint("project_id", "name", "serial", name="uq_equipment_name_serial"),)

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    organisation_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("organisations.id"), index=True)
    kind: Mapped[str] = mapped_column(sa.String(32))
    name: Mapped[str] = mapped_column(sa.String(200))
    type_designation: Mapped[str] = mapped_column(sa.String(200), default="")
    serial: Mapped[str] = mapped_column(sa.String(100), default="")
    build: Mapped[str] = mapped_column(sa.String(8))
    mass_properties: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON, nullable=True)
    interface: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    properties_si: Mapped[dict[str, Any] | None] = mapped_column(sa.JSON, nullable=True)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, onupdate=utcnow)
