"""Model permissions as typed dependencies, and the visibility of ``{model_id}`` and ``{version_id}``: a
model belongs to its equipment's organisation, so a supplier sees only its own (404 otherwise, as for one
that does not exist). Writing needs ``model:write`` (suppliers, on their own equipment)."""

from __future__ import annotations

import uuid
from collections.abc import Callable, Sequence
from typing import Annotated, Any

from fastapi import Depends, Query
from sqlalchemy.orm import Session

from dmhub.auth.roles import Permission
from dmhub.core.bounds import MAX_FREQUENCY_HZ, MAX_SPEED_RPM
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.projects.access import ProjectAccess, found_or_404, require, visible_path_object

ModelReader = Annotated[ProjectAccess, Depends(require(Permission.MODEL_READ))]
ModelWriter = Annotated[ProjectAccess, Depends(require(Permission.MODEL_WRITE))]

# query parameters of the routes that evaluate a version (here and in the review's comparison)
FMinQuery = Annotated[float, Query(ge=0, le=MAX_FREQUENCY_HZ, description="lowest frequency [Hz]")]
FMaxQuery = Annotated[float, Query(gt=0, le=MAX_FREQUENCY_HZ, description="highest frequency [Hz]")]
SpeedQuery = Annotated[
    float | None,
    Query(ge=-MAX_SPEED_RPM, le=MAX_SPEED_RPM, description="wheel speed [rpm], for speed-dependent models"),
]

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


@visible_path_object("model_id")
def visible_model(
    session: Session, model_id: uuid.UUID, access: ProjectAccess | None
) -> DisturbanceModel | None:
    if access is None:
        return None
    model = session.get(DisturbanceModel, model_id)
    if model is None or model.project_id != access.project.id or not access.can_see(model.organisation_id):
        return None
    return model


@visible_path_object("version_id")
def visible_version(
    session: Session, version_id: uuid.UUID, access: ProjectAccess | None
) -> tuple[ModelVersion, DisturbanceModel] | None:
    version = session.get(ModelVersion, version_id)
    if version is None:
        return None
    model = visible_model(session, version.model_id, access)
    return None if model is None else (version, model)


def readable_model(model_id: uuid.UUID, access: ModelReader, session: SessionDep) -> DisturbanceModel:
    return found_or_404(visible_model(session, model_id, access), "model")


def editable_model(model_id: uuid.UUID, access: ModelWriter, session: SessionDep) -> DisturbanceModel:
    return found_or_404(visible_model(session, model_id, access), "model")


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
