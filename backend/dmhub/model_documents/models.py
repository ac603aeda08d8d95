"""Document rows: the model description document of a version (§9.1 B) and the files attached to it.

The document is four Markdown sections (① device overview, ② requirement items answered, ③ representation
per item, ④ how to use it) and the definitions of the fields of the electronic data. It is editable while
its version is a draft and frozen with it afterwards (409). Attachments are blobs in the content-addressed
store, referenced by hash.
"""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Mapped, mapped_column

from dmhub.core.db import Base
from dmhub.core.sqltypes import UTCDateTime, utcnow


class ModelDocument(Base):
    """The description document of one model version (at most one per version).

    ``sections`` maps ``overview``, ``requirements``, ``representation``, ``usage`` to Markdown text;
    ``fields`` is a list of ``{"name", "definition", "unit"}``, one per field of the electronic data."""

    __tablename__ = "model_documents"
    audit_type = "model_document"

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    version_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("model_versions.id", ondelete="CASCADE"), unique=True
    )
    title: Mapped[str] = mapped_column(sa.String(300), default="")
    sections: Mapped[dict[str, Any]] = mapped_column(sa.JSON)
    fields: Mapped[list[dict[str, Any]]] = mapped_column(sa.JSON)
    updated_by_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow, onupdate=utcnow)


class ModelAttachment(Base):
    """A file attached to a model version (the supplier's own PDFs, calibration certificates …)."""

    __tablename__ = "model_attachments"
    audit_type = "model_attachment"

    id: Mapped[uuid.UUID] = mapped_column(sa.Uuid, primary_key=True, default=uuid.uuid4)
    version_id: Mapped[uuid.UUID] = mapped_column(
        sa.ForeignKey("model_versions.id", ondelete="CASCADE"), index=True
    )
    filename: Mapped[str] = mapped_column(sa.String(255))
    media_type: Mapped[str] = mapped_column(sa.String(100))
    kind: Mapped[str] = mapped_column(sa.String(32), default="other")
    description: Mapped[str] = mapped_column(sa.Text, default="")
    size_bytes: Mapped[int] = mapped_column(sa.BigInteger)
    sha256: Mapped[str] = mapped_column(sa.String(64))
    uploaded_by_id: Mapped[uuid.UUID | None] = mapped_column(
        sa.ForeignKey("users.id", ondelete="SET NULL"), nullable=True
    )
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
