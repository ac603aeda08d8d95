"""The ``waterfall`` job kind: spectra against speed with order lines, and the harmonic phases."""

from __future__ import annotations

import math
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobOutcome, JobScope
from dmhub.jobs.results import check_inputs, science
from dmhub.projects.access import ProjectAccess
from dmhub.science import lines as sci_lines
from dmhub.science import spectra as sci_spectra
from dmhub.science import timefreq as sci_timefreq
from dmhub.science.units import RPM_PER_RAD_S

from ..defaults import WHEEL_KINDS, Plan, make_plan
from ..inputs import (
    FieldErrors,
    LazySignal,
    Prefetcher,
    RecordingInfo,
    Resolved,
    check_channels,
    load,
    read_channels,
    resolve_run,
    resolve_runs,
    tach_pulse_times,
)
from ..results import Array, Axis, ResultData, Table, quantity
from ..schemas import WaterfallParams
from .common import (
    FloatArray,
    base_metadata,
    finish,
    freq_axis,
    inputs_in_job,
    plan_or_error,
    prepare_from,
    psd_unit,
    read_preprocessed,
    scope_of,
    unique_refs,
)

# --- waterfall ----------------------------------------------------------------------------------------------


@dataclass
class WaterfallInputs:
    runs: list[Resolved]
    channels: tuple[str, ...]
    plan: Plan | None


def resolve_speed_runs(
    session: Session,
    access: ProjectAccess | None,
    run_ids: Sequence[uuid.UUID],
    errors: FieldErrors,
    why_speed: str,
    *,
    standstill: bool = True,
) -> list[Resolved]:
    """The constant-speed runs ``run_ids`` (errors at ``["run_ids", i]``): each once, of the first run's
    equipment and sampling rate, each with a speed in its condition (``why_speed`` says what needs it;
    ``standstill=False``: a non-zero one). Shared by ``waterfall`` and ``wheel_fit``."""
    runs: list[Resolved] = []
    seen: set[uuid.UUID] = set()
    resolved_runs = resolve_runs(session, access, run_ids)
    for i, run_id in enumerate(run_ids):
        loc: list[str | int] = ["run_ids", i]
        if run_id in seen:
            errors.add(loc, f"run {run_id} is given twice")
            continue
        seen.add(run_id)
        r = resolved_runs[run_id]
        if isinstance(r, str):
            errors.add(loc, r)
            continue
        if runs and r.equipment.id != runs[0].equipment.id:
            errors.add(
                loc,
                f"run {r.run.name!r} belongs to another equipment ({r.equipment.name!r}) than the first run ({runs[0].equipment.name!r})",
            )
            continue
        if runs and r.recording.fs_hz != runs[0].recording.fs_hz:
            errors.add(
                loc,
                f"run {r.run.name!r} was sampled at {r.recording.fs_hz:g} Hz, the first run at {runs[0].recording.fs_hz:g} Hz",
            )
            continue
        if r.run.speed_rad_s is None or (not standstill and r.run.speed_rad_s == 0.0):
            errors.add(loc, f"run {r.run.name!r} has no speed in its condition (speed_rpm); {why_speed}")
            continue
        runs.append(r)
    return runs


