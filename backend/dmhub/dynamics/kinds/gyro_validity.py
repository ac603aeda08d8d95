"""The ``gyro_validity`` job kind: E_s of Craig's linear gyro solution over φ₀ × f per β (TM-568)."""

from __future__ import annotations

import math
from typing import cast

import numpy as np
import pydantic
from sqlalchemy.orm import Session

from dmhub.analyses.defaults import refuse_over_memory
from dmhub.analyses.inputs import field_problem
from dmhub.analyses.results import Array, Axis, ResultData, Table
from dmhub.core.config import Settings
from dmhub.equipment.models import Equipment
from dmhub.jobs.registry import InputRef, JobContext, JobOutcome, JobScope
from dmhub.jobs.results import in_job, science
from dmhub.projects.access import ProjectAccess
from dmhub.science.dynamics import gyro as sci_gyro
from dmhub.science.units import RPM_PER_RAD_S

from ..schemas import GyroValidityParams
from .common import _metadata, equipment_param, finish

# --- gyro_validity ----------------------------------------------------------------------------------------


def etg_parameters(p: GyroValidityParams) -> sci_gyro.EtgParameters:
    if p.parameters is None:
        return sci_gyro.EtgParameters.table1()
    return sci_gyro.EtgParameters(**p.parameters.model_dump())


def _gyro_checks(
    session: Session, access: ProjectAccess | None, p: GyroValidityParams
) -> tuple[sci_gyro.EtgParameters, Equipment | None]:
    equipment = None
    if p.equipment_id is not None:
        equipment = equipment_param(session, access, p.equipment_id)
        if equipment.kind != "iru_gyro":
            raise field_problem(
                ["equipment_id"], f"equipment {equipment.name!r} is a {equipment.kind}, not an iru_gyro"
            )
    try:
        params = etg_parameters(p)
        sci_gyro.tuning_speed_rad_s(params)
    except ValueError as exc:
        message = str(exc)
        name = message.split("=", 1)[0].strip()
        fields = sci_gyro.EtgParameters.__dataclass_fields__
        loc: list[str | int] = ["parameters", name] if name in fields else ["parameters"]
        raise field_problem(loc, message) from None
    return params, equipment


#: Bytes one simulated sample of one grid point holds: solve_ivp's solution at the sample times (a list of
#: small state arrays, then the (4, n) array), the nonlinear and Craig responses (time, hinge and case
#: angles), θ_t of both and the error E_crg — about 24 float64 values plus the list's per-sample objects.
GYRO_BYTES_PER_SAMPLE = 400


def gyro_validity_working_bytes(p: GyroValidityParams) -> int:
    """Working memory of a ``gyro_validity`` job [bytes]: one grid point is simulated at a time, so the
    samples of one simulation (``duration_s / sample_interval_s + 1``) times
    :data:`GYRO_BYTES_PER_SAMPLE`, plus the map itself (β × φ₀ × f)."""
    n_samples = round(p.duration_s / p.sample_interval_s) + 1
    points = len(p.axis_angles_deg) * len(p.amplitudes_deg) * len(p.frequencies_hz)
    return GYRO_BYTES_PER_SAMPLE * n_samples + 8 * 4 * points


