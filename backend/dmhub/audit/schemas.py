"""Audit log responses and the query filters."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from dmhub.core.bounds import IsoDatetime
from dmhub.core.paging import Page, PageLimit, PageOffset


class AuditEventRead(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: uuid.UUID
    occurred_at: datetime
    actor_user_id: uuid.UUID | None
    actor_email: str | None
    auth_method: str | None = Field(description="session, token, cli, or none (e.g. a failed sign-in)")
    token_id: uuid.UUID | None
    action: str
    object_type: str | None
    object_id: str | None
    project_id: uuid.UUID | None
    client_ip: str | None
    user_agent: str | None
    details: dict[str, Any]


class AuditPage(Page[AuditEventRead]):
    """A page of audit events."""


class AuditFilters(BaseModel):
    """Every given filter must match. Times are ISO 8601 with an offset (``2026-12-13T10:00:00Z``)."""

    model_config = ConfigDict(extra="forbid")

    actor_id: uuid.UUID | None = Field(default=None, description="the acting user")
    action: str | None = Field(default=None, max_length=64, description="exact, or a prefix such as token.*")
    object_type: str | None = Field(default=None, max_length=64)
    object_id: str | None = Field(default=None, max_length=64)
    model_id: uuid.UUID | None = Field(
        default=None,
        description="a disturbance model's whole history: events about the model itself or naming it in "
        "details.model_id (its versions, transitions, comments, documents, attachments)",
    )
    since: IsoDatetime | None = Field(default=None, description="inclusive")
    until: IsoDatetime | None = Field(default=None, description="exclusive")
    limit: PageLimit = 50
    offset: PageOffset = 0


class SiteAuditFilters(AuditFilters):
    project_id: uuid.UUID | None = Field(default=None, description="only this project's events")
