"""The ``lines`` job kind: the labelled line table per channel."""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import partial
from typing import Any

import numpy as np
from sqlalchemy.orm import Session

from dmhub.jobs.registry import InputRef, JobContext, JobOutcome, JobScope
from dmhub.jobs.results import check_inputs, science
from dmhub.projects.access import ProjectAccess
from dmhub.science import lines as sci_lines
from dmhub.science import spectra as sci_spectra
from dmhub.science.background import BackgroundComparison
from dmhub.science.units import RPM_PER_RAD_S

from ..inputs import FieldErrors, Resolved, resolve_recording
from ..results import Array, Axis, ResultData, Table, quantity
from ..schemas import LinesParams
from .background import _background_runs, background_comparison, background_resolved
from .common import (
    SUMMARY_LINES_PER_CHANNEL,
    TWO_PI,
    base_metadata,
    channels_and_plan,
    finish,
    freq_axis,
    frequency_or_error,
    grid_summary,
    inputs_in_job,
    prepare_from,
    psd_unit,
    read_preprocessed,
    recording_resolved,
    scope_of,
    unique_refs,
)
from .spectrum import SpectrumInputs
from .waterfall import bearing_at, bearing_of

# --- lines --------------------------------------------------------------------------------------------------


def _lines_inputs(
    session: Session, access: ProjectAccess | None, p: LinesParams, max_memory_bytes: int
) -> SpectrumInputs:
    errors = FieldErrors()
    main = resolve_recording(session, access, p.recording_id, ["recording_id"])
    rec = main.recording
    channels, plan = channels_and_plan(errors, main, p, max_memory_bytes=max_memory_bytes)
    frequency_or_error(errors, "f_max_hz", p.f_max_hz, rec.fs_hz)
    frequency_or_error(errors, "f_min_hz", p.f_min_hz, rec.fs_hz)
    if p.f_min_hz is not None and p.f_max_hz is not None and p.f_min_hz >= p.f_max_hz:
        errors.add(["f_min_hz"], f"f_min_hz={p.f_min_hz:g} must be below f_max_hz={p.f_max_hz:g}")
    backgrounds = _background_runs(session, access, p, main, channels, plan, errors)
    errors.raise_if_any()
    return SpectrumInputs(main, channels, plan, backgrounds)


def _lines_scope(inputs: SpectrumInputs) -> tuple[JobScope, tuple[InputRef, ...]]:
    return scope_of(inputs.main), unique_refs(
        [inputs.main.recording, *(b.recording for b in inputs.backgrounds)]
    )


prepare_lines = prepare_from(_lines_inputs, _lines_scope)


def line_references(
    p: LinesParams, main: Resolved
) -> tuple[list[sci_lines.ReferenceFrequency], dict[str, Any]]:
    """Reference frequencies from the run's speed, the equipment's bearing geometry, drive frequency,
    spin rate and pulse rate; and a record of where each family came from."""
    refs: list[sci_lines.ReferenceFrequency] = []
    used: dict[str, Any] = {}
    props = main.equipment.properties_si
    speed_rad_s = p.speed_rpm / RPM_PER_RAD_S if p.speed_rpm is not None else main.run.speed_rad_s
    n = p.n_harmonics
    if speed_rad_s:
        shaft_hz = abs(float(speed_rad_s)) / TWO_PI
        refs += sci_lines.harmonic_series(shaft_hz, n)
        used["shaft_hz"] = shaft_hz
        used["speed_from"] = "params.speed_rpm" if p.speed_rpm is not None else "run condition"
        bearing = bearing_of(props)
        if bearing is not None:
            refs += sci_lines.bearing_references(bearing_at(shaft_hz, bearing))
            used["bearing"] = bearing
    elif props.get("kind") == "gyro" and props.get("spin_rate_hz"):
        spin = float(props["spin_rate_hz"])
        refs += sci_lines.harmonic_series(spin, n)
        used["spin_rate_hz"] = spin
    if props.get("kind") == "cryocooler" and props.get("drive_frequency_hz"):
        fd = float(props["drive_frequency_hz"])
        refs += sci_lines.harmonic_series(fd, n, name="fd")
        used["drive_frequency_hz"] = fd
    pulse_rate = main.run.condition.get("pulse_rate_hz")
    if pulse_rate:
        refs += sci_lines.harmonic_series(float(pulse_rate), n, name="fp")
        used["pulse_rate_hz"] = float(pulse_rate)
    if props.get("kind") == "drive" and props.get("pulse_width_s"):
        fw = 1.0 / float(props["pulse_width_s"])
        refs += sci_lines.harmonic_series(fw, n, name="fw")
        used["pulse_interval_hz"] = fw
    return refs, used


