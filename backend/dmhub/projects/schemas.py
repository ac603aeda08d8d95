"""Request and response bodies of organisations, projects and memberships."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field

from dmhub.auth.roles import OrganisationKind, Role
from dmhub.auth.schemas import Email
from dmhub.core.paging import Page

Name = Annotated[str, Field(min_length=1, max_length=200)]


class ORMModel(BaseModel):
    model_config = ConfigDict(from_attributes=True)


class OrganisationCreate(BaseModel):
    name: Name
    kind: OrganisationKind


class OrganisationUpdate(BaseModel):
    name: Name | None = None


class OrganisationRead(ORMModel):
    id: uuid.UUID
    name: str
    kind: OrganisationKind
    created_at: datetime


class ProjectCreate(BaseModel):
    name: Name
    description: Annotated[str, Field(max_length=10_000)] = ""


class ProjectUpdate(BaseModel):
    name: Name | None = None
    description: Annotated[str, Field(max_length=10_000)] | None = None


class ProjectRead(BaseModel):
    id: uuid.UUID
    name: str
    description: str
    created_at: datetime
    my_role: Role | None = Field(
        description="the caller's role; none for a site administrator who is not a member"
    )
    my_organisation_id: uuid.UUID | None


class MemberUser(ORMModel):
    id: uuid.UUID
    email: str
    display_name: str


class MemberOrganisation(ORMModel):
    id: uuid.UUID
    name: str
    kind: OrganisationKind


class MembershipCreate(BaseModel):
    email: Email = Field(description="the account to add (a site administrator creates accounts)")
    role: Role
    organisation_id: uuid.UUID | None = Field(default=None, description="required for the supplier role")


class MembershipUpdate(BaseModel):
    role: Role
    organisation_id: uuid.UUID | None = None


class MembershipRead(ORMModel):
    id: uuid.UUID
    project_id: uuid.UUID
    role: Role
    user: MemberUser
    organisation: MemberOrganisation | None
    created_at: datetime


class OrganisationPage(Page[OrganisationRead]):
    """A page of organisations."""


class ProjectPage(Page[ProjectRead]):
    """A page of projects."""


class MembershipPage(Page[MembershipRead]):
    """A page of project members."""
