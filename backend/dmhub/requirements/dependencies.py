"""Requirement permissions (reviewers own requirements: ``requirement:write``; every member reads them) and
the visibility of ``{requirement_set_id}``: a set is visible to the members of its project."""

from __future__ import annotations

import uuid
from typing import Annotated, Any

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.disturbance_models.dependencies import provide_requirement_lines
from dmhub.projects.access import ProjectAccess, found_or_404, require, visible_path_object
from dmhub.requirements.models import RequirementSet

RequirementReader = Annotated[ProjectAccess, Depends(require(Permission.REQUIREMENT_READ))]
RequirementWriter = Annotated[ProjectAccess, Depends(require(Permission.REQUIREMENT_WRITE))]


@visible_path_object("requirement_set_id")
def visible_requirement_set(
    session: Session, requirement_set_id: uuid.UUID, access: ProjectAccess | None
) -> RequirementSet | None:
    if access is None:
        return None
    found = session.get(RequirementSet, requirement_set_id)
    if found is None or found.project_id != access.project.id:
        return None
    return found


@provide_requirement_lines
def _envelope_lines(
    session: Session, requirement_set_id: uuid.UUID, access: ProjectAccess
) -> list[dict[str, Any]] | None:
    """For a model version's figure (``…/versions/{version_id}/figure?requirement_set_id=``)."""
    found = visible_requirement_set(session, requirement_set_id, access)
    return None if found is None else list(found.lines)


def readable_requirement_set(
    requirement_set_id: uuid.UUID, access: RequirementReader, session: SessionDep
) -> RequirementSet:
    return found_or_404(visible_requirement_set(session, requirement_set_id, access), "requirement set")


def editable_requirement_set(
    requirement_set_id: uuid.UUID, access: RequirementWriter, session: SessionDep
) -> RequirementSet:
    return found_or_404(visible_requirement_set(session, requirement_set_id, access), "requirement set")


ReadableRequirementSet = Annotated[RequirementSet, Depends(readable_requirement_set)]
EditableRequirementSet = Annotated[RequirementSet, Depends(editable_requirement_set)]
