"""Permission-matrix entries for equipment (see tests/auth/matrix.py)."""

from __future__ import annotations

from sqlalchemy.orm import Session

from dmhub.equipment import schemas, service
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, World


def _equipment_of_supplier_a(session: Session, world: World) -> None:
    equipment = service.create(
        session=session,
        project_id=world.demo.project_id,
        organisation_id=world.demo.organisation_ids["supplier_a"],
        data=schemas.EquipmentCreate(kind="reaction_wheel", name="Matrix wheel", serial="M-1"),
    )
    world.extra["equipment_id"] = equipment.id


WORLD_SETUP = [_equipment_of_supplier_a]

PATH_TARGETS = {
    # supplier A's wheel: invisible to the other supplier
    "equipment_id": PathTarget(lambda w, p: str(w.extra["equipment_id"]), PROJECT_MEMBERS - {"supplier_b"}),
}

SAMPLES = {
    "equipment_create": lambda w, p: {"json": {"kind": "cryocooler", "name": f"Cooler of {p.key}"}},
    "equipment_update": lambda w, p: {"json": {"build": "FM"}},
}