def _waterfall_inputs(
    session: Session, access: ProjectAccess | None, p: WaterfallParams, max_memory_bytes: int
) -> WaterfallInputs:
    errors = FieldErrors()
    runs: list[Resolved] = []
    if p.run_ids is not None:
        runs = resolve_speed_runs(session, access, p.run_ids, errors, "a waterfall stacks runs by speed")
        for r in runs:
            if p.tach_channel is not None and p.tach_channel not in r.recording.channels:
                errors.add(
                    ["tach_channel"],
                    f"run {r.run.name!r} has no channel {p.tach_channel!r} (the tach for the phases); it has "
                    f"{', '.join(r.recording.channels)}",
                )
    else:
        assert p.run_id is not None
        r = resolve_run(session, access, p.run_id, ["run_id"])
        runs.append(r)
        for name, value in (("speed_channel", p.speed_channel), ("tach_channel", p.tach_channel)):
            if value is not None and value not in r.recording.channels:
                errors.add(
                    [name], f"unknown channel {value!r}; the recording has {', '.join(r.recording.channels)}"
                )
        if p.average != "mean":
            errors.add(
                ["average"],
                "a run-up/coast-down waterfall averages the segments of each speed bin: average must be 'mean'",
            )
    if not runs:
        errors.raise_if_any()
        raise ProblemError(422, "no usable run")
    first = runs[0].recording
    channels = check_channels(errors, first, p.channels, ["channels"])
    for i, r in enumerate(runs[1:], start=1):
        missing = [c for c in channels if c not in r.recording.channels]
        if missing:
            errors.add(["run_ids", i], f"run {r.run.name!r} has no channel(s) {', '.join(missing)}")
    shortest = min(r.recording.n_samples for r in runs)
    plan = plan_or_error(
        errors,
        lambda: make_plan(
            p,
            runs[0].equipment.kind,
            runs[0].equipment.method,
            first.fs_hz,
            shortest,
            max_memory_bytes=max_memory_bytes,
        ),
    )
    errors.raise_if_any()
    return WaterfallInputs(runs, channels, plan)


def _waterfall_scope(inputs: WaterfallInputs) -> tuple[JobScope, tuple[InputRef, ...]]:
    return scope_of(inputs.runs[0]), unique_refs([r.recording for r in inputs.runs])


prepare_waterfall = prepare_from(_waterfall_inputs, _waterfall_scope)


def bearing_of(properties_si: dict[str, Any]) -> dict[str, Any] | None:
    bearing = properties_si.get("bearing") if properties_si.get("kind") == "wheel" else None
    return bearing if isinstance(bearing, dict) else None


def bearing_at(shaft_hz: float, bearing: dict[str, Any]) -> sci_lines.BearingFrequencies:
    return sci_lines.bearing_frequencies(
        shaft_hz,
        ball_diameter_m=float(bearing["ball_diameter_m"]),
        pitch_diameter_m=float(bearing["pitch_diameter_m"]),
        contact_angle_rad=float(bearing["contact_angle_rad"]),
        n_balls=int(bearing["ball_count"]),
        rotating=bearing.get("rotating_ring", "inner"),
    )


def waterfall_orders(
    p: WaterfallParams, equipment_kind: str, properties_si: dict[str, Any]
) -> dict[str, float]:
    orders: dict[str, float] = {f"{h}N": float(h) for h in range(1, p.n_harmonics + 1)}
    for h in p.extra_orders:
        orders.setdefault(f"{h:g}N", float(h))
    bearing = bearing_of(properties_si)
    if p.bearing_orders and bearing is not None and equipment_kind in WHEEL_KINDS:
        for label, h in bearing_at(1.0, bearing).orders().items():
            orders.setdefault(label, h)
    return orders


def runs_waterfall(
    ctx: JobContext,
    runs: Sequence[Resolved],
    channels: Sequence[str],
    plan: Plan,
    *,
    progress: tuple[float, float] = (0.02, 0.9),
    label: str = "",
    on_samples: Callable[[int, FloatArray], None] | None = None,
) -> sci_timefreq.WaterfallResult:
    """The waterfall of constant-speed runs (one row per run, sorted by speed): each run read once, the
    next one prefetched while the PSD of this one is computed. ``on_samples(i, x)`` sees run ``i``'s
    preprocessed samples before their buffer is reused (the harmonic phases); the progress goes from
    ``progress[0]`` to ``progress[0] + progress[1]`` over the runs. Shared by ``waterfall`` and
    ``wheel_fit`` (from runs)."""
    assert plan.spec is not None
    spec = plan.spec
    fs = runs[0].recording.fs_hz
    speeds = [abs(float(r.run.speed_rad_s)) for r in runs]  # type: ignore[arg-type]
    order = [int(i) for i in np.argsort(np.asarray(speeds), kind="stable")]
    loaders = [partial(load, ctx.blobs, r.recording, channels, fs, plan.pre) for r in runs]
    start, share = progress

    def before_each(i: int, position: int) -> None:
        ctx.progress(
            start + share * position / len(runs),
            f"{label}run {position + 1} of {len(runs)}: {runs[i].run.name}",
        )

    def seen(i: int, lazy: LazySignal) -> FloatArray:
        data = np.asarray(lazy)
        if on_samples is not None:
            on_samples(i, data)
        return data

    with Prefetcher(loaders, order, before_each) as prefetch:
        pairs = [
            (
                speeds[i],
                LazySignal(
                    (len(channels), r.recording.n_samples),
                    partial(seen, i, prefetch.lazy(i, (len(channels), r.recording.n_samples))),
                ),
            )
            for i, r in enumerate(runs)
        ]
        return cast(
            sci_timefreq.WaterfallResult,
            science(
                "waterfall",
                lambda: sci_timefreq.waterfall_from_runs(
                    pairs, fs, speed_unit="rad/s", average=spec.average, **spec.kwargs()
                ),
            ),
        )


