"""Permission-matrix entries for compliance results (see tests/auth/matrix.py): supplier A's matrix spectrum
analysis judged against the matrix requirement set by the real ``compliance`` job kind (its ``run`` and
``commit``, in the world's transaction), so that the report, table and figure routes answer with a real
result."""

from __future__ import annotations

import uuid

from sqlalchemy.orm import Session

from dmhub.compliance import kinds, service
from dmhub.compliance.schemas import ComplianceParams
from tests.analyses.matrix_entries import _analysis_of_supplier_a, _Context
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, World
from tests.equipment.matrix_entries import _equipment_of_supplier_a
from tests.measurements.matrix_entries import _measurements_of_supplier_a
from tests.requirements.matrix_entries import _requirement_set


def _compliance_of_supplier_a(session: Session, world: World) -> None:
    params = ComplianceParams.model_validate(
        {
            "requirement_set_id": str(world.extra["requirement_set_id"]),
            "analysis_id": str(world.extra["analysis_id"]),
            "channel_axes": {"Fx1": "Fx", "Fz1": "Fz"},
        }
    )
    inputs = kinds._inputs(service.resolve(session, None, params))
    ctx = _Context(session, world.extra["settings"], params.model_dump(mode="json"), inputs)
    outcome = kinds.run_compliance(ctx)  # type: ignore[arg-type]
    assert outcome.commit is not None
    world.extra["compliance_id"] = uuid.UUID(outcome.commit(session)["compliance_id"])


WORLD_SETUP = [
    _equipment_of_supplier_a,
    _measurements_of_supplier_a,
    _analysis_of_supplier_a,
    _requirement_set,
    _compliance_of_supplier_a,
]

PATH_TARGETS = {
    # supplier A's result: the other supplier may not see another organisation's results
    "compliance_id": PathTarget(lambda w, p: str(w.extra["compliance_id"]), PROJECT_MEMBERS - {"supplier_b"}),
}
