"""Permissions of the dynamics API and the visibility of ``{dynamics_result_id}`` in paths.

A dynamics result belongs to the organisation of its equipment (or of the supplier who asked for an
equipment-less gyro map): a supplier sees only its own (404 otherwise, as for one that does not exist); a
result of no organisation is seen by every member who is not a supplier. The instant evaluations read no
stored data (or only an equipment the caller may see) and need ``analysis:read``, like the processing-design
calculator."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.permissions import path_object
from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound
from dmhub.core.principal import Principal
from dmhub.jobs.results import visible_row
from dmhub.projects.access import ProjectAccess, require

from .models import DynamicsResult

DynamicsReader = Annotated[ProjectAccess, Depends(require(Permission.ANALYSIS_READ))]


def visible_result(
    session: Session, result_id: uuid.UUID, access: ProjectAccess | None
) -> DynamicsResult | None:
    return visible_row(session, DynamicsResult, result_id, access)


@path_object("dynamics_result_id")
def _result_visible(
    session: Session, dynamics_result_id: uuid.UUID, _principal: Principal, access: ProjectAccess | None
) -> bool:
    return visible_result(session, dynamics_result_id, access) is not None


def readable_result(
    dynamics_result_id: uuid.UUID, access: DynamicsReader, session: SessionDep
) -> DynamicsResult:
    result = visible_result(session, dynamics_result_id, access)
    if result is None:
        raise NotFound("dynamics result")
    return result


ReadableResult = Annotated[DynamicsResult, Depends(readable_result)]
