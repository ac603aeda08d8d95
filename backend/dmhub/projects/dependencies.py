"""Project permissions as typed dependencies, and the visibility of ``{membership_id}`` and
``{organisation_id}`` in paths."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.permissions import path_object
from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.core.principal import Principal
from dmhub.projects import service
from dmhub.projects.access import ProjectAccess, require
from dmhub.projects.models import Membership

ProjectReader = Annotated[ProjectAccess, Depends(require(Permission.PROJECT_READ))]
ProjectManager = Annotated[ProjectAccess, Depends(require(Permission.PROJECT_MANAGE))]
MembershipReader = Annotated[ProjectAccess, Depends(require(Permission.MEMBERSHIP_READ))]
MembershipManager = Annotated[ProjectAccess, Depends(require(Permission.MEMBERSHIP_MANAGE))]


@path_object("membership_id")
def _membership_visible(
    session: Session, membership_id: uuid.UUID, _principal: Principal, access: ProjectAccess | None
) -> bool:
    """In the caller's project, and (for a supplier) a member of the supplier's own organisation."""
    if access is None:
        return False
    membership = service.get_membership(session, membership_id=membership_id, project_id=access.project.id)
    return membership is not None and access.can_see(membership.organisation_id)


@path_object("organisation_id")
def _organisation_visible(
    session: Session, organisation_id: uuid.UUID, principal: Principal, _access: ProjectAccess | None
) -> bool:
    return service.organisation_visible(session, user=principal.user, organisation_id=organisation_id)


def managed_membership(
    membership_id: uuid.UUID, access: MembershipManager, session: SessionDep
) -> Membership:
    return service.get_membership_or_raise(session, membership_id=membership_id, project_id=access.project.id)


ManagedMembership = Annotated[Membership, Depends(managed_membership)]
