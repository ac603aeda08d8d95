"""The demo project's requirement: the TYPE-M reaction wheel's disturbance specification (DOMAIN.md §6,
table 10.1.1-1), as a requirement set owned by the demo reviewer. Idempotent: an existing set of that name
is left as it is."""

from __future__ import annotations

import uuid
from dataclasses import dataclass

from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub.requirements import schemas, service
from dmhub.requirements.models import RequirementSet
from dmhub.science.envelope import type_m_wheel_requirement

DEMO_REQUIREMENT_NAME = "TYPE-M reaction wheel disturbance"


@dataclass(frozen=True)
class DemoRequirement:
    requirement_set_id: uuid.UUID
    created: bool


def load_demo_requirements(
    session: Session, *, project_id: uuid.UUID, actor_id: uuid.UUID | None
) -> DemoRequirement:
    """The TYPE-M specification (narrowband RMS per 1 Hz bin: torque 4e-5·f² N m over [10, 100] Hz and
    0.4 N m over (100, 200] Hz, force 2e-4·f² N and 2 N) as the demo project's disturbance requirement."""
    existing = session.scalar(
        select(RequirementSet).where(
            RequirementSet.project_id == project_id, RequirementSet.name == DEMO_REQUIREMENT_NAME
        )
    )
    if existing is not None:
        return DemoRequirement(existing.id, created=False)
    requirement = type_m_wheel_requirement(quantity="narrowband_rms", delta_f_hz=1.0)
    row = service.create(
        session=session,
        project_id=project_id,
        data=schemas.RequirementSetCreate(
            item="disturbance_vibration",
            name=DEMO_REQUIREMENT_NAME,
            description="Disturbance of the TYPE-M example wheel at its interface, six components, as "
            "narrowband RMS per 1 Hz bin (the manual plots the wheel's results as narrowband power; it does "
            "not state the bin width — 1 Hz is the Kistler-table processing default).",
            source=requirement.source,
            lines=[line.to_dict() for line in requirement.lines],
        ),
        actor_id=actor_id,
    )
    return DemoRequirement(row.id, created=True)
