"""Permission-matrix entries for requirement sets (see tests/auth/matrix.py): a requirement set of the demo
project (visible to every member; written by reviewers only) bounding the narrowband RMS per 2 Hz bin of
Fx and Fz, so that the compliance entries can judge the matrix recording's spectrum (fs 200 Hz) against it."""

from __future__ import annotations

from typing import Any

from sqlalchemy.orm import Session

from dmhub.requirements import schemas, service
from dmhub.science.envelope import AxisEnvelope, EnvelopeLine, PowerLawSegment
from dmhub.science.representations import SpectralQuantity
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World


def matrix_line() -> dict[str, Any]:
    axes = tuple(
        AxisEnvelope(
            axis,
            SpectralQuantity("narrowband_rms", "N", delta_f_hz=2.0),
            (PowerLawSegment(c=1.0, p=0.0, f_min_hz=2.0, f_max_hz=98.0),),
        )
        for axis in ("Fx", "Fz")
    )
    return EnvelopeLine(name="matrix limit", axes=axes).to_dict()


def _requirement_set(session: Session, world: World) -> None:
    row = service.create(
        session=session,
        project_id=world.demo.project_id,
        data=schemas.RequirementSetCreate(
            item="disturbance_vibration", name="Matrix requirement", lines=[matrix_line()]
        ),
        actor_id=world.demo.user_ids["reviewer"],
    )
    world.extra["requirement_set_id"] = row.id


WORLD_SETUP = [_requirement_set]

PATH_TARGETS = {
    # requirements belong to the project: every member sees them, the other supplier too
    "requirement_set_id": PathTarget(lambda w, p: str(w.extra["requirement_set_id"]), PROJECT_MEMBERS),
}


def _create(w: World, p: Persona) -> dict[str, Any]:
    return {"json": {"item": "ripple", "name": f"Ripple limit of {p.key}", "lines": [matrix_line()]}}


SAMPLES = {
    "requirements_create": _create,
    "requirements_update": lambda w, p: {"json": {"description": "edited in the matrix"}},
    "requirements_preview": lambda w, p: {"json": {"lines": [matrix_line()], "n_points": 5}},
}