def _speed_binned(
    ctx: JobContext, p: WaterfallParams, rec: RecordingInfo, channels: Sequence[str], plan: Plan
) -> sci_timefreq.WaterfallResult:
    """The waterfall of one run-up or coast-down, binned by the speed channel or the tach pulses."""
    assert plan.spec is not None
    kwargs = plan.spec.kwargs()
    fs = rec.fs_hz
    x = read_preprocessed(ctx, rec, channels, plan)
    width = p.speed_bin_width_rpm / RPM_PER_RAD_S
    if p.speed_channel is not None:
        speed = np.abs(read_channels(ctx.blobs, rec, [p.speed_channel])[0])
        ctx.progress(0.3, "speed-binned waterfall")
        return cast(
            sci_timefreq.WaterfallResult,
            science(
                "waterfall",
                lambda: sci_timefreq.speed_binned_waterfall(
                    x, fs, speed_rad_s=speed, speed_bin_width_rad_s=width, **kwargs
                ),
            ),
        )
    tach = read_channels(ctx.blobs, rec, [p.tach_channel])[0]  # type: ignore[list-item]
    pulses = tach_pulse_times(tach, fs, p.tach_threshold)
    if pulses.size < 3:
        raise JobFailed(
            f"the tach channel {p.tach_channel!r} has {pulses.size} pulse edge(s); at least 3 are needed (check tach_threshold)"
        )
    ctx.progress(0.3, "speed-binned waterfall")
    return cast(
        sci_timefreq.WaterfallResult,
        science(
            "waterfall",
            lambda: sci_timefreq.speed_binned_waterfall(
                x,
                fs,
                pulse_times_s=pulses,
                pulses_per_rev=p.pulses_per_rev,
                speed_bin_width_rad_s=width,
                **kwargs,
            ),
        ),
    )


def layout_waterfall(
    wf: sci_timefreq.WaterfallResult,
    lines: sci_timefreq.OrderLines,
    units: Sequence[str],
    row_source: NDArray[np.str_],
    phase_table: HarmonicPhaseTable | None,
) -> tuple[dict[str, Axis], dict[str, Table]]:
    """The axes and tables of a waterfall result: the PSD and narrowband RMS per channel × speed ×
    frequency, the rows (speed, segments, source), the order lines and, with phases, the harmonic phases."""
    psd_units = tuple(psd_unit(u) for u in units)
    axes = {
        "speed_rad_s": Axis("speed_rad_s", wf.speed_rad_s, "rad/s", "speed of each row"),
        "freq_hz": freq_axis(wf.freq_hz),
        "order": Axis("order", lines.orders, "1", "order h of each order line (f = h·Ω/2π)"),
    }
    rows = [
        Array("speed_rpm", wf.speed_rpm, ("speed_rad_s",), "rpm", "speed of each row"),
        Array("n_segments", wf.n_segments, ("speed_rad_s",), "", "segments averaged"),
        Array("source", row_source, ("speed_rad_s",), "", "run id (constant-speed runs) or speed bin"),
    ]
    if phase_table is not None:
        axes["harmonic"] = Axis(
            "harmonic", phase_table.orders.astype(np.float64), "1", "integer order h of the phase fits"
        )
        rows += [
            Array(
                "phase_fundamental_hz",
                phase_table.fundamental_hz,
                ("speed_rad_s",),
                "Hz",
                "shaft frequency f_1 of the phase fit (tach: pulses; else fitted), NaN without a fit",
            ),
            Array(
                "phase_note",
                np.array(phase_table.notes, dtype=object).astype(str),
                ("speed_rad_s",),
                "",
                "why a run has no phases ('' when it has)",
            ),
        ]
    tables = {
        "waterfall": Table(
            "waterfall",
            (
                Array(
                    "psd", wf.psd, ("channel", "speed_rad_s", "freq_hz"), psd_units, "one-sided PSD per speed"
                ),
                Array(
                    "narrowband_rms",
                    wf.narrowband_rms,
                    ("channel", "speed_rad_s", "freq_hz"),
                    tuple(units),
                    "sqrt(PSD·Δf) [rms]",
                ),
            ),
        ),
        "rows": Table("rows", tuple(rows)),
        "orders": Table(
            "orders",
            (
                Array(
                    "label", np.array(lines.labels, dtype=object).astype(str), ("order",), "", "order label"
                ),
            ),
        ),
        "order_lines": Table(
            "order_lines", (Array("freq_hz", lines.freq_hz, ("order", "speed_rad_s"), "Hz", "f = h·Ω/(2π)"),)
        ),
    }
    if phase_table is not None:
        tables["harmonic_phases"] = phase_table.table(tuple(units))
    return axes, tables


