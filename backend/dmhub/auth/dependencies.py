"""Typed ``Annotated`` dependencies for routes: who is calling, and the visibility of ``{token_id}``."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.authentication import OptionalPrincipal
from dmhub.auth.models import ApiToken, User
from dmhub.auth.permissions import SignedIn, SiteAdmin, path_object
from dmhub.core.principal import Principal

__all__ = [
    "CurrentPrincipal",
    "CurrentUser",
    "OptionalPrincipal",
    "SessionPrincipal",
    "SiteAdminPrincipal",
]

CurrentPrincipal = Annotated[Principal, Depends(SignedIn())]
SessionPrincipal = Annotated[Principal, Depends(SignedIn(session_only=True))]
SiteAdminPrincipal = Annotated[Principal, Depends(SiteAdmin())]


def current_user(principal: CurrentPrincipal) -> User:
    return principal.user


CurrentUser = Annotated[User, Depends(current_user)]


@path_object("token_id")
def _token_visible(session: Session, token_id: uuid.UUID, principal: Principal, _: object) -> bool:
    """A token is visible to its owner only (a site administrator revokes by deactivating the account)."""
    token = session.get(ApiToken, token_id)
    return token is not None and token.user_id == principal.user.id
