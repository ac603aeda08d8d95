"""Equipment permissions as typed dependencies, and the visibility of ``{equipment_id}`` in paths."""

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
from dmhub.equipment.models import Equipment
from dmhub.projects.access import ProjectAccess, require

EquipmentReader = Annotated[ProjectAccess, Depends(require(Permission.EQUIPMENT_READ))]
EquipmentWriter = Annotated[ProjectAccess, Depends(require(Permission.EQUIPMENT_WRITE))]


def visible_equipment(
    session: Session, equipment_id: uuid.UUID, access: ProjectAccess | None
) -> Equipment | None:
    """The equipment if it is in the caller's project and (for a supplier) its own organisation's."""
    if access is None:
        return None
    equipment = session.get(Equipment, equipment_id)
    if (
        equipment is None
        or equipment.project_id != access.project.id
        or not access.can_see(equipment.organisation_id)
    ):
        return None
    return equipment


@path_object("equipment_id")
def _equipment_visible(
    session: Session, equipment_id: uuid.UUID, _principal: Principal, access: ProjectAccess | None
) -> bool:
    return visible_equipment(session, equipment_id, access) is not None


def _get(session: Session, equipment_id: uuid.UUID, access: ProjectAccess) -> Equipment:
    equipment = visible_equipment(session, equipment_id, access)
    if equipment is None:
        raise NotFound("equipment")
    return equipment


def readable_equipment(equipment_id: uuid.UUID, access: EquipmentReader, session: SessionDep) -> Equipment:
    return _get(session, equipment_id, access)


def editable_equipment(equipment_id: uuid.UUID, access: EquipmentWriter, session: SessionDep) -> Equipment:
    return _get(session, equipment_id, access)


ReadableEquipment = Annotated[Equipment, Depends(readable_equipment)]
EditableEquipment = Annotated[Equipment, Depends(editable_equipment)]
