"""The dynamics job kinds (issue 8): ``wheel_fit``, ``gyro_validity`` and ``dynamics_evaluate``.

``wheel_fit`` identifies the empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) of every component
from a waterfall of constant-speed runs (:func:`dmhub.science.dynamics.wheel.fit_harmonic_model`) and the
static and dynamic imbalance from the 1N lines (:func:`~dmhub.science.dynamics.wheel.imbalance_from_1n_lines`,
U_s = F/Ω², U_d = T/Ω², Ω in rad/s; kg m and kg m², also g·cm and g·cm²). Its input is a ``waterfall``
analysis (read from its immutable result blob) or the runs themselves (the waterfall is then computed in the
job, with the analyses' preprocessing and spectral defaults of the equipment kind).

``gyro_validity`` maps E_s of Craig's linear gyro solution (TM-568 eq. 3.5) over φ₀ × f for each axis angle
β (:func:`dmhub.science.dynamics.gyro.validity_map`), reporting progress after every grid point; its figure
is the heatmap of :func:`dmhub.figures.gyro.validity_figure`.

``dynamics_evaluate`` evaluates a representation (any kind of §6.3 or a dynamics model) or the axes of a
disturbance-model version with the science's own ``to_time_series`` / ``to_spectrum`` / ``to_lines`` — the
numbers of the instant ``POST …/dynamics/evaluate`` at the same parameters, bit for bit — for what is too
large for it (:data:`~dmhub.dynamics.schemas.JOB_SERIES_SAMPLES` samples,
:data:`~dmhub.dynamics.schemas.JOB_SPECTRUM_BINS` bins). The request is checked by evaluating a few samples
and bins of every axis (so the science's refusals are 422s naming the field, not failed jobs); the job
reports progress before every axis × output and, while one science call runs (the stepper drive integrates
sample by sample, about 7 s per million samples), checks for a cancel request every 0.2 s
(:func:`interruptible`). Result tables: ``time_series`` (channel × ``time_s``), ``spectrum`` (channel ×
``freq_hz``, NaN where the representation does not define it) and ``lines`` (one row per line: channel,
freq_hz, amplitude, phase_rad, label, unit); the summary has per axis the rms, extremes, phase source and
seed, the spectrum's maximum and the number of lines.

All store their arrays as one deterministic HDF5 blob in the layout of :mod:`dmhub.analyses.results` and a
:class:`~dmhub.dynamics.models.DynamicsResult` row written by ``commit`` in the transaction that marks the
job succeeded (its scope — project, equipment, organisation — is the job's).
"""

from __future__ import annotations

import math
import threading
import uuid
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from functools import partial
from typing import Any, cast

import numpy as np
import pydantic
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.analyses.dependencies import visible_analysis
from dmhub.analyses.inputs import (
    FieldErrors,
    Prefetcher,
    Resolved,
    check_channels,
    field_problem,
    load,
    resolve_runs,
    software_version,
)
from dmhub.analyses.kinds import Plan, check_inputs, make_plan, plan_or_error
from dmhub.analyses.models import Analysis
from dmhub.analyses.results import Array, Axis, ResultData, Table, jsonable, read_hdf5, write_result_blob
from dmhub.audit import service as audit
from dmhub.core.config import Settings
from dmhub.core.errors import ProblemError
from dmhub.equipment.models import Equipment
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobKind, JobOutcome, JobScope, register
from dmhub.projects.access import ProjectAccess
from dmhub.science import timefreq as sci_timefreq
from dmhub.science.dynamics import gyro as sci_gyro
from dmhub.science.dynamics import wheel as sci_wheel
from dmhub.science.representations import HarmonicModel, representation_from_dict
from dmhub.science.units import RPM_PER_RAD_S

from . import schemas, service
from .models import DynamicsResult
from .schemas import DynamicsEvaluateParams, GyroValidityParams, WheelFitParams

FloatArray = NDArray[np.float64]
TWO_PI = 2.0 * math.pi
FORCE_TORQUE_UNITS = ("N", "N m")
EVALUATE_KIND = service.EVALUATE_JOB


# --- shared -----------------------------------------------------------------------------------------------


def in_job(build: Callable[[], Any]) -> Any:
    """Resolve the inputs again inside the job; what was fine when requested but is not any more fails the
    job with the reason."""
    try:
        return build()
    except ProblemError as exc:
        details = "; ".join(f"{'.'.join(str(p) for p in e['loc'][2:])}: {e['msg']}" for e in exc.errors or [])
        raise JobFailed(f"the inputs changed since the job was requested: {details or exc.detail}") from None


def science(step: str, fn: Callable[[], Any]) -> Any:
    try:
        return fn()
    except ValueError as exc:
        raise JobFailed(f"{step}: {exc}") from None


def _inputs_json(ctx: JobContext) -> list[dict[str, Any]]:
    return [{"kind": i.kind, "id": str(i.id), "sha256": i.sha256} for i in ctx.inputs]


def finish(
    ctx: JobContext, kind: str, result: ResultData, resolved: dict[str, Any], summary: dict[str, Any]
) -> JobOutcome:
    """Store the result blob and return the outcome whose ``commit`` writes the DynamicsResult row with the
    job's scope."""
    ctx.progress(0.97, "storing the result")
    sha, size = write_result_blob(result, ctx.blobs)
    summary_json = jsonable(summary)
    resolved_json = jsonable(resolved)
    params = dict(ctx.params)
    inputs = _inputs_json(ctx)
    version = software_version()
    job_id = ctx.job_id

    def commit(session: Session) -> dict[str, Any]:
        from dmhub.jobs.models import Job

        existing = session.query(DynamicsResult).filter(DynamicsResult.job_id == job_id).one_or_none()
        if existing is not None:  # the same job finishing twice must not write two results
            return {"dynamics_result_id": str(existing.id)}
        job = session.get(Job, job_id)
        if job is None:
            raise JobFailed("the job row disappeared while it ran")
        if job.equipment_id is not None and session.get(Equipment, job.equipment_id) is None:
            raise JobFailed("the equipment was deleted while the job ran")
        row = DynamicsResult(
            id=uuid.uuid4(),
            project_id=job.project_id,
            equipment_id=job.equipment_id,
            organisation_id=job.organisation_id,
            kind=kind,
            job_id=job_id,
            params=params,
            resolved=resolved_json,
            inputs=inputs,
            software_version=version,
            summary=summary_json,
            result_sha256=sha,
            result_size_bytes=size,
        )
        session.add(row)
        session.flush()
        audit.record(
            session,
            None,
            "dynamics_result.created",
            row,
            project_id=job.project_id,
            details={"kind": kind, "job_id": str(job_id)},
        )
        return {"dynamics_result_id": str(row.id)}

    return JobOutcome(summary=summary_json, blobs=[("result", sha)], commit=commit)


