"""``/me``: the caller's account with their project memberships (here, above ``dmhub.auth``, because it
reads the memberships)."""

from __future__ import annotations

from fastapi import APIRouter

from dmhub.auth import service
from dmhub.auth.dependencies import CurrentPrincipal
from dmhub.auth.roles import Role
from dmhub.auth.schemas import MeRead, MeUpdate, MyMembership, UserRead
from dmhub.core.deps import SessionDep, SettingsDep
from dmhub.projects import service as projects_service

me_router = APIRouter(prefix="/me", tags=["me"])


@me_router.get("")
def me_read(principal: CurrentPrincipal, session: SessionDep) -> MeRead:
    """The caller's account and project memberships."""
    memberships = [
        MyMembership(
            project_id=m.project_id,
            project_name=m.project.name,
            role=Role(m.role),
            organisation_id=m.organisation_id,
            organisation_name=m.organisation.name if m.organisation else None,
        )
        for m in projects_service.memberships_of_user(session, user_id=principal.user.id)
    ]
    return MeRead(**UserRead.model_validate(principal.user).model_dump(), memberships=memberships)


@me_router.patch("")
def me_update(
    body: MeUpdate, principal: CurrentPrincipal, session: SessionDep, settings: SettingsDep
) -> UserRead:
    """Change the caller's display name."""
    user = service.update_user(
        session, user=principal.user, settings=settings, actor=principal, display_name=body.display_name
    )
    return UserRead.model_validate(user)
