"""Shared helpers of the analyses' job kinds: units, scope and input references, the Analysis row's finish."""

from __future__ import annotations

import math
import uuid
from collections.abc import Callable, Sequence
from typing import Any, TypeVar, cast

import numpy as np
import pydantic
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.core.config import Settings
from dmhub.jobs import results as job_results
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobOutcome, JobScope
from dmhub.jobs.results import ResultRow, StoredBlob, in_job, inputs_json, requested_sha256, science
from dmhub.projects.access import ProjectAccess
from dmhub.science import design as sci_design
from dmhub.science import jig as sci_jig
from dmhub.science import spectra as sci_spectra

from ..defaults import ParameterError, Plan, check_frequency, make_plan
from ..inputs import (
    FieldErrors,
    JigCorrectionInfo,
    RecordingInfo,
    Resolved,
    check_channels,
    load,
    software_version,
)
from ..models import Analysis
from ..results import Axis, ResultData, jsonable, write_result_blob

FloatArray = NDArray[np.float64]
T = TypeVar("T")
TWO_PI = 2.0 * math.pi

#: Largest spectrogram (channels × frequencies × segments) a job may produce.
MAX_SPECTROGRAM_VALUES = 30_000_000
#: Lines per channel listed in the JSON summary (all of them are in the HDF5 result).
SUMMARY_LINES_PER_CHANNEL = 100


# --- units -----------------------------------------------------------------------------------------------


def _paren(unit: str) -> str:
    return unit if unit and all(c not in unit for c in " /*·^") else f"({unit})"


def psd_unit(unit: str) -> str:
    return f"{_paren(unit)}^2/Hz" if unit else "1/Hz"


def ratio_unit(num: str, den: str) -> str:
    if num == den:
        return "1"
    return f"{num or '1'}/{_paren(den) if den else '1'}"


def plan_or_error(errors: FieldErrors, build: Callable[[], Plan]) -> Plan | None:
    try:
        return build()
    except ParameterError as exc:
        errors.add([exc.field], str(exc))
        return None


Prepare = Callable[
    [Session, ProjectAccess, pydantic.BaseModel, Settings], tuple[JobScope, tuple[InputRef, ...]]
]


def prepare_from(
    resolve: Callable[[Session, ProjectAccess, Any, int], T],
    scope_and_refs: Callable[[T], tuple[JobScope, tuple[InputRef, ...]]],
) -> Prepare:
    """The ``prepare`` of a kind: its inputs resolved for the caller (``resolve(session, access, params,
    max_memory_bytes)``, the same function ``run`` resolves them again with, :func:`inputs_in_job`), then
    the job's scope and its input references from them."""

    def prepare(
        session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
    ) -> tuple[JobScope, tuple[InputRef, ...]]:
        return scope_and_refs(resolve(session, access, params, settings.job_max_memory_bytes))

    return prepare


def recording_scope(inputs: Any) -> tuple[JobScope, tuple[InputRef, ...]]:
    """Scope and input of a kind that reads one recording (``inputs.main``)."""
    return scope_of(inputs.main), (ref(inputs.main.recording),)


def inputs_in_job(ctx: JobContext, resolve: Callable[[Session, None, Any, int], T], p: Any) -> T:
    """A kind's inputs resolved again inside the job, as ``prepare`` resolved them (``resolve(session,
    access=None, params, max_memory_bytes)``); what changed since the request fails the job
    (:func:`dmhub.jobs.results.in_job`)."""
    with ctx.database.session() as session:
        return cast(T, in_job(lambda: resolve(session, None, p, ctx.settings.job_max_memory_bytes)))


def channels_and_plan(
    errors: FieldErrors, main: Resolved, p: Any, *, max_memory_bytes: int | None, **plan: Any
) -> tuple[tuple[str, ...], Plan | None]:
    """The analysed channels of the one recording a kind reads (``p.channels``, errors at ``channels``)
    and its plan (:func:`dmhub.analyses.defaults.make_plan` with the equipment's defaults; ``plan``: its
    options), or None with the error collected."""
    rec = main.recording
    channels = check_channels(errors, rec, p.channels, ["channels"])
    built = plan_or_error(
        errors,
        lambda: make_plan(
            p,
            main.equipment.kind,
            main.equipment.method,
            rec.fs_hz,
            rec.n_samples,
            max_memory_bytes=max_memory_bytes,
            **plan,
        ),
    )
    return channels, built


def frequency_or_error(errors: FieldErrors, name: str, value: float | None, fs_hz: float) -> None:
    try:
        check_frequency(name, value, fs_hz)
    except ParameterError as exc:
        errors.add([exc.field], str(exc))


def read_preprocessed(ctx: JobContext, rec: RecordingInfo, channels: Sequence[str], plan: Plan) -> FloatArray:
    """The recording's ``channels`` read from its blob and preprocessed by ``plan`` (the kinds' first 5 %)."""
    ctx.progress(0.05, "reading")
    return science("preprocessing", lambda: load(ctx.blobs, rec, channels, rec.fs_hz, plan.pre))


