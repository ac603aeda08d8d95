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

from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.jobs.results import visible_rows
from dmhub.projects.access import ProjectAccess, found_or_404, require

from .models import DynamicsResult

DynamicsReader = Annotated[ProjectAccess, Depends(require(Permission.ANALYSIS_READ))]


#: ``visible_result(session, result_id, access)``: the dynamics result when the caller may see it, else None.
visible_result = visible_rows("dynamics_result_id", DynamicsResult)


def readable_result(
    dynamics_result_id: uuid.UUID, access: DynamicsReader, session: SessionDep
) -> DynamicsResult:
    return found_or_404(visible_result(session, dynamics_result_id, access), "dynamics result")


ReadableResult = Annotated[DynamicsResult, Depends(readable_result)]
