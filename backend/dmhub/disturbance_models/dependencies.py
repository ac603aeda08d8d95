"""Model permissions as typed dependencies, and the visibility of ``{model_id}`` and ``{version_id}``: a
model belongs to its equipment's organisation, so a supplier sees only its own (404 otherwise, as for one
that does not exist). Writing needs ``model:write`` (suppliers, on their own equipment)."""

from __future__ import annotations

import uuid
from collections.abc import Callable, Sequence
from typing import Annotated, Any

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.permissions import path_object
from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound
from dmhub.core.principal import Principal
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.projects.access import ProjectAccess, require

ModelReader = Annotated[ProjectAccess, Depends(require(Permission.MODEL_READ))]
ModelWriter = Annotated[ProjectAccess, Depends(require(Permission.MODEL_WRITE))]

#: ``(session, requirement_set_id, access)`` → the envelope lines of that requirement set, or None when
#: the caller cannot see it. ``dmhub.requirements`` (a layer above) registers it, so a version's figure
#: can draw a requirement set's envelopes without this package importing requirements.
RequirementLines = Callable[[Session, uuid.UUID, ProjectAccess], Sequence[Any] | None]
_requirement_lines: list[RequirementLines] = []


def provide_requirement_lines(lookup: RequirementLines) -> RequirementLines:
    """Register the lookup of a requirement set's envelope lines (once, by ``dmhub.requirements``)."""
    _requirement_lines[:] = [lookup]
    return lookup


def requirement_lines(
    session: Session, requirement_set_id: uuid.UUID, access: ProjectAccess
) -> Sequence[Any] | None:
    """The envelope lines of a visible requirement set; None when it is not visible (or there are no
    requirement sets in this deployment)."""
    return _requirement_lines[0](session, requirement_set_id, access) if _requirement_lines else None


def visible_model(
    session: Session, model_id: uuid.UUID, access: ProjectAccess | None
) -> DisturbanceModel | None:
    if access is None:
        return None
    model = session.get(DisturbanceModel, model_id)
    if model is None or model.project_id != access.project.id or not access.can_see(model.organisation_id):
        return None
    return model


def visible_version(
    session: Session, version_id: uuid.UUID, access: ProjectAccess | None
) -> tuple[ModelVersion, DisturbanceModel] | None:
    version = session.get(ModelVersion, version_id)
    if version is None:
        return None
    model = visible_model(session, version.model_id, access)
    return None if model is None else (version, model)


@path_object("model_id")
def _model_visible(
    session: Session, model_id: uuid.UUID, _principal: Principal, access: ProjectAccess | None
) -> bool:
    return visible_model(session, model_id, access) is not None


@path_object("version_id")
def _version_visible(
    session: Session, version_id: uuid.UUID, _principal: Principal, access: ProjectAccess | None
) -> bool:
    return visible_version(session, version_id, access) is not None


def _model(session: Session, model_id: uuid.UUID, access: ProjectAccess) -> DisturbanceModel:
    model = visible_model(session, model_id, access)
    if model is None:
        raise NotFound("model")
    return model


def readable_model(model_id: uuid.UUID, access: ModelReader, session: SessionDep) -> DisturbanceModel:
    return _model(session, model_id, access)


def editable_model(model_id: uuid.UUID, access: ModelWriter, session: SessionDep) -> DisturbanceModel:
    return _model(session, model_id, access)


def readable_version(
    model_id: uuid.UUID, version_id: uuid.UUID, access: ModelReader, session: SessionDep
) -> ModelVersion:
    found = visible_version(session, version_id, access)
    if found is None or found[0].model_id != model_id:
        raise NotFound("version")
    return found[0]


ReadableModel = Annotated[DisturbanceModel, Depends(readable_model)]
EditableModel = Annotated[DisturbanceModel, Depends(editable_model)]
ReadableVersion = Annotated[ModelVersion, Depends(readable_version)]
