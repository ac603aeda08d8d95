"""Organisations, projects (a satellite programme) and per-project memberships with a role."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import ClassVar

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column, relationship

from dmhub.auth.models import User
from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class Organisation(Base):
    """A supplier company or the system integrator."""

    __tablename__ = "organisations"
    audit_type: ClassVar[str] = "organisation"
    __table_args__ = (sa.CheckConstraint("kind IN ('supplier', 'integrator')", name="kind_valid"),)

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    name: Mapped[str] = mapped_column(sa.String(200), unique=True)
    kind: Mapped[str] = mapped_column(sa.String(16))
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)


class Project(Base):
    __tablename__ = "projects"
    audit_type: ClassVar[str] = "project"

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    name: Mapped[str] = mapped_column(sa.String(200), unique=True)
    description: Mapped[str] = mapped_column(sa.Text, default="")
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    created_by_id: Mapped[uuid.UUID | None] = mapped_column(sa.ForeignKey("users.id", ondelete="SET NULL"))


class Membership(Base):
    """A user's role in one project. A supplier member is tied to one (supplier) organisation."""

    __tablename__ = "memberships"
    audit_type: ClassVar[str] = "membership"
    __table_args__ = (
        sa.UniqueConstraint("project_id", "user_id", name="uq_memberships_project_user"),
        sa.CheckConstraint("role IN ('supplier', 'reviewer', 'viewer', 'admin')", name="role_valid"),
        sa.CheckConstraint(
            "role <> 'supplier' OR organisation_id IS NOT NULL", name="supplier_has_organisation"
        ),
    )

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    project_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("projects.id", ondelete="CASCADE"), index=True
    )
    user_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("users.id", ondelete="CASCADE"), index=True)
    role: Mapped[str] = mapped_column(sa.String(16))
    organisation_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("organisations.id", ondelete="RESTRICT"), index=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)

    user: Mapped[User] = relationship(lazy="joined")
    project: Mapped[Project] = relationship(lazy="joined")
    organisation: Mapped[Organisation | None] = relationship(lazy="joined")
