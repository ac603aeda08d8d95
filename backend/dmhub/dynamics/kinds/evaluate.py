"""The ``dynamics_evaluate`` job kind: a representation or model version evaluated at job size."""

from __future__ import annotations

import math
import threading
import uuid
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial
from typing import Any, cast

import numpy as np
import pydantic
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.analyses.defaults import refuse_over_memory
from dmhub.analyses.inputs import FieldErrors, field_problem
from dmhub.analyses.results import Array, Axis, ResultData, Table
from dmhub.core.config import Settings
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobOutcome, JobScope
from dmhub.jobs.results import in_job, science
from dmhub.projects.access import ProjectAccess
from dmhub.science.representations import representation_from_dict

from .. import schemas, service
from ..schemas import DynamicsEvaluateParams
from .common import EVALUATE_KIND, FloatArray, _metadata, equipment_param, finish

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


#: float64 arrays of the record's length alive while one axis's time series is generated (the one-sided
#: spectrum as complex128, its random phases and amplitudes, the inverse FFT's output and work array).
SERIES_WORK_ARRAYS = 6
#: float64 arrays of the bins alive while one axis's spectrum is evaluated (grid, value, mask, work).
SPECTRUM_WORK_ARRAYS = 4


def evaluate_working_bytes(*, n_axes: int, n_samples: int, n_bins: int) -> int:
    """Working memory of a ``dynamics_evaluate`` job [bytes]: every axis's time series and spectrum are
    kept until the result is assembled (twice: the evaluated objects and the result's channel × sample
    table), plus the time axis and the work arrays of the axis being evaluated."""
    series = 8 * n_samples * (2 * n_axes + 1 + SERIES_WORK_ARRAYS)
    spectrum = 8 * n_bins * (2 * n_axes + 1 + SPECTRUM_WORK_ARRAYS)
    return series + spectrum


def _evaluate_plan(
    session: Session,
    access: ProjectAccess | None,
    p: DynamicsEvaluateParams,
    *,
    dry_run: bool,
    max_memory_bytes: int | None = None,
) -> EvaluatePlan:
    """Resolve and check the evaluation (422s naming the field); ``dry_run`` also evaluates a few samples,
    bins and the lines of every axis (not for a stepper drive's lines, which need a simulation) so that a
    request the science would refuse never becomes a job; ``max_memory_bytes`` refuses what needs more
    working memory (:func:`evaluate_working_bytes`)."""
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
            equipment = equipment_param(session, access, p.equipment_id)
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
    if max_memory_bytes is not None:
        n_samples = round((p.fs_hz or 0.0) * (p.duration_s or 0.0)) if "time_series" in p.outputs else 0
        n_bins = p.n_bins if "spectrum" in p.outputs else 0
        refuse_over_memory(
            ["duration_s"] if n_samples else ["n_bins"],
            evaluate_working_bytes(n_axes=len(reps), n_samples=n_samples, n_bins=n_bins),
            f"{len(reps)} axes × ({n_samples} samples + {n_bins} bins)",
            limit=max_memory_bytes,
        )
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
    plan = _evaluate_plan(session, access, p, dry_run=True, max_memory_bytes=settings.job_max_memory_bytes)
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
