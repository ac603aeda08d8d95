"""The ``compliance`` job kind: a measured analysis or a model version against a requirement set.

``prepare`` (in the request) resolves the requirement set, the subject and the model to compare with,
checks the caller may see them and that their quantities match the envelopes (a PSD against an rms
envelope is refused with the science's explanation, before any job exists). ``run`` (in a worker) reads
the same inputs — failing if any changed since — computes the report and writes the per-point arrays as
an HDF5 blob; the :class:`~dmhub.compliance.models.ComplianceResult` row is written in the transaction that
marks the job succeeded.
"""

from __future__ import annotations

import math
from typing import Any, cast

import pydantic
from sqlalchemy.orm import Session

from dmhub.analyses.defaults import refuse_over_memory
from dmhub.compliance import results, service
from dmhub.compliance.models import ComplianceResult
from dmhub.compliance.schemas import ComplianceParams
from dmhub.core.config import Settings
from dmhub.jobs import results as job_results
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobKind, JobOutcome, JobScope, register
from dmhub.jobs.results import StoredBlob, check_input_refs, in_job, science
from dmhub.projects.access import ProjectAccess
from dmhub.requirements.service import requirement_hash


def _inputs(r: service.Resolved) -> tuple[InputRef, ...]:
    refs = [
        InputRef("requirement_set", r.requirement_set.id, requirement_hash(r.requirement)),
        InputRef(r.subject.kind, r.subject.id, r.subject.sha256),
    ]
    if r.compare is not None:
        refs.append(InputRef("model_version", r.compare.id, r.compare.sha256))
    return tuple(refs)


#: float64 arrays per bin (or line) of one judged axis that the report keeps: frequency, value, limit,
#: margin, verdict, assessable mask, background and the exceeding flags.
BIN_ARRAYS = 8


def compliance_working_bytes(r: service.Resolved, p: ComplianceParams) -> int:
    """Working memory of a ``compliance`` job [bytes]. A measured subject: its result blob read and
    decoded (twice its stored size) and :data:`BIN_ARRAYS` per bin of the spectrum for every judged axis
    of every envelope line. A model subject: :data:`BIN_ARRAYS` per point of the model grid ``k·delta_f_hz``
    over each PSD envelope's band (:func:`dmhub.compliance.service` evaluates the model there; a speed
    sweep keeps one speed's arrays at a time and the worst speed's report), plus the speed grid."""
    envelopes = [env for line in r.lines for env in line.axes]
    analysis = r.subject.analysis
    if analysis is not None:
        nfft = int((analysis.summary.get("grid") or {}).get("nfft") or 0)
        bins = nfft // 2 + 1 if analysis.kind == "spectrum" else 0
        return 2 * int(analysis.result_size_bytes) + 8 * BIN_ARRAYS * bins * len(envelopes)
    points = 0
    for env in envelopes:
        if env.quantity.kind == "psd":
            k0 = math.ceil(env.f_min_hz / p.delta_f_hz - 1e-9)
            k1 = math.floor(env.f_max_hz / p.delta_f_hz + 1e-9)
            points += max(k1 - k0 + 1, 0)
    speeds = p.speed_points if r.speed_range_rad_s is not None else 1
    return 8 * BIN_ARRAYS * points + 8 * 4 * speeds * len(envelopes)


def prepare_compliance(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    p = cast(ComplianceParams, params)
    r = service.resolve(session, access, p)
    refuse_over_memory(
        ["analysis_id"] if r.subject.kind == "analysis" else ["delta_f_hz"],
        compliance_working_bytes(r, p),
        f"judging {sum(len(line.axes) for line in r.lines)} envelope axis(es) of {len(r.lines)} line(s)",
        limit=settings.job_max_memory_bytes,
    )
    service.check(r, p)
    scope = JobScope(
        project_id=access.project.id,
        equipment_id=r.subject.equipment_id,
        organisation_id=r.subject.organisation_id,
    )
    return scope, _inputs(r)


def run_compliance(ctx: JobContext) -> JobOutcome:
    p = ComplianceParams.model_validate(ctx.params)
    ctx.progress(0.05, "reading the requirement and the subject")
    with ctx.database.session() as session:
        r = in_job(lambda: service.resolve(session, None, p))
        check_input_refs(ctx, _inputs(r), "compliance check")
        ctx.progress(0.2, "judging every axis")
        computed = science("compliance", lambda: service.compute(ctx.blobs, r, p))
        summary = service.summary(r, computed, p)
        requirement = r.requirement.to_dict()
        requirement_sha = requirement_hash(r.requirement)
        subject = (r.subject.kind, r.subject.id, r.subject.equipment_id, r.subject.organisation_id)
        requirement_set_id = r.requirement_set.id
    ctx.progress(0.9, "storing the result")
    info = ctx.blobs.write_bytes(
        results.write(computed.reports, computed.comparisons, summary, computed.sweeps)
    )

    def scope(session: Session, job: object) -> dict[str, Any]:
        from dmhub.equipment.models import Equipment

        equipment = session.get(Equipment, subject[2])
        if equipment is None:
            raise JobFailed("the equipment was deleted while the compliance check ran")
        return {"project_id": equipment.project_id, "equipment_id": subject[2], "organisation_id": subject[3]}

    return job_results.finish(
        ctx,
        ComplianceResult,
        StoredBlob(info.sha256, info.size_bytes),
        result_key="compliance_id",
        summary=summary,
        scope=scope,
        columns={
            "requirement_set_id": requirement_set_id,
            "requirement": requirement,
            "requirement_sha256": requirement_sha,
            "subject_kind": subject[0],
            "subject_id": subject[1],
            "verdict": computed.verdict,
        },
        audit_details={"verdict": computed.verdict},
        job_summary={
            "verdict": computed.verdict,
            "lines": [{"line": rep.line_name, "verdict": rep.verdict} for rep in computed.reports],
        },
        extra_result={"verdict": computed.verdict},
    )


KIND = register(
    JobKind(
        "compliance",
        ComplianceParams,
        prepare_compliance,
        run_compliance,
        "a measured spectrum or line table, or a model (at a speed), against a requirement set: pass / fail / "
        "not assessable per axis, worst margin, exceeding ranges; flight model vs model",
    )
)
