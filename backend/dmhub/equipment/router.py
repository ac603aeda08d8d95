"""HTTP routes of equipment (a supplier's device in a project)."""

from __future__ import annotations

from fastapi import APIRouter

from dmhub.audit import service as audit
from dmhub.core.deps import SessionDep
from dmhub.core.errors import ProblemError
from dmhub.core.paging import PageDep
from dmhub.equipment import service
from dmhub.equipment.dependencies import (
    EditableEquipment,
    EquipmentReader,
    EquipmentWriter,
    ReadableEquipment,
)
from dmhub.equipment.schemas import EquipmentCreate, EquipmentPage, EquipmentRead, EquipmentUpdate

router = APIRouter(prefix="/projects/{project_id}/equipment", tags=["equipment"])


@router.get("")
def equipment_list(access: EquipmentReader, session: SessionDep, page: PageDep) -> EquipmentPage:
    """The project's equipment by name and serial (a supplier sees only its own organisation's)."""
    items, total = service.list_for_project(
        session=session, project_id=access.project.id, organisation_id=access.organisation_scope, page=page
    )
    return EquipmentPage.of([service.equipment_read(e) for e in items], total=total, **page.model_dump())


@router.post("", status_code=201)
def equipment_create(body: EquipmentCreate, access: EquipmentWriter, session: SessionDep) -> EquipmentRead:
    """Register a device. It belongs to the supplier's own organisation."""
    own = access.membership.organisation_id if access.membership is not None else None
    if own is None:
        raise ProblemError(403, "only a supplier member of an organisation can register equipment")
    if body.organisation_id is not None and body.organisation_id != own:
        raise ProblemError(
            422,
            "organisation_id must be your own organisation (or left out)",
            errors=[{"loc": ["body", "organisation_id"], "msg": "must be your own organisation"}],
        )
    equipment = service.create(session=session, project_id=access.project.id, organisation_id=own, data=body)
    audit.record(session, access.principal, "equipment.created", equipment, details={"name": equipment.name})
    return service.equipment_read(equipment)


@router.get("/{equipment_id}")
def equipment_get(equipment: ReadableEquipment) -> EquipmentRead:
    """One device: identification, kind, mass properties and operating ranges."""
    return service.equipment_read(equipment)


@router.patch("/{equipment_id}")
def equipment_update(
    body: EquipmentUpdate, equipment: EditableEquipment, access: EquipmentWriter, session: SessionDep
) -> EquipmentRead:
    """Change the fields given of a device (its name and serial stay unique in the project)."""
    equipment = service.update(session=session, equipment=equipment, data=body)
    audit.record(
        session,
        access.principal,
        "equipment.updated",
        equipment,
        details={"fields": sorted(body.model_fields_set)},
    )
    return service.equipment_read(equipment)
