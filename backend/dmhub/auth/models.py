"""Users, browser sessions, personal API tokens and the sign-in failure counter."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import ClassVar

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column, relationship

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class User(Base):
    __tablename__ = "users"
    audit_type: ClassVar[str] = "user"

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    email: Mapped[str] = mapped_column(sa.String(254), unique=True)  # stored lower-case
    display_name: Mapped[str] = mapped_column(sa.String(200))
    # argon2id (pwdlib); None: the account cannot sign in with a password (e.g. a pipeline's account).
    password_hash: Mapped[str | None] = mapped_column(sa.String(255))
    is_site_admin: Mapped[bool] = mapped_column(default=False)
    is_active: Mapped[bool] = mapped_column(default=True)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    password_changed_at: Mapped[datetime | None] = mapped_column(UTCDateTime)

    def __repr__(self) -> str:
        return f"User(id={self.id}, email={self.email!r})"


class BrowserSession(Base):
    """A signed-in browser. The cookie holds a random secret; the row is keyed by its SHA-256, so a copy
    of the database does not let anyone ride existing sessions."""

    __tablename__ = "auth_sessions"
    audit_type: ClassVar[str] = "session"

    id: Mapped[str] = mapped_column(sa.String(64), primary_key=True)  # sha256 hex of the cookie value
    user_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("users.id", ondelete="CASCADE"), index=True)
    csrf_token: Mapped[str] = mapped_column(sa.String(64))
    created_at: Mapped[datetime] = mapped_column(UTCDateTime)
    last_seen_at: Mapped[datetime] = mapped_column(UTCDateTime)
    expires_at: Mapped[datetime] = mapped_column(UTCDateTime)  # absolute expiry
    client_ip: Mapped[str | None] = mapped_column(sa.String(64))
    user_agent: Mapped[str | None] = mapped_column(sa.String(400))

    user: Mapped[User] = relationship(lazy="joined")


class ApiToken(Base):
    """A personal API token. Only the SHA-256 of the secret is kept (see ``service.hash_token_secret``)."""

    __tablename__ = "api_tokens"
    audit_type: ClassVar[str] = "token"
    __table_args__ = (sa.CheckConstraint("scope IN ('read', 'read-write')", name="scope_valid"),)

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    user_id: Mapped[uuid.UUID] = mapped_column(sa.ForeignKey("users.id", ondelete="CASCADE"), index=True)
    name: Mapped[str] = mapped_column(sa.String(100))
    scope: Mapped[str] = mapped_column(sa.String(16))
    token_hash: Mapped[str] = mapped_column(sa.String(64), unique=True)
    prefix: Mapped[str] = mapped_column(sa.String(16))  # "dmh_" + the first characters, to recognise it
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    expires_at: Mapped[datetime] = mapped_column(UTCDateTime)
    revoked_at: Mapped[datetime | None] = mapped_column(UTCDateTime)
    last_used_at: Mapped[datetime | None] = mapped_column(UTCDateTime)

    user: Mapped[User] = relationship(lazy="joined")


class SigninFailure(Base):
    """One failed sign-in, counted per key within a sliding window. Kept in the database so throttling
    holds across processes. ``key`` is a SHA-256 of ``account:<email>`` or ``address:<ip>``: what people
    type into the email field (sometimes a password) is never stored."""

    __tablename__ = "signin_failures"
    __table_args__ = (sa.Index("ix_signin_failures_key_time", "key", "occurred_at"),)

    id: Mapped[int] = mapped_column(primary_key=True, autoincrement=True)
    key: Mapped[str] = mapped_column(sa.String(64))
    occurred_at: Mapped[datetime] = mapped_column(UTCDateTime, index=True)