def layout_lines(
    psd: sci_spectra.PsdResult,
    extraction: sci_lines.LineExtraction,
    channels: Sequence[str],
    units: Sequence[str],
    comparison: BackgroundComparison | None,
) -> tuple[dict[str, Axis], dict[str, Table]]:
    """The axis and tables of a lines result: one row per line of every channel (frequency, rms, 0-p
    amplitude, prominence, label, order, S/N, phase; with backgrounds the S/N against them) and the PSD
    with the floor under the lines."""
    rows: dict[str, list[Any]] = {
        k: []
        for k in (
            "channel",
            "unit",
            "frequency_hz",
            "rms",
            "amplitude_0p",
            "prominence_db",
            "label",
            "order_h",
            "reference_hz",
            "peak_bin",
            "line_snr_db",
            "amplitude_0p_std",
            "phase_rad",
        )
    }
    snr_rows: list[float] = []
    assessable_rows: list[bool] = []
    for i, name in enumerate(channels):
        for line in extraction.table(i).lines:
            rows["channel"].append(name)
            rows["unit"].append(units[i])
            rows["frequency_hz"].append(line.frequency_hz)
            rows["rms"].append(line.rms)
            rows["amplitude_0p"].append(line.amplitude_0p)
            rows["prominence_db"].append(line.prominence_db)
            rows["label"].append(line.label or "")
            rows["order_h"].append(np.nan if line.order_h is None else line.order_h)
            rows["reference_hz"].append(np.nan if line.reference_hz is None else line.reference_hz)
            rows["peak_bin"].append(line.peak_bin)
            rows["line_snr_db"].append(line.snr_db)
            rows["amplitude_0p_std"].append(line.amplitude_0p_std)
            rows["phase_rad"].append(np.nan if line.phase_rad is None else line.phase_rad)
            if comparison is not None:
                # the S/N of the line's peak bin, on the same grid as the PSD the line was found in
                snr_rows.append(float(comparison.snr_db[i, line.peak_bin]))
                assessable_rows.append(bool(comparison.assessable[i, line.peak_bin]))
    line_arrays: tuple[Array, ...] = (
        Array(
            "channel",
            np.array(rows["channel"], dtype=object).astype(str),
            ("line",),
            "",
            "channel of the line",
        ),
        Array(
            "unit",
            np.array(rows["unit"], dtype=object).astype(str),
            ("line",),
            "",
            "unit of rms and amplitude_0p",
        ),
        Array(
            "frequency_hz",
            np.array(rows["frequency_hz"], dtype=np.float64),
            ("line",),
            "Hz",
            "refined line frequency",
        ),
        Array(
            "rms",
            np.array(rows["rms"], dtype=np.float64),
            ("line",),
            "",
            "band power over the main lobe, sqrt(Σ PSD·Δf) [channel unit, rms]",
        ),
        Array(
            "amplitude_0p",
            np.array(rows["amplitude_0p"], dtype=np.float64),
            ("line",),
            "",
            "√2 · rms [channel unit, 0-p]",
        ),
        Array(
            "prominence_db",
            np.array(rows["prominence_db"], dtype=np.float64),
            ("line",),
            "dB",
            "peak above the local floor",
        ),
        Array(
            "label",
            np.array(rows["label"], dtype=object).astype(str),
            ("line",),
            "",
            "matched reference (1N, BPFO, 1N+FTF …)",
        ),
        Array(
            "order_h",
            np.array(rows["order_h"], dtype=np.float64),
            ("line",),
            "1",
            "order of the matched reference",
        ),
        Array(
            "reference_hz",
            np.array(rows["reference_hz"], dtype=np.float64),
            ("line",),
            "Hz",
            "matched reference frequency",
        ),
        Array("peak_bin", np.array(rows["peak_bin"], dtype=np.int64), ("line",), "", "bin of the peak"),
        Array(
            "line_snr_db",
            np.array(rows["line_snr_db"], dtype=np.float64),
            ("line",),
            "dB",
            "line power over the noise floor in the line's band, 10·log10(P / (N·(2h+1)·Δf))",
        ),
        Array(
            "amplitude_0p_std",
            np.array(rows["amplitude_0p_std"], dtype=np.float64),
            ("line",),
            "",
            "one standard deviation of amplitude_0p from the S/N and the averages [channel unit]",
        ),
        Array(
            "phase_rad",
            np.array(rows["phase_rad"], dtype=np.float64),
            ("line",),
            "rad",
            "sine phase at the first sample (method='lsq'; NaN from a PSD)",
        ),
    )
    if comparison is not None:
        line_arrays += (
            Array(
                "snr_db",
                np.array(snr_rows, dtype=np.float64),
                ("line",),
                "dB",
                "10·log10(PSD / background) at the line's peak bin",
            ),
            Array(
                "assessable",
                np.array(assessable_rows, dtype=np.bool_),
                ("line",),
                "",
                "S/N at the line's peak bin at least the threshold",
            ),
        )
    psd_units = tuple(psd_unit(u) for u in units)
    tables = {
        "lines": Table("lines", line_arrays),
        "spectrum": Table(
            "spectrum",
            (
                Array("psd", psd.psd, ("channel", "freq_hz"), psd_units, "one-sided PSD"),
                Array(
                    "floor_psd",
                    extraction.floor_psd,
                    ("channel", "freq_hz"),
                    psd_units,
                    "noise floor under the lines (mean of the bins outside the lines, or running median)",
                ),
            ),
        ),
    }
    return {"freq_hz": freq_axis(psd.freq_hz)}, tables