def _waterfall_summary(
    wf: sci_timefreq.WaterfallResult,
    lines: sci_timefreq.OrderLines,
    channels: Sequence[str],
    units: Sequence[str],
    row_names: list[str],
    fs: float,
) -> dict[str, Any]:
    per_channel = []
    for i, name in enumerate(channels):
        nb = wf.narrowband_rms[i]
        row, col = np.unravel_index(
            int(np.argmax(nb[:, 1:])) if nb.shape[1] > 1 else 0,
            nb[:, 1:].shape if nb.shape[1] > 1 else nb.shape,
        )
        col = col + 1 if nb.shape[1] > 1 else col
        per_channel.append(
            {
                "name": name,
                "unit": units[i],
                "psd_unit": psd_unit(units[i]),
                "max_narrowband_rms": {
                    **quantity(nb[row, col], units[i]),
                    "speed_rpm": wf.speed_rpm[row],
                    "frequency_hz": wf.freq_hz[col],
                },
            }
        )
    return {
        "kind": "waterfall",
        "method": wf.method,
        "speed_source": wf.speed_source,
        "n_rows": int(wf.speed_rad_s.size),
        "speeds_rpm": wf.speed_rpm,
        "rows": row_names,
        "n_segments_unused": wf.n_segments_unused,
        "grid": {
            "fs_hz": fs,
            "df_hz": wf.df_hz,
            "segment_samples": wf.segment_samples,
            "nfft": wf.nfft,
            "window": wf.window,
            "overlap": wf.overlap,
            "average": wf.average,
        },
        "order_lines": list(lines.labels),
        "channels": per_channel,
    }


