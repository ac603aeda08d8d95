"""Querying the audit log. There is no route to change or delete an entry.

The audit log sits below ``dmhub.auth`` and ``dmhub.projects`` (both record events in it), so the routes
cannot import the permission checks: :func:`build_routers` is given them by ``dmhub.main``.
"""

import uuid
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Query

from dmhub.audit import service
from dmhub.audit.schemas import AuditEventRead, AuditFilters, AuditPage, SiteAuditFilters
from dmhub.core.deps import SessionDep


def _page(session: SessionDep, filters: AuditFilters, project_id: uuid.UUID | None) -> AuditPage:
    events, total = service.list_events(
        session,
        project_id=project_id,
        actor_user_id=filters.actor_id,
        action=filters.action,
        object_type=filters.object_type,
        object_id=filters.object_id,
        model_id=filters.model_id,
        since=filters.since,
        until=filters.until,
        limit=filters.limit,
        offset=filters.offset,
    )
    return AuditPage.of(
        [AuditEventRead.model_validate(e) for e in events],
        total=total,
        limit=filters.limit,
        offset=filters.offset,
    )


def build_routers(*, project_reader: Any, site_admin: Any) -> list[APIRouter]:
    """The audit routes, guarded by ``project_reader`` (a project requirement whose value has
    ``.project``, e.g. ``require(Permission.AUDIT_READ)``) and ``site_admin`` (e.g. ``SiteAdmin()``)."""
    router = APIRouter(tags=["audit"])
    AuditReader = Annotated[Any, Depends(project_reader)]
    SiteAdminPrincipal = Annotated[Any, Depends(site_admin)]

    @router.get("/projects/{project_id}/audit")
    def audit_list_project_events(
        access: AuditReader, filters: Annotated[AuditFilters, Query()], session: SessionDep
    ) -> AuditPage:
        """The project's audit events, newest first (reviewers and admins)."""
        return _page(session, filters, access.project.id)

    @router.get("/audit")
    def audit_list_events(
        _: SiteAdminPrincipal, filters: Annotated[SiteAuditFilters, Query()], session: SessionDep
    ) -> AuditPage:
        """Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins."""
        return _page(session, filters, filters.project_id)

    return [router]
