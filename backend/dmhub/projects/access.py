"""The caller's standing in one project and the project requirements of routes.

``require(Permission.X)`` / ``require_project_role(Role.Y)`` are the project kind of
:class:`dmhub.auth.permissions.Requirement`: they resolve the ``{project_id}`` of the path to a
:class:`ProjectAccess` (404 for a project the caller is not part of, 403 for a missing permission) in the
order described in :mod:`dmhub.auth.permissions`. Here, not in ``dmhub.auth``, because they read
:class:`Project` and :class:`Membership`; authentication and the policy table stay in ``dmhub.auth``.
"""

from __future__ import annotations

import uuid
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TypeVar

from fastapi import Request
from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub.auth.authentication import OptionalPrincipal
from dmhub.auth.permissions import (
    Requirement,
    authenticate,
    check_method_scope,
    check_path_objects,
    path_object,
)
from dmhub.auth.roles import Permission, Role, permissions_for
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound, ProblemError
from dmhub.core.principal import Principal
from dmhub.projects.models import Membership, Project


@dataclass(frozen=True)
class ProjectAccess:
    """The caller's standing in one project, returned by project requirements to the route."""

    principal: Principal
    project: Project
    membership: Membership | None
    permissions: frozenset[Permission]

    @property
    def role(self) -> Role | None:
        return Role(self.membership.role) if self.membership is not None else None

    @property
    def is_site_admin(self) -> bool:
        return self.principal.user.is_site_admin

    @property
    def organisation_scope(self) -> uuid.UUID | None:
        """The only organisation whose objects the caller may see, or None for all of the project's.

        Use it to filter lists: ``service.list_equipment(session=s, project_id=p, organisation_id=scope)``.
        """
        if self.role is Role.SUPPLIER and not self.is_site_admin and self.membership is not None:
            return self.membership.organisation_id
        return None

    def can_see(self, organisation_id: uuid.UUID | None) -> bool:
        """May the caller see an object of this project owned by ``organisation_id``?"""
        scope = self.organisation_scope
        return scope is None or organisation_id == scope

    def has(self, permission: Permission) -> bool:
        return permission in self.permissions

    def require(self, permission: Permission) -> None:
        """Raise 403 unless the caller has ``permission`` (for checks that depend on the object's state)."""
        if permission not in self.permissions:
            raise forbidden(permission)


def forbidden(permission: Permission | None = None) -> ProblemError:
    what = f" ({permission.value})" if permission is not None else ""
    return ProblemError(403, f"your role in this project does not allow this{what}")


def resolve_project_access(session: Session, *, principal: Principal, project_id: uuid.UUID) -> ProjectAccess:
    """404 (never 403) for a project the caller is not part of, exactly as for one that does not exist."""
    project = session.get(Project, project_id)
    membership = None
    if project is not None:
        membership = session.scalar(
            select(Membership).where(
                Membership.project_id == project_id, Membership.user_id == principal.user.id
            )
        )
    if project is None or (membership is None and not principal.user.is_site_admin):
        raise NotFound("project")
    role = Role(membership.role) if membership is not None else None
    return ProjectAccess(
        principal=principal,
        project=project,
        membership=membership,
        permissions=permissions_for(role, site_admin=principal.user.is_site_admin),
    )


class ProjectRequirement(Requirement):
    """A permission (or one of some roles) in the project named by ``{project_id}`` in the path."""

    kind = "project"

    def __init__(
        self,
        permission: Permission | None = None,
        *,
        roles: Iterable[Role] | None = None,
        session_only: bool = False,
    ) -> None:
        if permission is None and roles is None:
            raise ValueError("a project requirement needs a permission or roles")
        self.permission = permission
        self.roles = frozenset(roles) if roles is not None else None
        self.session_only = session_only

    def allows(self, access: ProjectAccess) -> bool:
        if self.permission is not None and not access.has(self.permission):
            return False
        if self.roles is not None:
            return access.role in self.roles or (access.is_site_admin and Role.ADMIN in self.roles)
        return True

    def __call__(
        self, project_id: uuid.UUID, request: Request, principal: OptionalPrincipal, session: SessionDep
    ) -> ProjectAccess:
        user = authenticate(principal)
        check_method_scope(user, request, session_only=self.session_only)
        access = resolve_project_access(session, principal=user, project_id=project_id)
        check_path_objects(request, session, user, access)
        if not self.allows(access):
            raise forbidden(self.permission)
        request.state.project_access = access
        return access

    def describe(self) -> str:
        parts = []
        if self.permission is not None:
            parts.append(self.permission.value)
        if self.roles is not None:
            parts.append("role " + " or ".join(sorted(r.value for r in self.roles)))
        return "project: " + ", ".join(parts)


def require(permission: Permission, *, session_only: bool = False) -> ProjectRequirement:
    """``Depends(require(Permission.EQUIPMENT_READ))`` → the caller's :class:`ProjectAccess`."""
    return ProjectRequirement(permission, session_only=session_only)


def require_project_role(*roles: Role, session_only: bool = False) -> ProjectRequirement:
    """A role (not a permission) in the project; a site administrator counts as ``admin``."""
    return ProjectRequirement(None, roles=roles, session_only=session_only)


# --- objects of a project named in the path -----------------------------------------------------------

T = TypeVar("T")
Lookup = Callable[[Session, uuid.UUID, "ProjectAccess | None"], T | None]


def visible_path_object(param: str) -> Callable[[Lookup[T]], Lookup[T]]:
    """Register ``lookup(session, object_id, access)`` — the object (or a tuple with its parents) when
    the caller may see it, else None — as the visibility check of ``{param}``
    (:func:`dmhub.auth.permissions.path_object`), and return it unchanged::

        @visible_path_object("equipment_id")
        def visible_equipment(session, equipment_id, access) -> Equipment | None: ...
    """

    def register(lookup: Lookup[T]) -> Lookup[T]:
        path_object(param)(
            lambda session, object_id, _principal, access: lookup(session, object_id, access) is not None
        )
        return lookup

    return register


def found_or_404(found: T | None, what: str) -> T:
    """``found``, or the 404 problem "``what`` was not found"."""
    if found is None:
        raise NotFound(what)
    return found
