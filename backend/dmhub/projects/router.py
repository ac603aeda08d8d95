"""HTTP routes: organisations (site administrators manage), projects and their members."""

from __future__ import annotations

import uuid

from fastapi import APIRouter

from dmhub.auth import service as auth_service
from dmhub.auth.dependencies import CurrentPrincipal, SiteAdminPrincipal
from dmhub.auth.roles import Role
from dmhub.core.deps import SessionDep
from dmhub.core.errors import ProblemError
from dmhub.core.paging import PageDep
from dmhub.projects import service
from dmhub.projects.dependencies import (
    ManagedMembership,
    MembershipManager,
    MembershipReader,
    ProjectManager,
    ProjectReader,
)
from dmhub.projects.models import Membership, Project
from dmhub.projects.schemas import (
    MembershipCreate,
    MembershipPage,
    MembershipRead,
    MembershipUpdate,
    OrganisationCreate,
    OrganisationPage,
    OrganisationRead,
    OrganisationUpdate,
    ProjectCreate,
    ProjectPage,
    ProjectRead,
    ProjectUpdate,
)

organisations_router = APIRouter(prefix="/organisations", tags=["organisations"])
projects_router = APIRouter(prefix="/projects", tags=["projects"])
memberships_router = APIRouter(prefix="/projects/{project_id}/members", tags=["memberships"])


def _project_read(project: Project, membership: Membership | None) -> ProjectRead:
    return ProjectRead(
        id=project.id,
        name=project.name,
        description=project.description,
        created_at=project.created_at,
        my_role=Role(membership.role) if membership else None,
        my_organisation_id=membership.organisation_id if membership else None,
    )


# --- organisations -----------------------------------------------------------------------------------


@organisations_router.get("")
def organisations_list(principal: CurrentPrincipal, session: SessionDep, page: PageDep) -> OrganisationPage:
    """The organisations the caller may see (a supplier: its own; see the docs of the permission model)."""
    return OrganisationPage.from_list(
        [
            OrganisationRead.model_validate(o)
            for o in service.list_organisations(session, visible_to=principal.user)
        ],
        page,
    )


@organisations_router.post("", status_code=201)
def organisations_create(
    body: OrganisationCreate, principal: SiteAdminPrincipal, session: SessionDep
) -> OrganisationRead:
    """Create an organisation: a supplier or the customer (site administrators only)."""
    organisation = service.create_organisation(session, name=body.name, kind=body.kind, actor=principal)
    return OrganisationRead.model_validate(organisation)


@organisations_router.get("/{organisation_id}")
def organisations_get(
    organisation_id: uuid.UUID, _: CurrentPrincipal, session: SessionDep
) -> OrganisationRead:
    """One organisation the caller may see."""
    return OrganisationRead.model_validate(
        service.get_organisation_or_raise(session, organisation_id=organisation_id)
    )


@organisations_router.patch("/{organisation_id}")
def organisations_update(
    organisation_id: uuid.UUID, body: OrganisationUpdate, principal: SiteAdminPrincipal, session: SessionDep
) -> OrganisationRead:
    """Change the fields given of an organisation."""
    organisation = service.update_organisation(
        session,
        organisation=service.get_organisation_or_raise(session, organisation_id=organisation_id),
        name=body.name,
        actor=principal,
    )
    return OrganisationRead.model_validate(organisation)


# --- projects ----------------------------------------------------------------------------------------


@projects_router.get("")
def projects_list(principal: CurrentPrincipal, session: SessionDep, page: PageDep) -> ProjectPage:
    """The caller's projects (every project for a site administrator)."""
    return ProjectPage.from_list(
        [_project_read(p, m) for p, m in service.list_projects(session, user=principal.user)], page
    )


@projects_router.post("", status_code=201)
def projects_create(body: ProjectCreate, principal: SiteAdminPrincipal, session: SessionDep) -> ProjectRead:
    """Create a project; then add its members (at least one admin) under /projects/{id}/members."""
    project = service.create_project(session, name=body.name, description=body.description, actor=principal)
    return _project_read(project, None)


@projects_router.get("/{project_id}")
def projects_get(access: ProjectReader) -> ProjectRead:
    """One project, with the caller's role in it."""
    return _project_read(access.project, access.membership)


@projects_router.patch("/{project_id}")
def projects_update(body: ProjectUpdate, access: ProjectManager, session: SessionDep) -> ProjectRead:
    """Change the fields given of a project."""
    project = service.update_project(
        session, project=access.project, name=body.name, description=body.description, actor=access.principal
    )
    return _project_read(project, access.membership)


# --- memberships -------------------------------------------------------------------------------------


@memberships_router.get("")
def memberships_list(access: MembershipReader, session: SessionDep, page: PageDep) -> MembershipPage:
    """The project's members; a supplier sees only the members of its own organisation."""
    members = service.list_memberships(
        session, project_id=access.project.id, organisation_id=access.organisation_scope
    )
    return MembershipPage.from_list([MembershipRead.model_validate(m) for m in members], page)


@memberships_router.post("", status_code=201)
def memberships_create(
    body: MembershipCreate, access: MembershipManager, session: SessionDep
) -> MembershipRead:
    """Add a member to the project with a role (a supplier's member names its organisation)."""
    user = auth_service.get_user_by_email(session, email=body.email)
    if user is None:
        raise ProblemError(
            422,
            f"there is no account for {body.email}; a site administrator creates it first",
            errors=[{"loc": ["body", "email"], "msg": "no account with this email"}],
        )
    membership = service.create_membership(
        session,
        project=access.project,
        user=user,
        role=body.role,
        organisation_id=body.organisation_id,
        actor=access.principal,
    )
    return MembershipRead.model_validate(membership)


@memberships_router.get("/{membership_id}")
def memberships_get(
    membership_id: uuid.UUID, access: MembershipReader, session: SessionDep
) -> MembershipRead:
    """One membership of the project."""
    membership = service.get_membership_or_raise(
        session, membership_id=membership_id, project_id=access.project.id
    )
    return MembershipRead.model_validate(membership)


@memberships_router.patch("/{membership_id}")
def memberships_update(
    body: MembershipUpdate, membership: ManagedMembership, access: MembershipManager, session: SessionDep
) -> MembershipRead:
    """Change a member's role (a project keeps at least one admin)."""
    updated = service.update_membership(
        session,
        membership=membership,
        role=body.role,
        organisation_id=body.organisation_id,
        actor=access.principal,
    )
    return MembershipRead.model_validate(updated)


@memberships_router.delete("/{membership_id}", status_code=204)
def memberships_delete(membership: ManagedMembership, access: MembershipManager, session: SessionDep) -> None:
    """Remove a member from the project (a project keeps at least one admin)."""
    service.delete_membership(session, membership=membership, actor=access.principal)


routers = [organisations_router, projects_router, memberships_router]
