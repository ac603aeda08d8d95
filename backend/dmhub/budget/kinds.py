"""The ``budget.analyse`` job kind (issue #21, item 3): a scenario of the spacecraft configuration through
a transfer function to every evaluation output (:mod:`dmhub.budget.analysis`).

``prepare`` (in the request) resolves the scenario, its installations' model versions (the approved ones
unless chosen) and the transfer function, checks every source evaluates at every speed of the scenario
inside the grid (422 naming the parameter otherwise) and records the inputs: the SHA-256 of every model
version's content, of the transfer-function blob and of the configuration snapshot. ``run`` resolves them
again — failing if any changed — computes, and writes the arrays as an HDF5 blob; the
:class:`~dmhub.budget.models.BudgetResult` row is written in the transaction that marks the job succeeded.
"""

from __future__ import annotations

from typing import Any, cast

import pydantic
from sqlalchemy.orm import Session

from dmhub.analyses.defaults import refuse_over_memory
from dmhub.auth.roles import Permission
from dmhub.budget import analysis, service
from dmhub.budget.models import BudgetResult
from dmhub.budget.schemas import BudgetParams
from dmhub.core.config import Settings
from dmhub.jobs import results as job_results
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobKind, JobOutcome, JobScope, register
from dmhub.jobs.results import StoredBlob, check_input_refs, in_job, science
from dmhub.projects.access import ProjectAccess


def _inputs(r: analysis.Resolved) -> tuple[InputRef, ...]:
    refs = [InputRef("model_version", s.version_id, s.version_sha256) for s in r.sources]
    seen: set[Any] = set()
    unique = [ref for ref in refs if not (ref.id in seen or seen.add(ref.id))]  # four wheels, one version
    tf = r.transfer_function
    return (
        *unique,
        InputRef("budget_transfer_function", tf.id, tf.sha256),
        InputRef("budget_configuration", r.scenario.id, r.config_sha256),
    )


def prepare_budget(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    access.require(Permission.BUDGET_READ)
    p = cast(BudgetParams, params)
    r = analysis.resolve(session, access, p, access.project.id)
    refuse_over_memory(
        ["transfer_function_id"],
        analysis.working_bytes(r),
        f"propagating {len(r.sources)} source(s) to {len(r.outputs)} output(s)",
        limit=settings.job_max_memory_bytes,
    )
    from dmhub.core.storage import BlobStore

    tf = service.load_transfer_function(BlobStore(settings.blob_path), r.transfer_function)
    analysis.check(r, tf)
    return JobScope(project_id=access.project.id, equipment_id=None, organisation_id=None), _inputs(r)


def _compute(ctx: JobContext, r: analysis.Resolved) -> analysis.Computed:
    try:
        return analysis.compute(ctx.blobs, r, ctx.progress)
    except ValueError as exc:  # the job's error shows plain numbers, never numpy's reprs
        raise ValueError(analysis.plain_numbers(str(exc))) from None


def run_budget(ctx: JobContext) -> JobOutcome:
    p = BudgetParams.model_validate(ctx.params)
    ctx.progress(0.05, "reading the configuration, the models and the transfer function")
    with ctx.database.session() as session:
        from dmhub.budget.models import BudgetScenario

        scenario = session.get(BudgetScenario, p.scenario_id)
        if scenario is None:
            raise JobFailed("the scenario was deleted while the budget analysis waited")
        project_id = scenario.project_id
        r = in_job(lambda: analysis.resolve(session, None, p, project_id))
        check_input_refs(ctx, _inputs(r), "budget analysis")
        computed = science("budget", lambda: _compute(ctx, r))
        summary = analysis.summary(r, computed)
        columns = {
            "scenario_id": r.scenario.id,
            "transfer_function_id": r.transfer_function.id,
            "verdict": summary["verdict"],
            "draft": r.draft,
            "version_ids": sorted({str(s.version_id) for s in r.sources}),
        }
    ctx.progress(0.95, "storing the result")
    info = ctx.blobs.write_bytes(analysis.result_hdf5(computed, summary))

    scenario_id, tf_id, tf_name = r.scenario.id, r.transfer_function.id, r.transfer_function.name
    scenario_name = r.scenario.name

    def scope(session: Session, job: object) -> dict[str, Any]:
        # checked in the session that inserts the result: a clean failure, not a foreign-key error
        from dmhub.budget.models import BudgetScenario, BudgetTransferFunction

        if session.get(BudgetTransferFunction, tf_id) is None:
            raise JobFailed(f"the transfer function {tf_name!r} was deleted while the budget analysis ran")
        if session.get(BudgetScenario, scenario_id) is None:
            raise JobFailed(f"the scenario {scenario_name!r} was deleted while the budget analysis ran")
        return {"project_id": project_id}

    return job_results.finish(
        ctx,
        BudgetResult,
        StoredBlob(info.sha256, info.size_bytes),
        result_key="budget_result_id",
        summary=summary,
        scope=scope,
        columns=columns,
        audit_details={"verdict": summary["verdict"], "draft": r.draft},
        job_summary={"verdict": summary["verdict"], "draft": r.draft},
        extra_result={"verdict": summary["verdict"]},
    )


KIND = register(
    JobKind(
        "budget.analyse",
        BudgetParams,
        prepare_budget,
        run_budget,
        "a scenario of the spacecraft configuration through a transfer function: response spectra per "
        "source and total, cumulative RMS, pointing metrics and verdicts, contributions, allocation scales, "
        "jitter against speed",
    )
)
