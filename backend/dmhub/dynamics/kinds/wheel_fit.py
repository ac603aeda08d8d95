"""The ``wheel_fit`` job kind: the empirical harmonic model and the imbalance from a waterfall."""

from __future__ import annotations

import uuid
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from functools import partial
from typing import Any, cast

import numpy as np
import pydantic
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.analyses.defaults import Plan, make_plan, refuse_over_memory
from dmhub.analyses.dependencies import visible_analysis
from dmhub.analyses.inputs import FieldErrors, Resolved, check_channels, field_problem
from dmhub.analyses.kinds.common import inputs_in_job, plan_or_error
from dmhub.analyses.kinds.waterfall import resolve_speed_runs, runs_waterfall
from dmhub.analyses.models import Analysis
from dmhub.analyses.results import Array, Axis, ResultData, Table, jsonable, read_hdf5
from dmhub.core.config import Settings
from dmhub.equipment.models import Equipment
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobOutcome, JobScope
from dmhub.jobs.results import check_inputs, science
from dmhub.projects.access import ProjectAccess
from dmhub.science.dynamics import wheel as sci_wheel
from dmhub.science.representations import HarmonicModel
from dmhub.science.units import RPM_PER_RAD_S

from ..schemas import WheelFitParams
from .common import FORCE_TORQUE_UNITS, TWO_PI, FloatArray, _metadata, finish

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


#: float64 (speed × frequency) matrices the harmonic fit holds at once (one component at a time: its
#: narrowband amplitudes and the peak search's masks and work arrays); tracemalloc measures 1.1–1.4 of them
#: (tests/dynamics/test_memory_estimates.py).
FIT_MATRICES = 2
#: float64 copies of a run's samples (per component) alive while the waterfall is computed from runs: the
#: run being transformed, the next one prefetched and the preprocessing's output.
RUN_COPIES = 3


def fit_working_bytes(*, n_speeds: int, n_freq: int) -> int:
    """Working memory of the harmonic fit of a waterfall already in memory [bytes]."""
    return FIT_MATRICES * 8 * n_speeds * n_freq


def wheel_fit_working_bytes(
    *, n_read: int, n_components: int, n_speeds: int, n_freq: int, run_samples: int = 0
) -> int:
    """Working memory of a ``wheel_fit`` job [bytes]: the waterfall's PSD and narrowband RMS of the
    ``n_read`` channels it reads or computes (speed × frequency each), the PSD of the ``n_components``
    fitted, the fit (:func:`fit_working_bytes`) and, from runs, :data:`RUN_COPIES` of the longest run's
    samples per component."""
    grid = 8 * n_speeds * n_freq
    return (
        (2 * n_read + n_components) * grid
        + fit_working_bytes(n_speeds=n_speeds, n_freq=n_freq)
        + RUN_COPIES * 8 * n_components * run_samples
    )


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
        nfft = int((analysis.summary.get("grid") or {}).get("nfft") or 0)
        refuse_over_memory(
            where,
            wheel_fit_working_bytes(
                n_read=len(channels), n_components=len(comps), n_speeds=n_speeds, n_freq=nfft // 2 + 1
            ),
            f"a fit of {len(comps)} component(s) over {n_speeds} speeds × {nfft // 2 + 1} frequencies",
            limit=max_memory_bytes,
        )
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
    runs = resolve_speed_runs(session, access, p.run_ids, errors, "the fit needs it", standstill=False)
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
    assert plan is not None and plan.spec is not None
    n_freq = plan.spec.nfft // 2 + 1
    longest = max(r.recording.n_samples for r in runs)
    refuse_over_memory(
        ["run_ids"],
        wheel_fit_working_bytes(
            n_read=len(comps), n_components=len(comps), n_speeds=len(runs), n_freq=n_freq, run_samples=longest
        ),
        f"a waterfall and fit of {len(comps)} component(s) over {len(runs)} runs (up to {longest} samples) × "
        f"{n_freq} frequencies",
        limit=max_memory_bytes,
    )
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
    wf = runs_waterfall(ctx, runs, src.components, plan, progress=(0.02, 0.6), label="waterfall: ")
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
            **plan.as_dict(src.fs_hz),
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
    src: WaterfallSource = inputs_in_job(ctx, _waterfall_source, p)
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
