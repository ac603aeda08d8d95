"""Equipment business logic."""

from __future__ import annotations

import uuid

from sqlalchemy import select
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.core.paging import PageQuery, paginate
from dmhub.equipment import schemas
from dmhub.equipment.models import Equipment


def equipment_read(e: Equipment) -> schemas.EquipmentRead:
    return schemas.EquipmentRead.model_validate(
        {
            "id": e.id,
            "project_id": e.project_id,
            "organisation_id": e.organisation_id,
            "kind": e.kind,
            "name": e.name,
            "type_designation": e.type_designation,
            "serial": e.serial,
            "build": e.build,
            "mass_properties": e.mass_properties,
            "interface": e.interface,
            "properties": schemas.properties_from_si(e.properties_si),
            "created_at": e.created_at,
            "updated_at": e.updated_at,
        }
    )


def _flush_unique(session: Session, name: str, serial: str) -> None:
    try:
        with session.begin_nested():
            session.flush()
    except IntegrityError:
        raise ProblemError(
            409, f"the project already has equipment named '{name}' with serial '{serial}'"
        ) from None


def create(
    *, session: Session, project_id: uuid.UUID, organisation_id: uuid.UUID, data: schemas.EquipmentCreate
) -> Equipment:
    equipment = Equipment(
        project_id=project_id,
        organisation_id=organisation_id,
        kind=data.kind,
        name=data.name,
        type_designation=data.type_designation,
        serial=data.serial,
        build=data.build,
        mass_properties=data.mass_properties.model_dump() if data.mass_properties else None,
        interface=data.interface.model_dump(),
        properties_si=schemas.properties_to_si(data.properties),
    )
    session.add(equipment)
    _flush_unique(session, data.name, data.serial)
    return equipment


def update(*, session: Session, equipment: Equipment, data: schemas.EquipmentUpdate) -> Equipment:
    values = data.model_dump(exclude_unset=True)
    if "properties" in values and data.properties is not None:
        expected = schemas.PROPERTIES_FOR_KIND[equipment.kind]
        if data.properties.kind != expected:
            raise ProblemError(
                422,
                f"properties of kind '{data.properties.kind}' do not fit equipment kind '{equipment.kind}' "
                f"(expected '{expected}')",
                errors=[{"loc": ["body", "properties", "kind"], "msg": f"expected '{expected}'"}],
            )
        equipment.properties_si = schemas.properties_to_si(data.properties)
    for key in ("name", "type_designation", "serial", "build"):
        if values.get(key) is not None:
            setattr(equipment, key, values[key])
    if data.mass_properties is not None:
        equipment.mass_properties = data.mass_properties.model_dump()
    if data.interface is not None:
        equipment.interface = data.interface.model_dump()
    _flush_unique(session, equipment.name, equipment.serial)
    return equipment


def list_for_project(
    *, session: Session, project_id: uuid.UUID, organisation_id: uuid.UUID | None, page: PageQuery
) -> tuple[list[Equipment], int]:
    """One page of a project's equipment by name and serial, and the count of all of it;
    ``organisation_id`` restricts it to one supplier's (a supplier's view)."""
    stmt = select(Equipment).where(Equipment.project_id == project_id)
    if organisation_id is not None:
        stmt = stmt.where(Equipment.organisation_id == organisation_id)
    return paginate(session, stmt.order_by(Equipment.name, Equipment.serial, Equipment.id), page)
