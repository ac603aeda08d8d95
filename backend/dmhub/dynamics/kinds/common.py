"""Shared by the dynamics job kinds: units, the DynamicsResult row's finish and the blob's metadata."""

from __future__ import annotations

import math
import uuid
from typing import Any

import numpy as np
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.analyses.inputs import field_problem
from dmhub.analyses.kinds.common import base_metadata, finish_result
from dmhub.analyses.results import ResultData
from dmhub.equipment.models import Equipment
from dmhub.jobs.models import Job
from dmhub.jobs.registry import JobContext, JobFailed, JobOutcome
from dmhub.projects.access import ProjectAccess

from .. import service
from ..models import DynamicsResult

FloatArray = NDArray[np.float64]
TWO_PI = 2.0 * math.pi
FORCE_TORQUE_UNITS = ("N", "N m")
EVALUATE_KIND = service.EVALUATE_JOB


# --- shared -----------------------------------------------------------------------------------------------


def finish(
    ctx: JobContext, kind: str, result: ResultData, resolved: dict[str, Any], summary: dict[str, Any]
) -> JobOutcome:
    """Store the result blob and return the outcome whose ``commit`` writes the DynamicsResult row with the
    job's scope (:func:`dmhub.analyses.kinds.common.finish_result`)."""

    def scope(session: Session, job: Job | None) -> dict[str, Any]:
        if job is None:
            raise JobFailed("the job row disappeared while it ran")
        if job.equipment_id is not None and session.get(Equipment, job.equipment_id) is None:
            raise JobFailed("the equipment was deleted while the job ran")
        return {
            "project_id": job.project_id,
            "equipment_id": job.equipment_id,
            "organisation_id": job.organisation_id,
        }

    return finish_result(
        ctx,
        DynamicsResult,
        result,
        kind=kind,
        resolved=resolved,
        summary=summary,
        scope=scope,
        result_key="dynamics_result_id",
        at=0.97,
    )


def _metadata(ctx: JobContext, kind: str, resolved: dict[str, Any]) -> dict[str, Any]:
    return base_metadata(ctx, kind, resolved, key="dynamics_kind")


def equipment_param(session: Session, access: ProjectAccess | None, equipment_id: uuid.UUID) -> Equipment:
    """The equipment ``params.equipment_id`` names, when the caller may see it (``access`` None: inside the
    job, any); else the 422 naming ``equipment_id``."""
    from dmhub.equipment.dependencies import visible_equipment

    equipment = (
        visible_equipment(session, equipment_id, access)
        if access is not None
        else session.get(Equipment, equipment_id)
    )
    if equipment is None:
        raise field_problem(["equipment_id"], f"there is no equipment {equipment_id} in this project")
    return equipment