def _metadata(ctx: JobContext, kind: str, resolved: dict[str, Any]) -> dict[str, Any]:
    return {
        "dynamics_kind": kind,
        "params": ctx.params,
        "resolved": jsonable(resolved),
        "inputs": _inputs_json(ctx),
        "software_version": software_version(),
    }


# --- wheel_fit: inputs ------------------------------------------------------------------------------------


@dataclass
class WaterfallSource:
    """Where the waterfall comes from: a stored analysis, or runs to compute it from."""

    equipment_id: uuid.UUID
    project_id: uuid.UUID
    organisation_id: uuid.UUID
    equipment_name: str
    components: tuple[str, ...]
    units: tuple[str, ...]
    n_speeds: int
    fs_hz: float
    analysis: Analysis | None = None
    runs: list[Resolved] | None = None
    plan: Plan | None = None


def _default_components(channels: Sequence[str], units: Sequence[str]) -> tuple[str, ...]:
    chosen = tuple(c for c, u in zip(channels, units, strict=True) if u in FORCE_TORQUE_UNITS)
    return chosen or tuple(channels)


def _check_components(
    errors: FieldErrors, p: WheelFitParams, channels: Sequence[str], units: Sequence[str]
) -> tuple[tuple[str, ...], tuple[str, ...]]:
    if p.components is None:
        comps = _default_components(channels, units)
    else:
        comps = tuple(p.components)
        seen: set[str] = set()
        for i, name in enumerate(comps):
            if name not in channels:
                errors.add(
                    ["components", i], f"unknown channel {name!r}; the waterfall has {', '.join(channels)}"
                )
            elif name in seen:
                errors.add(["components", i], f"channel {name!r} is given twice")
            seen.add(name)
    unit_of = dict(zip(channels, units, strict=True))
    return comps, tuple(unit_of.get(c, "") for c in comps)


def _waterfall_source(
    session: Session, access: ProjectAccess | None, p: WheelFitParams, max_memory_bytes: int
) -> WaterfallSource:
    errors = FieldErrors()
    if p.waterfall_analysis_id is not None:
        where = ["waterfall_analysis_id"]
        if access is not None:
            analysis = visible_analysis(session, p.waterfall_analysis_id, access)
        else:
            analysis = session.get(Analysis, p.waterfall_analysis_id)
        if analysis is None:
            raise field_problem(where, f"there is no analysis {p.waterfall_analysis_id} in this project")
        if analysis.kind != "waterfall":
            raise field_problem(where, f"analysis {analysis.id} is a {analysis.kind}, not a waterfall")
        equipment = session.get(Equipment, analysis.equipment_id)
        if equipment is None:
            raise field_problem(where, "the analysis' equipment no longer exists")
        channels = [str(c) for c in analysis.resolved.get("channels", [])]
        units = [str(c.get("unit", "")) for c in analysis.summary.get("channels", [])]
        if len(units) != len(channels):
            units = [""] * len(channels)
        n_speeds = int(analysis.summary.get("n_rows", 0))
        comps, comp_units = _check_components(errors, p, channels, units)
        if p.min_runs > n_speeds:
            errors.add(["min_runs"], f"min_runs={p.min_runs} exceeds the {n_speeds} speeds of the waterfall")
        errors.raise_if_any()
        return WaterfallSource(
            equipment.id,
            equipment.project_id,
            equipment.organisation_id,
            equipment.name,
            comps,
            comp_units,
            n_speeds,
            float(analysis.resolved.get("fs_hz", 0.0)),
            analysis=analysis,
        )
    assert p.run_ids is not None
    runs: list[Resolved] = []
    seen_ids: set[uuid.UUID] = set()
    resolved_runs = resolve_runs(session, access, p.run_ids)
    for i, run_id in enumerate(p.run_ids):
        loc: list[str | int] = ["run_ids", i]
        if run_id in seen_ids:
            errors.add(loc, f"run {run_id} is given twice")
            continue
        seen_ids.add(run_id)
        r = resolved_runs[run_id]
        if isinstance(r, str):
            errors.add(loc, r)
            continue
        if runs and r.equipment.id != runs[0].equipment.id:
            errors.add(
                loc,
                f"run {r.run.name!r} belongs to another equipment ({r.equipment.name!r}) than the first run",
            )
            continue
        if runs and r.recording.fs_hz != runs[0].recording.fs_hz:
            errors.add(
                loc,
                f"run {r.run.name!r} was sampled at {r.recording.fs_hz:g} Hz, the first run at {runs[0].recording.fs_hz:g} Hz",
            )
            continue
        if r.run.speed_rad_s is None or r.run.speed_rad_s == 0.0:
            errors.add(loc, f"run {r.run.name!r} has no speed in its condition (speed_rpm): the fit needs it")
            continue
        runs.append(r)
    if not runs:
        errors.raise_if_any()
        raise field_problem(["run_ids"], "no usable run")
    first = runs[0].recording
    if p.components is None:
        comps = _default_components(first.channels, first.units)
        comps = (
            tuple(c for c in comps if first.quantity_of(c) not in ("speed", "tach_pulse", "angle")) or comps
        )
    else:
        comps = check_channels(errors, first, p.components, ["components"])
    for i, r in enumerate(runs[1:], start=1):
        missing = [c for c in comps if c not in r.recording.channels]
        if missing:
            errors.add(["run_ids", i], f"run {r.run.name!r} has no channel(s) {', '.join(missing)}")
    if p.min_runs > len(runs):
        errors.add(["min_runs"], f"min_runs={p.min_runs} exceeds the {len(runs)} runs given")
    shortest = min(r.recording.n_samples for r in runs)
    eq = runs[0].equipment
    plan = plan_or_error(
        errors,
        lambda: make_plan(p, eq.kind, eq.method, first.fs_hz, shortest, max_memory_bytes=max_memory_bytes),
    )
    errors.raise_if_any()
    comp_units = tuple(first.unit_of(c) if c in first.channels else "" for c in comps)
    return WaterfallSource(
        eq.id,
        eq.project_id,
        eq.organisation_id,
        eq.name,
        comps,
        comp_units,
        len(runs),
        first.fs_hz,
        runs=runs,
        plan=plan,
    )