def run_waterfall(ctx: JobContext) -> JobOutcome:
    p = WaterfallParams.model_validate(ctx.params)
    inputs: WaterfallInputs = inputs_in_job(ctx, _waterfall_inputs, p)
    runs, channels, plan = inputs.runs, inputs.channels, inputs.plan
    assert plan is not None and plan.spec is not None
    check_inputs(ctx, [r.recording for r in runs])
    first = runs[0]
    fs = first.recording.fs_hz
    units = tuple(first.recording.unit_of(c) for c in channels)
    phase_table: HarmonicPhaseTable | None = None
    if p.run_ids is not None:
        speeds = [abs(float(r.run.speed_rad_s)) for r in runs]  # type: ignore[arg-type]
        fits: dict[int, sci_lines.HarmonicPhases | str] = {}
        kwargs = plan.spec.kwargs()

        def phases(i: int, data: FloatArray) -> None:  # on the samples the PSD is computed from
            fits[i] = run_harmonic_phases(ctx, p, runs[i], data, fs, speeds[i], kwargs)

        wf = runs_waterfall(ctx, runs, channels, plan, on_samples=phases if p.phases else None)
        row_source = np.array([str(runs[int(i)].run.id) for i in wf.source_index], dtype=object).astype(str)
        row_names = [runs[int(i)].run.name for i in wf.source_index]
        if p.phases:
            phase_table = harmonic_phase_table(p, [fits[int(i)] for i in wf.source_index], len(channels))
    else:
        wf = _speed_binned(ctx, p, first.recording, channels, plan)
        row_source = np.array([f"bin {int(i)}" for i in wf.source_index], dtype=object).astype(str)
        row_names = list(row_source)
    orders = waterfall_orders(p, first.equipment.kind, first.equipment.properties_si)
    lines = sci_timefreq.order_lines(wf.speed_rad_s, orders)
    axes, tables = layout_waterfall(wf, lines, units, row_source, phase_table)
    resolved = {
        "channels": list(channels),
        "fs_hz": fs,
        "method": wf.method,
        "speed_source": wf.speed_source,
        **plan.as_dict(fs),
        "runs": [
            {
                "run_id": str(r.run.id),
                "recording_id": str(r.recording.id),
                "name": r.run.name,
                "speed_rad_s": r.run.speed_rad_s,
            }
            for r in runs
        ],
        "speed_bin_width_rpm": p.speed_bin_width_rpm if p.run_id is not None else None,
        "orders": orders,
    }
    result = ResultData("waterfall", channels, units, axes, tables, base_metadata(ctx, "waterfall", resolved))
    summary = _waterfall_summary(wf, lines, channels, units, row_names, fs)
    if phase_table is not None:
        summary["harmonic_phases"] = phase_table.summary()
    return finish(ctx, "waterfall", first.equipment.id, result, resolved, summary)


@dataclass(frozen=True)
class HarmonicPhaseTable:
    """The per-run phase fits of a waterfall, on its rows (sorted by speed): ``(channel, row, order)``."""

    orders: NDArray[np.int64]
    amplitude_0p: FloatArray
    amplitude_0p_std: FloatArray
    relative_phase_rad: FloatArray
    relative_phase_std_rad: FloatArray
    tach_phase_rad: FloatArray
    tach_phase_std_rad: FloatArray
    fundamental_hz: FloatArray
    notes: list[str]
    reference: str
    max_std_rad: float

    def table(self, units: Sequence[str]) -> Table:
        dims = ("channel", "speed_rad_s", "harmonic")
        kept = f"NaN where σ > {self.max_std_rad:g} rad"
        return Table(
            "harmonic_phases",
            (
                Array(
                    "amplitude_0p", self.amplitude_0p, dims, tuple(units), "0-p amplitude of h·f_1 (LSQ fit)"
                ),
                Array(
                    "amplitude_0p_std", self.amplitude_0p_std, dims, tuple(units), "Cramér-Rao σ sqrt(N/T)"
                ),
                Array(
                    "relative_phase_rad",
                    self.relative_phase_rad,
                    dims,
                    "rad",
                    f"φ_h − h·φ_1 (against the 1N line), wrapped; {kept} or the 1N line's own σ is",
                ),
                Array("relative_phase_std_rad", self.relative_phase_std_rad, dims, "rad", "its σ"),
                Array(
                    "tach_phase_rad",
                    self.tach_phase_rad,
                    dims,
                    "rad",
                    f"φ_h with t = 0 at the first tach pulse (NaN without tach_channel); {kept}",
                ),
                Array("tach_phase_std_rad", self.tach_phase_std_rad, dims, "rad", "its σ"),
            ),
        )

    def summary(self) -> dict[str, Any]:
        return {
            "reference": self.reference,
            "orders": [int(h) for h in self.orders],
            "max_std_rad": self.max_std_rad,
            "rows_with_phases": int(
                np.sum(np.any(np.isfinite(self.relative_phase_rad[:, :, 1:]), axis=(0, 2)))
            )
            if self.orders.size > 1
            else 0,
            "notes": [n for n in self.notes if n],
        }


