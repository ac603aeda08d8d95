"""Equipment permissions as typed dependencies, and the visibility of ``{equipment_id}`` in paths."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.equipment.models import Equipment
from dmhub.projects.access import ProjectAccess, found_or_404, require, visible_path_object

EquipmentReader = Annotated[ProjectAccess, Depends(require(Permission.EQUIPMENT_READ))]
EquipmentWriter = Annotated[ProjectAccess, Depends(require(Permission.EQUIPMENT_WRITE))]


@visible_path_object("equipment_id")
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


def readable_equipment(equipment_id: uuid.UUID, access: EquipmentReader, session: SessionDep) -> Equipment:
    return found_or_404(visible_equipment(session, equipment_id, access), "equipment")


def editable_equipment(equipment_id: uuid.UUID, access: EquipmentWriter, session: SessionDep) -> Equipment:
    return found_or_404(visible_equipment(session, equipment_id, access), "equipment")


ReadableEquipment = Annotated[Equipment, Depends(readable_equipment)]
EditableEquipment = Annotated[Equipment, Depends(editable_equipment)]