def run_lines(ctx: JobContext) -> JobOutcome:
    p = LinesParams.model_validate(ctx.params)
    inputs: SpectrumInputs = inputs_in_job(ctx, _lines_inputs, p)
    main, channels, plan = inputs.main, inputs.channels, inputs.plan
    assert plan is not None and plan.spec is not None
    rec = main.recording
    check_inputs(ctx, [rec, *(b.recording for b in inputs.backgrounds)])
    fs = rec.fs_hz
    units = tuple(rec.unit_of(c) for c in channels)
    x = read_preprocessed(ctx, rec, channels, plan)
    ctx.progress(0.3, "PSD")
    spec = plan.spec
    psd = science("PSD", partial(sci_spectra.psd_welch, x, fs, average=spec.average, **spec.kwargs()))
    ctx.progress(0.6, "line extraction")
    extraction = science(
        "line extraction",
        lambda: sci_lines.extract_lines(
            psd,
            prominence_db=p.prominence_db,
            floor_window_hz=p.floor_window_hz,
            half_width_bins=p.half_width_bins,
            refine=p.refine,
            subtract_floor=p.subtract_floor,
            floor_estimator=p.floor_estimator,
            f_min_hz=p.f_min_hz,
            f_max_hz=p.f_max_hz,
        ),
    )
    if p.method == "lsq":
        ctx.progress(0.65, "least-squares line refinement")
        extraction = science("least-squares lines", lambda: sci_lines.refine_lines_lsq(x, fs, extraction))
    comparison = None
    if inputs.backgrounds:
        comparison = background_comparison(
            ctx,
            inputs.backgrounds,
            channels,
            fs,
            plan,
            psd,
            float(p.snr_threshold_db),
            progress_from=0.7,
            progress_span=0.2,
        )
    refs, used = line_references(p, main)
    if refs:
        extraction = science(
            "labelling",
            lambda: sci_lines.label_lines(
                extraction,
                refs,
                tolerance_hz=p.tolerance_hz,
                tolerance_rel=p.tolerance_rel,
                sum_difference=p.sum_difference,
            ),
        )
    per_channel = []
    for i, name in enumerate(channels):
        table = extraction.table(i)
        listed = []
        for line in table.lines:
            entry: dict[str, Any] = {
                "frequency_hz": line.frequency_hz,
                "rms": quantity(line.rms, units[i]),
                "amplitude_0p": quantity(line.amplitude_0p, units[i]),
                "prominence_db": line.prominence_db,
                "label": line.label,
                "order_h": line.order_h,
                "reference_hz": line.reference_hz,
                "line_snr_db": line.snr_db if math.isfinite(line.snr_db) else None,
                "amplitude_0p_std": quantity(line.amplitude_0p_std, units[i])
                if math.isfinite(line.amplitude_0p_std)
                else None,
                "phase_rad": line.phase_rad,
            }
            if comparison is not None:
                # the S/N of the line's peak bin, on the same grid as the PSD the line was found in
                snr = float(comparison.snr_db[i, line.peak_bin])
                ok = bool(comparison.assessable[i, line.peak_bin])
                entry["snr_db"] = snr
                entry["assessable"] = ok
            listed.append(entry)
        strongest = sorted(listed, key=lambda d: -float(d["rms"]["value"] or 0.0))[:SUMMARY_LINES_PER_CHANNEL]
        channel_entry: dict[str, Any] = {
            "name": name,
            "unit": units[i],
            "n_lines": len(listed),
            "lines": sorted(strongest, key=lambda d: float(d["frequency_hz"])),
            "lines_listed": min(len(listed), SUMMARY_LINES_PER_CHANNEL),
        }
        if comparison is not None:
            n_ok = sum(1 for d in listed if d["assessable"])
            channel_entry["n_assessable"] = n_ok
            channel_entry["n_not_assessable"] = len(listed) - n_ok
        per_channel.append(channel_entry)
    axes, tables = layout_lines(psd, extraction, channels, units, comparison)
    resolved = {
        **recording_resolved(main, channels, plan),
        "references": used,
        "half_width_bins": extraction.half_width_bins,
        "floor_window_hz": extraction.floor_window_hz,
        "subtract_floor": extraction.subtract_floor,
        "floor_estimator": extraction.floor_estimator,
        "method": extraction.method,
        "tolerance_hz": extraction.tolerance_hz,
        "tolerance_rel": extraction.tolerance_rel,
        **background_resolved(inputs.backgrounds, p),
    }
    result = ResultData(
        "lines",
        channels,
        units,
        axes,
        tables,
        base_metadata(ctx, "lines", resolved),
    )
    summary = {
        "kind": "lines",
        "run": main.run.name,
        "grid": grid_summary(psd),
        "labelled": bool(refs),
        "references": used,
        "prominence_db": p.prominence_db,
        "channels": per_channel,
        "backgrounds": len(inputs.backgrounds),
        "snr_threshold_db": resolved["snr_threshold_db"],
    }
    return finish(ctx, "lines", main.equipment.id, result, resolved, summary)