def run_harmonic_phases(
    ctx: JobContext,
    p: WaterfallParams,
    r: Resolved,
    x: FloatArray,
    fs: float,
    speed_rad_s: float,
    kwargs: dict[str, Any],
) -> sci_lines.HarmonicPhases | str:
    """The phase fit of one constant-speed run (:func:`~dmhub.science.lines.harmonic_phases`), with the
    noise under each order from the run's own PSD (:func:`~dmhub.science.lines.harmonic_noise_floor`),
    or why there is none."""
    f1 = speed_rad_s / (2.0 * math.pi)
    if f1 <= 0:
        return "speed 0: no shaft harmonics"
    n_h = min(p.n_harmonics, math.ceil(fs / 2.0 / f1) - 1)
    if n_h < 1:
        return "1N is above the Nyquist frequency"
    pulses = None
    if p.tach_channel is not None:
        tach = read_channels(ctx.blobs, r.recording, [p.tach_channel])[0]
        pulses = tach_pulse_times(tach, fs, p.tach_threshold)
        if pulses.size < 3:
            return f"the tach channel has {pulses.size} pulse edge(s) (check tach_threshold)"
    try:
        psd = sci_spectra.psd_welch(x, fs, **kwargs)
        lobe = sci_lines.MAIN_LOBE_HALF_WIDTH_BINS.get(str(kwargs.get("window")), 3)
        exclude = math.ceil(lobe * psd.nfft / psd.segment_samples) + 1
        floor = sci_lines.harmonic_noise_floor(
            psd.freq_hz,
            psd.psd,
            f1 * np.arange(1, n_h + 1),
            exclude_bins=exclude,
            window_bins=4 * exclude + 8,
        )
        return sci_lines.harmonic_phases(
            x,
            fs,
            fundamental_hz=f1,
            n_harmonics=n_h,
            pulse_times_s=pulses,
            pulses_per_rev=p.pulses_per_rev,
            noise_psd=floor,
            fundamental_search="shared",
        )
    except ValueError as exc:
        return f"no phase fit: {exc}"


def harmonic_phase_table(
    p: WaterfallParams, fits: Sequence[sci_lines.HarmonicPhases | str], n_channels: int
) -> HarmonicPhaseTable:
    """The fits of the rows in one table; a phase is kept where its σ ≤ ``phase_max_std_rad`` and, against
    the 1N line, where the 1N line's own σ is too (the 1N line stands above the floor)."""
    orders = np.arange(1, p.n_harmonics + 1, dtype=np.int64)
    shape = (n_channels, len(fits), orders.size)
    out = {name: np.full(shape, np.nan) for name in ("a", "sa", "rel", "srel", "tach", "stach")}
    fundamental = np.full(len(fits), np.nan)
    notes: list[str] = []
    limit = p.phase_max_std_rad
    for row, fit in enumerate(fits):
        if isinstance(fit, str):
            notes.append(fit)
            continue
        m = fit.orders.size
        fundamental[row] = fit.fundamental_hz
        out["a"][:, row, :m] = fit.amplitude_0p
        out["sa"][:, row, :m] = fit.amplitude_0p_std
        rel, srel = sci_lines.phases_against_1n(fit)
        ok = (srel <= limit) & (sci_lines.one_n_phase_std(fit)[:, None] <= limit)
        out["rel"][:, row, :m] = np.where(ok, rel, np.nan)
        out["srel"][:, row, :m] = np.where(ok, srel, np.nan)
        if fit.reference == "tach":
            ok_tach = fit.relative_phase_std_rad <= limit
            out["tach"][:, row, :m] = np.where(ok_tach, fit.relative_phase_rad, np.nan)
            out["stach"][:, row, :m] = np.where(ok_tach, fit.relative_phase_std_rad, np.nan)
        notes.append("" if np.any(ok[:, 1:]) or (m == 1 and np.any(ok)) else "no order above the floor")
    return HarmonicPhaseTable(
        orders=orders,
        amplitude_0p=out["a"],
        amplitude_0p_std=out["sa"],
        relative_phase_rad=out["rel"],
        relative_phase_std_rad=out["srel"],
        tach_phase_rad=out["tach"],
        tach_phase_std_rad=out["stach"],
        fundamental_hz=fundamental,
        notes=notes,
        reference="tach" if p.tach_channel is not None else "1N",
        max_std_rad=limit,
    )