def recording_resolved(main: Resolved, channels: Sequence[str], plan: Plan) -> dict[str, Any]:
    """The ``resolved`` parameters every kind that reads one recording starts with: the recording, its run,
    the channels, its sampling and the processing plan (:meth:`Plan.as_dict`)."""
    rec = main.recording
    return {
        "recording_id": str(rec.id),
        "run_id": str(main.run.id),
        "channels": list(channels),
        "fs_hz": rec.fs_hz,
        "n_samples": rec.n_samples,
        **plan.as_dict(rec.fs_hz),
    }


def scope_of(r: Resolved) -> JobScope:
    return JobScope(
        project_id=r.equipment.project_id,
        equipment_id=r.equipment.id,
        organisation_id=r.equipment.organisation_id,
    )


def ref(rec: RecordingInfo) -> InputRef:
    return InputRef(kind="recording", id=rec.id, sha256=rec.sha256)


def unique_refs(recs: Sequence[RecordingInfo]) -> tuple[InputRef, ...]:
    seen: dict[uuid.UUID, InputRef] = {}
    for rec in recs:
        seen.setdefault(rec.id, ref(rec))
    return tuple(seen.values())


def jig_ref(jig: JigCorrectionInfo) -> InputRef:
    """A stored jig correction as a job input: its Q blob's SHA-256."""
    return InputRef(kind="jig_correction", id=jig.id, sha256=jig.q_sha256)


def check_jig_input(ctx: JobContext, jig: JigCorrectionInfo) -> None:
    """The jig correction read is the one the job was requested with (same Q blob), as
    :func:`check_inputs` for recordings."""
    requested = requested_sha256(ctx, "jig_correction", jig.id)
    if requested != jig.q_sha256:
        was = f"requested with Q {requested[:12]}…" if requested else "not requested with it"
        raise JobFailed(
            f"jig correction {jig.id} ({jig.name!r}) is not the one this job was requested for: its Q is now "
            f"{jig.q_sha256[:12]}…, the job was {was}; start the analysis again"
        )


def base_metadata(
    ctx: JobContext, kind: str, resolved: dict[str, Any], *, key: str = "analysis_kind"
) -> dict[str, Any]:
    """The result blob's provenance: the kind (under ``key``), the parameters as requested and as used,
    the inputs with their hashes and the software version."""
    return {
        key: kind,
        "params": ctx.params,
        "resolved": jsonable(resolved),
        "inputs": inputs_json(ctx),
        "software_version": software_version(),
    }


def finish_result(
    ctx: JobContext,
    row_type: type[ResultRow],
    result: ResultData,
    *,
    kind: str,
    resolved: dict[str, Any],
    summary: dict[str, Any],
    scope: Callable[[Session, Any], dict[str, Any]],
    result_key: str,
    at: float = 0.95,
) -> JobOutcome:
    """Store ``result`` as the HDF5 blob and return :func:`dmhub.jobs.results.finish`'s outcome for a row of
    ``row_type`` with the kind and the resolved parameters (analyses and dynamics results)."""
    ctx.progress(at, "storing the result")
    sha, size = write_result_blob(result, ctx.blobs)
    return job_results.finish(
        ctx,
        row_type,
        StoredBlob(sha, size),
        result_key=result_key,
        summary=jsonable(summary),
        scope=scope,
        columns={"kind": kind, "resolved": jsonable(resolved)},
        audit_details={"kind": kind},
    )


def finish(
    ctx: JobContext,
    kind: str,
    equipment_id: uuid.UUID,
    result: ResultData,
    resolved: dict[str, Any],
    summary: dict[str, Any],
) -> JobOutcome:
    """Store the result blob and return the outcome whose ``commit`` writes the Analysis row
    (:func:`dmhub.jobs.results.finish`) in the equipment's scope."""

    def scope(session: Session, job: object) -> dict[str, Any]:
        from dmhub.equipment.models import Equipment

        equipment = session.get(Equipment, equipment_id)
        if equipment is None:
            raise JobFailed("the equipment was deleted while the analysis ran")
        return {
            "project_id": equipment.project_id,
            "equipment_id": equipment.id,
            "organisation_id": equipment.organisation_id,
        }

    return finish_result(
        ctx,
        Analysis,
        result,
        kind=kind,
        resolved=resolved,
        summary=summary,
        scope=scope,
        result_key="analysis_id",
    )


def grid_summary(psd: sci_spectra.PsdResult) -> dict[str, Any]:
    accuracy = None
    if psd.average == "mean":
        accuracy = sci_design.accuracy_of_psd(psd)
    return {
        "fs_hz": psd.fs_hz,
        "df_hz": psd.df_hz,
        "segment_samples": psd.segment_samples,
        "segment_s": psd.segment_s,
        "nfft": psd.nfft,
        "n_segments": psd.n_segments,
        "window": psd.window,
        "overlap": psd.overlap,
        "average": psd.average,
        "normalised_random_error": accuracy,
    }


def freq_axis(freq_hz: FloatArray) -> Axis:
    return Axis("freq_hz", freq_hz, "Hz", "one-sided frequency grid rfftfreq(nfft, 1/fs)")


INTERFACE_CHANNELS = sci_jig.INTERFACE_CHANNELS