def prepare_gyro_validity(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    p = cast(GyroValidityParams, params)
    n_samples = round(p.duration_s / p.sample_interval_s) + 1
    refuse_over_memory(
        ["sample_interval_s"],
        gyro_validity_working_bytes(p),
        f"a simulation of {n_samples} samples (duration_s / sample_interval_s)",
        limit=settings.job_max_memory_bytes,
    )
    _, equipment = _gyro_checks(session, access, p)
    if equipment is not None:
        scope = JobScope(access.project.id, equipment.id, equipment.organisation_id)
    else:
        scope = JobScope(access.project.id, None, access.organisation_scope)
    return scope, ()


def run_gyro_validity(ctx: JobContext) -> JobOutcome:
    p = GyroValidityParams.model_validate(ctx.params)
    with ctx.database.session() as session:
        params, _ = in_job(lambda: _gyro_checks(session, None, p))
    spin = None if p.spin_rpm is None else p.spin_rpm / RPM_PER_RAD_S
    total = len(p.amplitudes_deg) * len(p.frequencies_hz) * len(p.axis_angles_deg)
    ctx.progress(0.01, f"{total} grid points")

    def progress(fraction: float, message: str) -> None:
        ctx.progress(0.02 + 0.93 * fraction, message)

    vmap = science(
        "validity map",
        lambda: sci_gyro.validity_map(
            params,
            amplitudes_rad=[math.radians(a) for a in p.amplitudes_deg],
            frequencies_hz=p.frequencies_hz,
            axis_angles_rad=[math.radians(b) for b in p.axis_angles_deg],
            reference=p.reference,
            start=p.start,
            phase_rad=math.radians(p.phase_deg),
            spin_rad_s=spin,
            duration_s=p.duration_s,
            sample_interval_s=p.sample_interval_s,
            case_angles=p.case_angles,
            method=p.method,
            rtol=p.rtol,
            progress=progress,
        ),
    )
    errors = np.asarray(vmap.error_percent, dtype=np.float64)
    valid = vmap.valid(limit_percent=p.limit_percent)
    axes = {
        "axis_angle_deg": Axis("axis_angle_deg", np.asarray(p.axis_angles_deg, dtype=np.float64), "deg", "β"),
        "amplitude_deg": Axis("amplitude_deg", np.asarray(p.amplitudes_deg, dtype=np.float64), "deg", "φ₀"),
        "frequency_hz": Axis("frequency_hz", np.asarray(p.frequencies_hz, dtype=np.float64), "Hz", "f"),
    }
    dims = ("axis_angle_deg", "amplitude_deg", "frequency_hz")
    table = Table(
        "validity",
        (
            Array("error_percent", errors, dims, "%", "E_s = sqrt(2)/φ₀·E_crms·100 (TM-568 eq. 3.5)"),
            Array("valid", valid, dims, "", f"E_s < {p.limit_percent:g} %"),
        ),
    )
    tuning = sci_gyro.tuning_speed_rad_s(params)
    parameters = {name: getattr(params, name) for name in sci_gyro.EtgParameters.__dataclass_fields__}
    resolved = {
        "parameters": parameters,
        "parameters_source": "TM-568 table 1" if p.parameters is None else "given",
        "spin_rad_s": vmap.spin_rad_s,
        "tuning_speed_rad_s": tuning,
        "reference": vmap.reference,
        "start": vmap.start,
        "case_angles": vmap.case_angles,
        "phase_rad": vmap.phase_rad,
        "duration_s": vmap.duration_s,
        "sample_interval_s": vmap.sample_interval_s,
        "rtol": vmap.rtol,
        "method": p.method,
        "limit_percent": p.limit_percent,
    }
    result = ResultData(
        "gyro_validity",
        ("E_s",),
        ("%",),
        axes,
        {"validity": table},
        _metadata(ctx, "gyro_validity", resolved),
    )
    panels = []
    for i, beta in enumerate(p.axis_angles_deg):
        panels.append(
            {
                "beta_deg": beta,
                "max_error_percent": float(np.nanmax(errors[i])),
                "valid_fraction": float(np.mean(valid[i])),
            }
        )
    summary = {
        "kind": "gyro_validity",
        "reference": vmap.reference,
        "start": vmap.start,
        "spin_rad_s": vmap.spin_rad_s,
        "spin_rpm": vmap.spin_rad_s * RPM_PER_RAD_S,
        "tuning_speed_rad_s": tuning,
        "axis_angles_deg": list(p.axis_angles_deg),
        "amplitudes_deg": list(p.amplitudes_deg),
        "frequencies_hz": list(p.frequencies_hz),
        "error_percent": {"value": errors.tolist(), "unit": "%", "dims": list(dims)},
        "limit_percent": p.limit_percent,
        "panels": panels,
        "n_points": int(errors.size),
        "rhs_evaluations": int(vmap.rhs_evaluations),
        "duration_s": vmap.duration_s,
    }
    return finish(ctx, "gyro_validity", result, resolved, summary)
