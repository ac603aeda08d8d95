"""Model permissions as typed dependencies, and the visibility of ``{model_id}`` and ``{version_id}``: a
model belongs to its equipment's organisation, so a supplier sees only its own (404 otherwise, as for one
that does not exist). Writing needs ``model:write`` (suppliers, on their own equipment)."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.permissions import ProjectAccess, path_object, require
from dmhub.auth.principal import Principal
from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion

ModelReader = Annotated[ProjectAccess, Depends(require(Permission.MODEL_READ))]
ModelWriter = Annotated[ProjectAccess, Depends(require(Permission.MODEL_WRITE))]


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
