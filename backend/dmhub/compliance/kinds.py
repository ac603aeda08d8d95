"""The ``compliance`` job kind: a measured analysis or a model version against a requirement set.

``prepare`` (in the request) resolves the requirement set, the subject and the model to compare with,
checks the caller may see them and that their quantities match the envelopes (a PSD against an rms
envelope is refused with the science's explanation, before any job exists). ``run`` (in a worker) reads
the same inputs — failing if any changed since — computes the report and writes the per-point arrays as
an HDF5 blob; the :class:`~dmhub.compliance.models.ComplianceResult` row is written in the transaction that
marks the job succeeded.
"""

from __future__ import annotations

import uuid
from typing import Any, cast

import pydantic
from sqlalchemy.orm import Session

from dmhub.audit import service as audit
from dmhub.compliance import results, service
from dmhub.compliance.models import ComplianceResult
from dmhub.compliance.schemas import ComplianceParams
from dmhub.core.config import Settings
from dmhub.core.errors import ProblemError
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobKind, JobOutcome, JobScope, register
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


def prepare_compliance(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    p = cast(ComplianceParams, params)
    r = service.resolve(session, access, p)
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
        try:
            r = service.resolve(session, None, p)
        except ProblemError as exc:
            raise JobFailed(f"the inputs changed since the job was requested: {exc.detail}") from None
        now = {(i.kind, i.id): i.sha256 for i in _inputs(r)}
        for ref in ctx.inputs:
            if now.get((ref.kind, ref.id)) != ref.sha256:
                raise JobFailed(
                    f"the {ref.kind.replace('_', ' ')} {ref.id} changed since the job was requested; start the "
                    "compliance check again"
                )
        ctx.progress(0.2, "judging every axis")
        try:
            computed = service.compute(ctx.blobs, r, p)
        except ValueError as exc:
            raise JobFailed(f"compliance: {exc}") from None
        summary = service.summary(r, computed, p)
        requirement = r.requirement.to_dict()
        requirement_sha = requirement_hash(r.requirement)
        subject = (r.subject.kind, r.subject.id, r.subject.equipment_id, r.subject.organisation_id)
        requirement_set_id = r.requirement_set.id
    ctx.progress(0.9, "storing the result")
    info = ctx.blobs.write_bytes(
        results.write(computed.reports, computed.comparisons, summary, computed.sweeps)
    )
    params = dict(ctx.params)
    inputs = [{"kind": i.kind, "id": str(i.id), "sha256": i.sha256} for i in ctx.inputs]
    job_id = ctx.job_id
    version = _software_version()

    def commit(session: Session) -> dict[str, Any]:
        existing = session.query(ComplianceResult).filter(ComplianceResult.job_id == job_id).one_or_none()
        if existing is not None:
            return {"compliance_id": str(existing.id)}
        row = ComplianceResult(
            id=uuid.uuid4(),
            project_id=_project_of(session, subject[2]),
            equipment_id=subject[2],
            organisation_id=subject[3],
            job_id=job_id,
            requirement_set_id=requirement_set_id,
            requirement=requirement,
            requirement_sha256=requirement_sha,
            subject_kind=subject[0],
            subject_id=subject[1],
            verdict=computed.verdict,
            params=params,
            inputs=inputs,
            summary=summary,
            software_version=version,
            result_sha256=info.sha256,
            result_size_bytes=info.size_bytes,
        )
        session.add(row)
        session.flush()
        audit.record(
            session,
            None,
            "compliance_result.created",
            row,
            details={"verdict": row.verdict, "job_id": str(job_id)},
        )
        return {"compliance_id": str(row.id), "verdict": computed.verdict}

    return JobOutcome(
        summary={
            "verdict": computed.verdict,
            "lines": [{"line": rep.line_name, "verdict": rep.verdict} for rep in computed.reports],
        },
        blobs=[("result", info.sha256)],
        commit=commit,
    )


def _project_of(session: Session, equipment_id: uuid.UUID) -> uuid.UUID:
    from dmhub.equipment.models import Equipment

    equipment = session.get(Equipment, equipment_id)
    if equipment is None:
        raise JobFailed("the equipment was deleted while the compliance check ran")
    return equipment.project_id


def _software_version() -> str:
    from dmhub.analyses.inputs import software_version

    return software_version()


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