def prepare_wheel_fit(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    p = cast(WheelFitParams, params)
    src = _waterfall_source(session, access, p, settings.job_max_memory_bytes)
    scope = JobScope(
        project_id=src.project_id, equipment_id=src.equipment_id, organisation_id=src.organisation_id
    )
    if src.analysis is not None:
        return scope, (InputRef("analysis", src.analysis.id, src.analysis.result_sha256),)
    assert src.runs is not None
    refs: dict[uuid.UUID, InputRef] = {}
    for r in src.runs:
        refs.setdefault(r.recording.id, InputRef("recording", r.recording.id, r.recording.sha256))
    return scope, tuple(refs.values())


# --- wheel_fit: run ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Waterfall:
    speed_rad_s: FloatArray
    freq_hz: FloatArray
    psd: FloatArray  # (component, speed, freq)
    df_hz: float
    components: tuple[str, ...]
    units: tuple[str, ...]
    source: dict[str, Any]


def _read_waterfall(ctx: JobContext, src: WaterfallSource) -> Waterfall:
    analysis = src.analysis
    assert analysis is not None
    expected = {i.id: i.sha256 for i in ctx.inputs if i.kind == "analysis"}
    if expected.get(analysis.id) != analysis.result_sha256:
        raise JobFailed(
            f"analysis {analysis.id} is not the one this job was requested for; start the fit again"
        )
    ctx.progress(0.02, "reading the waterfall")
    data = read_hdf5(ctx.blobs.path_for(analysis.result_sha256))
    index = [data.channel_index(c) for c in src.components]
    psd = np.asarray(data.table("waterfall").array("psd").data, dtype=np.float64)[index]
    freq = np.asarray(data.axes["freq_hz"].values, dtype=np.float64)
    speed = np.asarray(data.axes["speed_rad_s"].values, dtype=np.float64)
    grid = analysis.summary.get("grid", {})
    df = float(grid.get("df_hz") or (freq[1] - freq[0]))
    return Waterfall(
        speed,
        freq,
        psd,
        df,
        src.components,
        tuple(data.channel_units[i] for i in index),
        {
            "kind": "analysis",
            "analysis_id": str(analysis.id),
            "grid": grid,
            "method": analysis.summary.get("method"),
        },
    )


def _compute_waterfall(ctx: JobContext, src: WaterfallSource) -> Waterfall:
    runs, plan = src.runs, src.plan
    assert runs is not None and plan is not None and plan.spec is not None
    check_inputs(ctx, [r.recording for r in runs])
    fs = src.fs_hz
    speeds = [abs(float(r.run.speed_rad_s)) for r in runs]  # type: ignore[arg-type]
    order = [int(i) for i in np.argsort(np.asarray(speeds), kind="stable")]
    loaders = [partial(load, ctx.blobs, r.recording, src.components, fs, plan.pre) for r in runs]

    def before_each(i: int, position: int) -> None:
        ctx.progress(
            0.02 + 0.6 * position / len(runs),
            f"waterfall: run {position + 1} of {len(runs)}: {runs[i].run.name}",
        )

    spec = plan.spec
    with Prefetcher(loaders, order, before_each) as prefetch:
        pairs = [
            (speeds[i], prefetch.lazy(i, (len(src.components), r.recording.n_samples)))
            for i, r in enumerate(runs)
        ]
        wf = science(
            "waterfall",
            lambda: sci_timefreq.waterfall_from_runs(
                pairs,
                fs,
                speed_unit="rad/s",
                average=spec.average,
                **spec.kwargs(),  # type: ignore[arg-type]
            ),
        )
    return Waterfall(
        np.asarray(wf.speed_rad_s, dtype=np.float64),
        np.asarray(wf.freq_hz, dtype=np.float64),
        np.asarray(wf.psd, dtype=np.float64),
        float(wf.df_hz),
        src.components,
        src.units,
        {
            "kind": "runs",
            "run_ids": [str(runs[int(i)].run.id) for i in wf.source_index],
            **plan.as_dict(fs),
        },
    )


def _harmonic_label(h: float) -> str:
    nearest = round(h)
    return f"{nearest}N" if nearest >= 1 and abs(h - nearest) < 0.01 else f"{h:.4g}N"


def _rpm(values: Any) -> list[float]:
    return [float(v) * RPM_PER_RAD_S for v in np.asarray(values, dtype=np.float64).ravel()]


def _excluded(freq_line_hz: FloatArray, modes: Sequence[float], tolerance: float) -> NDArray[np.bool_]:
    out = np.zeros(freq_line_hz.shape, dtype=np.bool_)
    for f_mode in modes:
        out |= np.abs(freq_line_hz - f_mode) <= tolerance * f_mode
    return out


def _one_n_amplification(fit: sci_wheel.HarmonicFitResult, speed_rad_s: FloatArray) -> FloatArray | None:
    """Π|G| of the component's fitted structural modes at the 1N line (None: no mode fitted)."""
    if fit.mode_fit is None or not fit.mode_fit.modes:
        return None
    return fit.mode_fit.amplification(speed_rad_s / TWO_PI, speed_rad_s)


def _imbalance(
    wf: Waterfall,
    p: WheelFitParams,
    names: Sequence[str],
    *,
    torque: bool,
    gains: dict[str, FloatArray | None] | None = None,
) -> tuple[dict[str, Any] | None, dict[str, tuple[FloatArray, NDArray[np.bool_]]]]:
    """U_s or U_d from the 1N lines of the listed components (those in the waterfall), by least squares
    through the origin against Ω² over every (component, usable speed) pair. Where the component's fit
    found structural modes the 1N amplitudes are divided by their amplification Π|G| at Ω/2π first."""
    present = [c for c in names if c in wf.components]
    per: dict[str, tuple[FloatArray, NDArray[np.bool_]]] = {}
    if not present:
        return None, per
    f1 = wf.speed_rad_s / TWO_PI
    excluded = _excluded(f1, p.mode_freq_hz, p.mode_tolerance)
    speeds_all: list[FloatArray] = []
    amps_all: list[FloatArray] = []
    per_component: dict[str, Any] = {}
    for name in present:
        row = wf.components.index(name)
        power = sci_wheel.line_band_power(
            wf.freq_hz,
            wf.psd[row],
            f1,
            df_hz=wf.df_hz,
            half_width_bins=p.line_half_width_bins,
            floor_half_width_bins=p.floor_half_width_bins if p.noise_floor_correction else None,
        )
        amplitude = np.sqrt(2.0 * power)
        gain = (gains or {}).get(name)
        if gain is not None:
            amplitude = amplitude / gain
        usable = (~excluded if p.mode_model != "fit" else np.ones_like(excluded)) & np.isfinite(amplitude)
        per[name] = (amplitude, usable)
        if np.count_nonzero(usable) < 1:
            continue
        single = (
            sci_wheel.imbalance_from_1n_lines(wf.speed_rad_s[usable], torque_amplitude_n_m=amplitude[usable])
            if torque
            else sci_wheel.imbalance_from_1n_lines(
                wf.speed_rad_s[usable], force_amplitude_n=amplitude[usable]
            )
        )
        value = single.dynamic_kg_m2 if torque else single.static_kg_m
        per_component[name] = {
            ("kg_m2" if torque else "kg_m"): value,
            ("g_cm2" if torque else "g_cm"): single.dynamic_g_cm2 if torque else single.static_g_cm,
        }
        speeds_all.append(wf.speed_rad_s[usable])
        amps_all.append(amplitude[usable])
    if not speeds_all:
        return None, per
    speeds = np.concatenate(speeds_all)
    amps = np.concatenate(amps_all)
    if torque:
        fit = science(
            "dynamic imbalance", lambda: sci_wheel.imbalance_from_1n_lines(speeds, torque_amplitude_n_m=amps)
        )
        out = {
            "kg_m2": fit.dynamic_kg_m2,
            "g_cm2": fit.dynamic_g_cm2,
            "standard_error_kg_m2": fit.dynamic_standard_error_kg_m2,
        }
    else:
        fit = science(
            "static imbalance", lambda: sci_wheel.imbalance_from_1n_lines(speeds, force_amplitude_n=amps)
        )
        out = {
            "kg_m": fit.static_kg_m,
            "g_cm": fit.static_g_cm,
            "standard_error_kg_m": fit.static_standard_error_kg_m,
        }
    out.update(
        {
            "components": present,
            "per_component": per_component,
            "n_points": int(speeds.size),
            "excluded_speeds_rpm": _rpm(wf.speed_rad_s[excluded]),
            "amplitude_kind": "0-p, from the band power of the 1N line (noise floor subtracted)"
            if p.noise_floor_correction
            else "0-p, from the band power of the 1N line",
            "equation": "U_d = Σ T_k Ω_k² / Σ Ω_k⁴ (T = U_d Ω², eq. 10.1.2-8)"
            if torque
            else "U_s = Σ F_k Ω_k² / Σ Ω_k⁴ (F = U_s Ω², eq. 10.1.2-6)",
        }
    )
    return out, per


def run_wheel_fit(ctx: JobContext) -> JobOutcome:
    p = WheelFitParams.model_validate(ctx.params)
    with ctx.database.session() as session:
        src: WaterfallSource = in_job(
            lambda: _waterfall_source(session, None, p, ctx.settings.job_max_memory_bytes)
        )
    wf = _read_waterfall(ctx, src) if src.analysis is not None else _compute_waterfall(ctx, src)
    result, resolved, summary = wheel_fit_result(
        wf, p, equipment_id=src.equipment_id, equipment_name=src.equipment_name, progress=ctx.progress
    )
    result = replace(result, metadata=_metadata(ctx, "wheel_fit", resolved))
    return finish(ctx, "wheel_fit", result, resolved, summary)


def wheel_fit_result(
    wf: Waterfall,
    p: WheelFitParams,
    *,
    equipment_id: uuid.UUID,
    equipment_name: str,
    progress: Callable[[float, str], None],
) -> tuple[ResultData, dict[str, Any], dict[str, Any]]:
    """The fit of every component and the imbalance, as (result arrays, resolved parameters, summary)."""
    if wf.speed_rad_s.size < 2:
        raise JobFailed(f"the waterfall has {wf.speed_rad_s.size} speed(s); the fit needs at least 2")
    if np.any(wf.speed_rad_s <= 0.0):
        raise JobFailed(
            "the waterfall has a row at zero speed; remove that run (a fit through the origin needs Ω > 0)"
        )
    fits: list[sci_wheel.HarmonicFitResult] = []
    for k, (name, unit) in enumerate(zip(wf.components, wf.units, strict=True)):
        progress(0.65 + 0.25 * k / len(wf.components), f"harmonic fit of {name}")
        fit = science(
            f"harmonic fit of {name}",
            partial(
                sci_wheel.fit_harmonic_model,
                wf.speed_rad_s,
                wf.freq_hz,
                wf.psd[k],
                df_hz=wf.df_hz,
                component=name,
                unit=unit or "1",
                mode_freq_hz=p.mode_freq_hz,
                mode_tolerance=p.mode_tolerance,
                detection_snr=p.detection_snr,
                line_half_width_bins=p.line_half_width_bins,
                floor_half_width_bins=p.floor_half_width_bins,
                cluster_tolerance=p.cluster_tolerance,
                min_runs=min(p.min_runs, wf.speed_rad_s.size),
                h_min=p.h_min,
                h_max=p.h_max,
                noise_floor_correction=p.noise_floor_correction,
                mode_model=p.mode_model,
                mode_gain=p.mode_gain,
                max_modes=p.max_modes,
                whirl_inertia_ratios=tuple(p.whirl_inertia_ratios),
            ),
        )
        fits.append(fit)
    progress(0.92, "imbalance from the 1N lines")
    gains = {fit.component: _one_n_amplification(fit, wf.speed_rad_s) for fit in fits}
    static, static_lines = _imbalance(wf, p, p.static_imbalance_components, torque=False, gains=gains)
    dynamic, dynamic_lines = _imbalance(wf, p, p.dynamic_imbalance_components, torque=True, gains=gains)
    speed_lo, speed_hi = float(np.min(wf.speed_rad_s)), float(np.max(wf.speed_rad_s))

    components_summary: list[dict[str, Any]] = []
    rows: dict[str, list[Any]] = {
        k: []
        for k in (
            "component",
            "label",
            "h",
            "h_standard_error",
            "coefficient",
            "coefficient_standard_error",
            "coefficient_unit",
            "coefficient_hz",
            "coefficient_hz_unit",
            "relative_residual",
            "flagged",
            "n_detected",
            "n_fit",
            "n_excluded",
        )
    }
    points: dict[str, list[Any]] = {k: [] for k in ("component", "h", "speed_rad_s", "amplitude", "unit")}
    for fit, unit in zip(fits, wf.units, strict=True):
        table = fit.table
        unit_rad = table.coefficient_unit
        unit_hz = sci_wheel.coefficient_unit(table.unit, "Hz")
        labels = tuple(_harmonic_label(h.h) for h in fit.harmonics)
        model = HarmonicModel(
            axis=fit.component,
            unit=table.unit,
            h=tuple(float(v) for v in table.h),
            coefficient=tuple(float(v) for v in table.coefficient),
            speed_unit="rad/s",
            labels=labels,
            speed_min_rad_s=speed_lo,
            speed_max_rad_s=speed_hi,
        )
        harmonics = []
        for h, label in zip(fit.harmonics, labels, strict=True):
            c_hz = h.coefficient * TWO_PI**2
            harmonics.append(
                {
                    "label": label,
                    "h": h.h,
                    "h_standard_error": h.h_standard_error,
                    "coefficient": {"value": h.coefficient, "unit": unit_rad},
                    "coefficient_standard_error": {"value": h.coefficient_standard_error, "unit": unit_rad},
                    "coefficient_per_hz2": {"value": c_hz, "unit": unit_hz},
                    "relative_residual": h.relative_residual,
                    "detected_speeds_rpm": _rpm(h.detected_speed_rad_s),
                    "fit_speeds_rpm": _rpm(h.fit_speed_rad_s),
                    "excluded_speeds_rpm": _rpm(h.excluded_speed_rad_s),
                    "flagged": h.flagged,
                    "flag_reason": h.flag_reason,
                    "speed_exponent": h.speed_exponent,
                }
            )
            for key, value in (
                ("component", fit.component),
                ("label", label),
                ("h", h.h),
                ("h_standard_error", h.h_standard_error),
                ("coefficient", h.coefficient),
                ("coefficient_standard_error", h.coefficient_standard_error),
                ("coefficient_unit", unit_rad),
                ("coefficient_hz", c_hz),
                ("coefficient_hz_unit", unit_hz),
                ("relative_residual", h.relative_residual),
                ("flagged", bool(h.flagged)),
                ("n_detected", int(h.detected_speed_rad_s.size)),
                ("n_fit", int(h.fit_speed_rad_s.size)),
                ("n_excluded", int(h.excluded_speed_rad_s.size)),
            ):
                rows[key].append(value)
            for s, a in zip(h.fit_speed_rad_s, h.fit_amplitude, strict=True):
                points["component"].append(fit.component)
                points["h"].append(h.h)
                points["speed_rad_s"].append(float(s))
                points["amplitude"].append(float(a))
                points["unit"].append(unit)
        components_summary.append(
            {
                "name": fit.component,
                "unit": table.unit,
                "coefficient_unit": unit_rad,
                "coefficient_unit_hz": unit_hz,
                "n_harmonics": len(harmonics),
                "harmonics": harmonics,
                "mode_model": fit.mode_model,
                "modes": [asdict(m) for m in fit.modes],  # FittedMode: values and uncertainties
                "relative_residual": None if fit.mode_fit is None else fit.mode_fit.relative_residual,
                "n_flagged": sum(1 for h in fit.harmonics if h.flagged),
                "representation": model.to_dict(),
            }
        )

    n_h = len(rows["h"])
    axes = {
        "speed_rad_s": Axis("speed_rad_s", wf.speed_rad_s, "rad/s", "speed of each waterfall row"),
        "harmonic": Axis("harmonic", np.arange(n_h, dtype=np.int64), "", "row of the harmonic table"),
        "fit_point": Axis(
            "fit_point", np.arange(len(points["h"]), dtype=np.int64), "", "(harmonic, speed) used"
        ),
    }

    def strings(values: list[Any]) -> NDArray[Any]:
        return np.array([str(v) for v in values], dtype=object).astype(str)

    def floats(values: list[Any]) -> FloatArray:
        return np.asarray(values, dtype=np.float64)

    harmonics_table = Table(
        "harmonics",
        (
            Array("component", strings(rows["component"]), ("harmonic",), "", "component of the table"),
            Array("label", strings(rows["label"]), ("harmonic",), "", "harmonic label"),
            Array("h", floats(rows["h"]), ("harmonic",), "1", "harmonic number h_i (f = h_i·Ω/2π)"),
            Array(
                "h_standard_error",
                floats(rows["h_standard_error"]),
                ("harmonic",),
                "1",
                "standard error of h_i",
            ),
            Array(
                "coefficient",
                floats(rows["coefficient"]),
                ("harmonic",),
                "",
                "C_i for Ω in rad/s [coefficient_unit]",
            ),
            Array(
                "coefficient_standard_error",
                floats(rows["coefficient_standard_error"]),
                ("harmonic",),
                "",
                "standard error of C_i [coefficient_unit]",
            ),
            Array("coefficient_unit", strings(rows["coefficient_unit"]), ("harmonic",), "", "kg m or kg m^2"),
            Array(
                "coefficient_hz",
                floats(rows["coefficient_hz"]),
                ("harmonic",),
                "",
                "C_i for the speed in Hz = (2π)²·C_i [coefficient_hz_unit]",
            ),
            Array(
                "coefficient_hz_unit",
                strings(rows["coefficient_hz_unit"]),
                ("harmonic",),
                "",
                "N/Hz^2 or N m/Hz^2",
            ),
            Array(
                "relative_residual",
                floats(rows["relative_residual"]),
                ("harmonic",),
                "1",
                "rms residual / rms amplitude",
            ),
            Array(
                "flagged",
                np.asarray(rows["flagged"], dtype=np.bool_),
                ("harmonic",),
                "",
                "amplitude does not follow C·Ω²·Π|G| (residual or speed exponent, wheel_modes)",
            ),
            Array(
                "n_detected",
                np.asarray(rows["n_detected"], dtype=np.int64),
                ("harmonic",),
                "",
                "runs where the ridge was detected",
            ),
            Array(
                "n_fit",
                np.asarray(rows["n_fit"], dtype=np.int64),
                ("harmonic",),
                "",
                "runs in the amplitude fit",
            ),
            Array(
                "n_excluded",
                np.asarray(rows["n_excluded"], dtype=np.int64),
                ("harmonic",),
                "",
                "runs excluded at mode crossings",
            ),
        ),
    )
    points_table = Table(
        "fit_points",
        (
            Array("component", strings(points["component"]), ("fit_point",), "", "component"),
            Array("h", floats(points["h"]), ("fit_point",), "1", "harmonic number"),
            Array("speed_rad_s", floats(points["speed_rad_s"]), ("fit_point",), "rad/s", "speed"),
            Array(
                "amplitude",
                floats(points["amplitude"]),
                ("fit_point",),
                "",
                "0-p line amplitude from band power [unit]",
            ),
            Array("unit", strings(points["unit"]), ("fit_point",), "", "unit of the amplitude"),
        ),
    )
    one_n = np.full((len(wf.components), wf.speed_rad_s.size), np.nan)
    one_n_used = np.zeros((len(wf.components), wf.speed_rad_s.size), dtype=np.bool_)
    for name, (amplitude, usable) in {**static_lines, **dynamic_lines}.items():
        i = wf.components.index(name)
        one_n[i], one_n_used[i] = amplitude, usable
    imbalance_table = Table(
        "imbalance_lines",
        (
            Array(
                "amplitude_1n",
                one_n,
                ("channel", "speed_rad_s"),
                wf.units,
                "0-p 1N line amplitude (NaN: not used)",
            ),
            Array("used", one_n_used, ("channel", "speed_rad_s"), "", "speed used in the imbalance fit"),
        ),
    )
    resolved = {
        "components": list(wf.components),
        "units": list(wf.units),
        "df_hz": wf.df_hz,
        "speeds_rpm": _rpm(wf.speed_rad_s),
        "source": wf.source,
        "equipment_id": str(equipment_id),
    }
    result = ResultData(
        "wheel_fit",
        wf.components,
        wf.units,
        axes,
        {"harmonics": harmonics_table, "fit_points": points_table, "imbalance_lines": imbalance_table},
        {"dynamics_kind": "wheel_fit", "resolved": jsonable(resolved)},
    )
    summary = {
        "kind": "wheel_fit",
        "equipment": {"id": str(equipment_id), "name": equipment_name},
        "source": wf.source,
        "n_speeds": int(wf.speed_rad_s.size),
        "speeds_rpm": _rpm(wf.speed_rad_s),
        "speed_range_rpm": [speed_lo * RPM_PER_RAD_S, speed_hi * RPM_PER_RAD_S],
        "df_hz": wf.df_hz,
        "model": "m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i), Ω in rad/s (App. V); phases unknown (from PSDs); "
        "measured amplitudes fitted as C_i·Ω²·Π|G_m(h_iΩ)| with the structural modes of each component",
        "mode_model": p.mode_model,
        "components": components_summary,
        "imbalance": {"static": static, "dynamic": dynamic},
    }
    return result, resolved, summary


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
        from dmhub.equipment.dependencies import visible_equipment

        equipment = (
            visible_equipment(session, p.equipment_id, access)
            if access is not None
            else session.get(Equipment, p.equipment_id)
        )
        if equipment is None:
            raise field_problem(["equipment_id"], f"there is no equipment {p.equipment_id} in this project")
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


def prepare_gyro_validity(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    p = cast(GyroValidityParams, params)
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


# --- dynamics_evaluate ------------------------------------------------------------------------------------

SPEED_KINDS = ("harmonic_model", "wheel_analytical_model", "speed_spectrum")


@dataclass
class EvaluatePlan:
    """What a ``dynamics_evaluate`` job evaluates: the representations (one per axis), the phase seed of
    each, the speed, and where they come from."""

    reps: list[Any]
    seeds: list[int | None]
    speed_rad_s: float | None
    scope: JobScope | None
    inputs: tuple[InputRef, ...]
    source: dict[str, Any]
    version_id: uuid.UUID | None = None


def _evaluate_loc(p: DynamicsEvaluateParams, message: str, output: str) -> list[str | int]:
    """The params field a science message is about."""
    match = service._LEADING_NAME.match(message)
    name = match.group(1) if match else None
    if p.representation is not None and name is not None and name in p.representation:
        return ["representation", name]
    aliases = {
        "speed_rad_s": "speed_rpm",
        "freq_hz": "f_min_hz",
        "quantity": "spectrum_quantity" if output == "spectrum" else "line_quantity",
    }
    if name in (
        "speed_rad_s",
        "freq_hz",
        "quantity",
        "fs_hz",
        "duration_s",
        "phase_seed",
        "f_max_hz",
        "delta_f_hz",
    ):
        return [aliases.get(name, name)]
    for hint, field in (
        ("give speed_rad_s", "speed_rpm"),
        ("speed", "speed_rpm"),
        ("has no psd", "spectrum_quantity"),
        ("Nyquist", "fs_hz"),
        ("phase_seed", "phase_seed"),
        ("phases", "phase_seed"),
        ("f_max_hz", "f_max_hz"),
    ):
        if hint in message:
            return [field]
    return ["model_version_id" if p.model_version_id is not None else "representation"]


def _evaluate_plan(
    session: Session, access: ProjectAccess | None, p: DynamicsEvaluateParams, *, dry_run: bool
) -> EvaluatePlan:
    """Resolve and check the evaluation (422s naming the field); ``dry_run`` also evaluates a few samples,
    bins and the lines of every axis (not for a stepper drive's lines, which need a simulation) so that a
    request the science would refuse never becomes a job."""
    from dmhub.disturbance_models.dependencies import visible_version
    from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion

    version_id = None
    if p.representation is not None:
        rep = service.rebuild(p.representation, ["body", "params", "representation"])
        reps = [rep]
        seeds = [p.phase_seed]
        inputs: tuple[InputRef, ...] = ()
        source: dict[str, Any] = {"kind": "representation", "representation_kind": rep.kind}
        if p.equipment_id is not None:
            from dmhub.equipment.dependencies import visible_equipment

            equipment = (
                visible_equipment(session, p.equipment_id, access)
                if access is not None
                else session.get(Equipment, p.equipment_id)
            )
            if equipment is None:
                raise field_problem(
                    ["equipment_id"], f"there is no equipment {p.equipment_id} in this project"
                )
            scope = JobScope(equipment.project_id, equipment.id, equipment.organisation_id)
            source["equipment_id"] = str(equipment.id)
        elif access is not None:  # the project's, and the asking supplier's organisation's
            scope = JobScope(access.project.id, None, access.organisation_scope)
        else:  # in the job: the scope was fixed when it was requested
            scope = None
    else:
        assert p.model_version_id is not None
        if access is not None:
            found = visible_version(session, p.model_version_id, access)
        else:
            version_row = session.get(ModelVersion, p.model_version_id)
            model_row = None if version_row is None else session.get(DisturbanceModel, version_row.model_id)
            found = None if version_row is None or model_row is None else (version_row, model_row)
        if found is None:
            raise field_problem(
                ["model_version_id"],
                f"there is no disturbance-model version {p.model_version_id} in this project",
            )
        version, model = found
        version_id = version.id
        stored_reps = [representation_from_dict(d) for d in version.representations]
        have = {r.axis: r for r in stored_reps}
        if p.axes is not None:
            errors = FieldErrors()
            for i, axis in enumerate(p.axes):
                if axis not in have:
                    errors.add(
                        ["axes", i], f"unknown axis {axis!r}; version {version.number} has {', '.join(have)}"
                    )
                elif p.axes.index(axis) != i:
                    errors.add(["axes", i], f"axis {axis!r} is given twice")
            errors.raise_if_any()
            reps = [have[a] for a in p.axes]
        else:
            reps = stored_reps
        seeds = [None if p.phase_seed is None else p.phase_seed + k for k in range(len(reps))]
        inputs = (InputRef("model_version", version.id, version.content_sha256),)
        scope = JobScope(model.project_id, model.equipment_id, model.organisation_id)
        source = {
            "kind": "model_version",
            "model_id": str(model.id),
            "model_name": model.name,
            "model_version_id": str(version.id),
            "version_number": version.number,
            "content_sha256": version.content_sha256,
        }
    speed = None
    if p.speed_rpm is not None:
        if not math.isfinite(p.speed_rpm):
            raise field_problem(["speed_rpm"], "speed_rpm must be finite")
        speed = service.rpm_to_rad_s(abs(p.speed_rpm))
    elif any(r.kind in SPEED_KINDS for r in reps):
        needing = [r.axis for r in reps if r.kind in SPEED_KINDS]
        raise field_problem(
            ["speed_rpm"], f"axis {', '.join(needing)} depends on the wheel speed: give speed_rpm [rpm]"
        )
    errors = FieldErrors()
    if "time_series" in p.outputs:
        assert p.fs_hz is not None and p.duration_s is not None
        n = round(p.fs_hz * p.duration_s)
        if n < 1:
            errors.add(
                ["duration_s"], f"duration_s={p.duration_s:g} is shorter than one sample at fs_hz={p.fs_hz:g}"
            )
        total = n * len(reps)
        if total > schemas.JOB_SERIES_SAMPLES:
            errors.add(
                ["duration_s"],
                f"{n} samples × {len(reps)} axes is {total}; a {EVALUATE_KIND} job computes at most "
                f"{schemas.JOB_SERIES_SAMPLES} samples (all axes together): shorten the record or split it",
            )
        steppers = [r.axis for r in reps if r.kind == "stepper_drive"]
        if steppers and n > schemas.JOB_STEPPER_SAMPLES:
            errors.add(
                ["duration_s"],
                f"{n} samples of a stepper drive ({', '.join(steppers)}): it is integrated sample by sample, "
                f"at most {schemas.JOB_STEPPER_SAMPLES} samples per job",
            )
    if "spectrum" in p.outputs and p.n_bins * len(reps) > schemas.JOB_SPECTRUM_BINS:
        errors.add(
            ["n_bins"],
            f"{p.n_bins} bins × {len(reps)} axes is more than the {schemas.JOB_SPECTRUM_BINS} bins of a job",
        )
    errors.raise_if_any()
    if dry_run:
        for rep, seed in zip(reps, seeds, strict=True):
            prefix = "" if p.representation is not None else f"axis {rep.axis} ({rep.kind}): "
            for output in p.outputs:
                try:
                    _evaluate_one(rep, output, p, seed, speed, probe=True)
                except ValueError as exc:
                    raise field_problem(_evaluate_loc(p, str(exc), output), f"{prefix}{exc}") from None
    return EvaluatePlan(reps, seeds, speed, scope, inputs, source, version_id)


def _spectrum_grid(p: DynamicsEvaluateParams, n_bins: int) -> FloatArray:
    assert p.delta_f_hz is not None
    return np.asarray(p.f_min_hz + p.delta_f_hz * np.arange(n_bins), dtype=np.float64)


def _evaluate_one(
    rep: Any, output: str, p: DynamicsEvaluateParams, seed: int | None, speed: float | None, *, probe: bool
) -> Any:
    """One output of one representation, with the science's own methods (as the instant evaluation);
    ``probe`` evaluates a few samples / bins only (the checks, not the work)."""
    if output == "time_series":
        assert p.fs_hz is not None and p.duration_s is not None
        duration = min(p.duration_s, 4.0 / p.fs_hz) if probe else p.duration_s
        return rep.to_time_series(fs_hz=p.fs_hz, duration_s=duration, phase_seed=seed, speed_rad_s=speed)
    if output == "spectrum":
        if probe and rep.kind == "stepper_drive":
            if p.spectrum_quantity == "psd":
                raise ValueError(f"a {rep.kind} predicts lines (δ functions in frequency): it has no psd")
            return None
        grid = _spectrum_grid(p, min(p.n_bins, 2) if probe else p.n_bins)
        return rep.to_spectrum(
            quantity=p.spectrum_quantity, freq_hz=grid, delta_f_hz=p.delta_f_hz, speed_rad_s=speed
        )
    if probe and rep.kind == "stepper_drive":
        if p.f_max_hz is None:
            raise ValueError(
                "f_max_hz is required: a pulse train has lines at every multiple of the pulse rate"
            )
        return None
    return rep.to_lines(quantity=p.line_quantity, speed_rad_s=speed, f_max_hz=p.f_max_hz)


def prepare_dynamics_evaluate(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    p = cast(DynamicsEvaluateParams, params)
    plan = _evaluate_plan(session, access, p, dry_run=True)
    assert plan.scope is not None
    return plan.scope, plan.inputs


def interruptible(ctx: JobContext, fn: Callable[[], Any], *, poll_s: float = 0.2) -> Any:
    """``fn()`` in a helper thread while this thread checks for a cancel request every ``poll_s``: a cancel
    ends the job at once (:class:`JobCancelled` propagates, nothing is stored) although the science call,
    which cannot be interrupted, finishes in the background and its result is dropped. The lease is kept
    by the runner's heartbeat thread meanwhile."""
    box: dict[str, Any] = {}
    done = threading.Event()

    def work() -> None:
        try:
            box["value"] = fn()
        except BaseException as exc:  # re-raised in the job's thread
            box["error"] = exc
        finally:
            done.set()

    worker = threading.Thread(target=work, name=f"dmhub-evaluate-{ctx.job_id}", daemon=True)
    worker.start()
    while not done.wait(poll_s):
        ctx.check_cancelled()
    if "error" in box:
        raise box["error"]
    return box["value"]


def _finite_or_none(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def run_dynamics_evaluate(ctx: JobContext) -> JobOutcome:
    p = DynamicsEvaluateParams.model_validate(ctx.params)
    ctx.progress(0.01, "resolving the representations")
    with ctx.database.session() as session:
        plan = in_job(lambda: _evaluate_plan(session, None, p, dry_run=False))
    if plan.version_id is not None:
        expected = {i.id: i.sha256 for i in ctx.inputs if i.kind == "model_version"}
        if expected.get(plan.version_id) != plan.source["content_sha256"]:
            raise JobFailed(
                f"model version {plan.version_id} is not the one this job was requested for; start again"
            )
    reps = plan.reps
    names = tuple(str(r.axis) for r in reps)
    units = tuple(str(r.unit) for r in reps)
    steps = len(reps) * len(p.outputs)
    step = 0
    computed: dict[str, list[Any]] = {output: [] for output in p.outputs}
    for output in p.outputs:
        for rep, seed in zip(reps, plan.seeds, strict=True):
            what = {
                "time_series": f"time series of {round((p.fs_hz or 0) * (p.duration_s or 0))} samples",
                "spectrum": f"spectrum of {p.n_bins} bins",
                "lines": "lines",
            }[output]
            ctx.progress(0.02 + 0.9 * step / steps, f"axis {rep.axis} ({rep.kind}): {what}")

            def work(rep: Any = rep, seed: int | None = seed, output: str = output) -> Any:
                return _evaluate_one(rep, output, p, seed, plan.speed_rad_s, probe=False)

            label = f"axis {rep.axis} ({rep.kind}), {output}"
            computed[output].append(science(label, partial(interruptible, ctx, work)))
            step += 1
    ctx.progress(0.93, "assembling the result")
    axes: dict[str, Axis] = {}
    tables: dict[str, Table] = {}
    per_axis: list[dict[str, Any]] = [
        {"axis": n, "kind": r.kind, "unit": u} for n, r, u in zip(names, reps, units, strict=True)
    ]
    resolved: dict[str, Any] = {
        "source": plan.source,
        "axes": list(names),
        "units": list(units),
        "kinds": [r.kind for r in reps],
        "outputs": list(p.outputs),
        "speed_rad_s": plan.speed_rad_s,
        "speed_rpm": p.speed_rpm,
    }
    if "time_series" in computed:
        series = computed["time_series"]
        fs = float(series[0].fs_hz)
        n = int(series[0].data.size)
        values = np.empty((len(series), n), dtype=np.float64)
        for i, ts in enumerate(series):
            values[i] = ts.data
        t0 = {float(ts.t0_s) for ts in series}
        common_t0 = t0.pop() if len(t0) == 1 else 0.0
        axes["time_s"] = Axis(
            "time_s",
            common_t0 + np.arange(n, dtype=np.float64) / fs,
            "s",
            "sample times" if not t0 else "time from each axis' first sample (t0_s of each in the summary)",
        )
        tables["time_series"] = Table(
            "time_series",
            (Array("value", values, ("channel", "time_s"), units, "the evaluated time series"),),
        )
        for entry, ts, row in zip(per_axis, series, values, strict=True):
            entry["time_series"] = {
                "fs_hz": ts.fs_hz,
                "t0_s": ts.t0_s,
                "n_samples": int(row.size),
                "duration_s": row.size / ts.fs_hz,
                "phase_source": ts.phase_source,
                "phase_seed": ts.phase_seed,
                "mean": {"value": float(np.mean(row)), "unit": ts.unit},
                "rms": {"value": float(np.sqrt(np.mean(row * row))), "unit": ts.unit},
                "min": {"value": float(np.min(row)), "unit": ts.unit},
                "max": {"value": float(np.max(row)), "unit": ts.unit},
                "max_abs": {"value": float(np.max(np.abs(row))), "unit": ts.unit},
                "note": ts.note,
            }
        resolved.update(
            {"fs_hz": fs, "duration_s": p.duration_s, "n_samples": n, "phase_seeds": list(plan.seeds)}
        )
    if "spectrum" in computed:
        spectra = computed["spectrum"]
        grid = np.asarray(spectra[0].freq_hz, dtype=np.float64)
        values = np.empty((len(spectra), grid.size), dtype=np.float64)
        for i, sp in enumerate(spectra):
            values[i] = np.asarray(sp.value, dtype=np.float64)
        spectrum_units = tuple(str(sp.quantity.display_unit) for sp in spectra)
        axes["freq_hz"] = Axis("freq_hz", grid, "Hz", "bin centres f_min + k·Δf")
        tables["spectrum"] = Table(
            "spectrum",
            (
                Array(
                    "value",
                    values,
                    ("channel", "freq_hz"),
                    spectrum_units,
                    f"{p.spectrum_quantity} per bin (NaN: not defined)",
                ),
            ),
        )
        for entry, row, unit in zip(per_axis, values, spectrum_units, strict=True):
            finite = np.isfinite(row)
            top = int(np.argmax(np.where(finite, row, -np.inf))) if finite.any() else None
            entry["spectrum"] = {
                "quantity": p.spectrum_quantity,
                "unit": unit,
                "n_bins": int(row.size),
                "delta_f_hz": p.delta_f_hz,
                "max": None if top is None else {"value": float(row[top]), "unit": unit},
                "freq_of_max_hz": None if top is None else float(grid[top]),
                "n_undefined": int((~finite).sum()),
            }
        resolved.update(
            {
                "spectrum_quantity": p.spectrum_quantity,
                "f_min_hz": p.f_min_hz,
                "delta_f_hz": p.delta_f_hz,
                "n_bins": p.n_bins,
            }
        )
    if "lines" in computed:
        rows: dict[str, list[Any]] = {
            k: [] for k in ("channel", "freq_hz", "amplitude", "phase_rad", "label", "unit")
        }
        for entry, lines in zip(per_axis, computed["lines"], strict=True):
            unit = str(lines.quantity.display_unit)
            phases = lines.phase_rad
            for i, (f, a) in enumerate(zip(lines.freq_hz, lines.amplitude, strict=True)):
                rows["channel"].append(entry["axis"])
                rows["freq_hz"].append(float(f))
                rows["amplitude"].append(float(a))
                rows["phase_rad"].append(math.nan if phases is None else float(phases[i]))
                rows["label"].append(lines.labels[i] if lines.labels else "")
                rows["unit"].append(unit)
            entry["lines"] = {
                "quantity": lines.quantity.kind,
                "unit": unit,
                "n_lines": int(lines.freq_hz.size),
                "dc_value": lines.dc_value,
            }
        n_lines = len(rows["freq_hz"])
        axes["line"] = Axis("line", np.arange(n_lines, dtype=np.int64), "", "row of the line table")

        def strings(values: list[Any]) -> NDArray[Any]:
            return np.array([str(v) for v in values], dtype=object).astype(str)

        tables["lines"] = Table(
            "lines",
            (
                Array("channel", strings(rows["channel"]), ("line",), "", "axis of the line"),
                Array(
                    "freq_hz",
                    np.asarray(rows["freq_hz"], dtype=np.float64),
                    ("line",),
                    "Hz",
                    "line frequency",
                ),
                Array(
                    "amplitude",
                    np.asarray(rows["amplitude"], dtype=np.float64),
                    ("line",),
                    "",
                    f"{p.line_quantity} amplitude [unit]",
                ),
                Array(
                    "phase_rad",
                    np.asarray(rows["phase_rad"], dtype=np.float64),
                    ("line",),
                    "rad",
                    "sine phase (NaN: none)",
                ),
                Array("label", strings(rows["label"]), ("line",), "", "line label"),
                Array("unit", strings(rows["unit"]), ("line",), "", "unit of the amplitude"),
            ),
        )
        resolved.update({"line_quantity": p.line_quantity, "f_max_hz": p.f_max_hz})
    result = ResultData(EVALUATE_KIND, names, units, axes, tables, _metadata(ctx, EVALUATE_KIND, resolved))
    summary = {
        "kind": EVALUATE_KIND,
        "source": plan.source,
        "outputs": list(p.outputs),
        "speed_rpm": p.speed_rpm,
        "axes": per_axis,
    }
    return finish(ctx, EVALUATE_KIND, result, resolved, summary)


# --- registration ----------------------------------------------------------------------------------------

KINDS = (
    JobKind(
        "wheel_fit",
        WheelFitParams,
        prepare_wheel_fit,
        run_wheel_fit,
        "harmonic model (h_i, C_i) per component and static / dynamic imbalance from a waterfall",
    ),
    JobKind(
        "gyro_validity",
        GyroValidityParams,
        prepare_gyro_validity,
        run_gyro_validity,
        "E_s of Craig's linear gyro solution over φ₀ × f for each β (TM-568)",
    ),
    JobKind(
        EVALUATE_KIND,
        DynamicsEvaluateParams,
        prepare_dynamics_evaluate,
        run_dynamics_evaluate,
        "a representation or a disturbance-model version evaluated to a long time series, a spectrum "
        "and / or lines",
    ),
)
for _kind in KINDS:
    register(_kind)
