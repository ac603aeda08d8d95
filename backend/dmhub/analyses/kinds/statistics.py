"""The ``statistics`` job kind: table 6.3.4-1 per channel, whole record and moving window."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
from sqlalchemy.orm import Session

from dmhub.jobs.registry import JobContext, JobOutcome
from dmhub.jobs.results import check_inputs, science
from dmhub.projects.access import ProjectAccess
from dmhub.science import stats as sci_stats

from ..defaults import ParameterError, Plan, check_working_memory
from ..inputs import FieldErrors, Resolved, resolve_recording
from ..results import Array, Axis, ResultData, Table, quantity
from ..schemas import StatisticsParams
from .common import (
    base_metadata,
    channels_and_plan,
    finish,
    inputs_in_job,
    prepare_from,
    read_preprocessed,
    recording_resolved,
    recording_scope,
)

# --- statistics ---------------------------------------------------------------------------------------------


STAT_FIELDS = (
    "mean",
    "sigma_set",
    "sigma_time",
    "three_sigma",
    "rms",
    "time_rate_value",
    "zero_to_peak",
    "peak_to_peak",
)


@dataclass
class RecordingInputs:
    main: Resolved
    channels: tuple[str, ...]
    plan: Plan | None


def _statistics_inputs(
    session: Session,
    access: ProjectAccess | None,
    p: StatisticsParams,
    max_memory_bytes: int,
) -> RecordingInputs:
    errors = FieldErrors()
    main = resolve_recording(session, access, p.recording_id, ["recording_id"])
    rec = main.recording
    channels, plan = channels_and_plan(
        errors, main, p, max_memory_bytes=None, spectral=False, preprocessing_defaults=False
    )
    if p.moving_window_s is not None:
        window = round(p.moving_window_s * rec.fs_hz)
        if window > rec.n_samples:
            errors.add(
                ["moving_window_s"],
                f"moving_window_s={p.moving_window_s:g} ({window} samples) is longer than the record ({rec.n_samples} samples, {rec.duration_s:g} s)",
            )
        elif window < 2:
            errors.add(
                ["moving_window_s"],
                f"moving_window_s={p.moving_window_s:g} is shorter than 2 samples at fs={rec.fs_hz:g} Hz",
            )
    if p.spike_method == "hampel" and p.spike_window_s is None:
        errors.add(["spike_window_s"], "the Hampel spike exclusion needs spike_window_s [s]")
    errors.raise_if_any()
    try:
        # the record, its sorted copy (percentiles), the spike mask and filter: four float64 arrays
        check_working_memory(
            "recording_id",
            STATISTICS_ARRAYS * 8 * rec.n_samples,
            f"the statistics of {rec.n_samples} samples",
            limit=max_memory_bytes,
        )
    except ParameterError as err:
        errors.add([err.field], str(err))
        errors.raise_if_any()
    return RecordingInputs(main, channels, plan)


STATISTICS_ARRAYS = 4
"""float64 arrays of the record's length the statistics job holds per channel (its memory estimate)."""


prepare_statistics = prepare_from(_statistics_inputs, recording_scope)


def layout_statistics(
    whole: sci_stats.StatisticsResult, moving: sci_stats.MovingStatisticsResult | None, units: Sequence[str]
) -> tuple[dict[str, Axis], dict[str, Table]]:
    """The axes and tables of a statistics result: the whole-record statistics ①–⑦ per channel (with the
    samples used and the spikes excluded) and, with a moving window, each statistic per window time."""
    units = tuple(units)
    whole_arrays = [
        Array(name, getattr(whole, name), ("channel",), units, name.replace("_", " ")) for name in STAT_FIELDS
    ]
    whole_arrays += [
        Array("n_samples", whole.n_samples, ("channel",), "", "samples used for ① … ⑤"),
        Array("n_samples_peaks", whole.n_samples_peaks, ("channel",), "", "samples used for ⑥ and ⑦"),
    ]
    if whole.spikes is not None:
        whole_arrays.append(
            Array(
                "n_spikes_excluded", whole.spikes.n_excluded, ("channel",), "", "samples excluded as spikes"
            )
        )
    tables = {"whole": Table("whole", tuple(whole_arrays))}
    axes: dict[str, Axis] = {}
    if moving is not None:
        axes["time_s"] = Axis("time_s", moving.time_s, "s", "centre of each moving window")
        tables["moving"] = Table(
            "moving",
            tuple(
                Array(name, getattr(moving, name), ("channel", "time_s"), units, name.replace("_", " "))
                for name in STAT_FIELDS
            ),
        )
    return axes, tables


def run_statistics(ctx: JobContext) -> JobOutcome:
    p = StatisticsParams.model_validate(ctx.params)
    inputs: RecordingInputs = inputs_in_job(ctx, _statistics_inputs, p)
    main, channels, plan = inputs.main, inputs.channels, inputs.plan
    assert plan is not None
    rec = main.recording
    check_inputs(ctx, [rec])
    fs = rec.fs_hz
    units = tuple(rec.unit_of(c) for c in channels)
    x = read_preprocessed(ctx, rec, channels, plan)
    options: dict[str, Any] = {
        "sigma_form": p.sigma_form,
        "time_rate_fraction": p.time_rate_fraction,
        "spike_method": p.spike_method,
        "spike_window_s": p.spike_window_s,
        "spike_threshold_sigma": p.spike_threshold_sigma,
        "spike_scope": p.spike_scope,
    }
    ctx.progress(0.3, "whole-record statistics")
    whole: sci_stats.StatisticsResult = science(
        "statistics", partial(sci_stats.time_statistics, x, fs, **options)
    )
    moving: sci_stats.MovingStatisticsResult | None = None
    if p.moving_window_s is not None:
        ctx.progress(0.6, "moving-window statistics")
        moving = science(
            "moving statistics",
            partial(
                sci_stats.moving_statistics,
                x,
                fs,
                window_s=p.moving_window_s,
                step_s=p.moving_step_s,
                **options,
            ),
        )
    axes, tables = layout_statistics(whole, moving, units)
    resolved = {
        **recording_resolved(main, channels, plan),
        "moving": None
        if moving is None
        else {
            "window_s": moving.window_s,
            "step_s": moving.step_s,
            "window_samples": moving.window_samples,
            "step_samples": moving.step_samples,
        },
    }
    result = ResultData(
        "statistics", channels, units, axes, tables, base_metadata(ctx, "statistics", resolved)
    )
    per_channel = []
    for i, name in enumerate(channels):
        entry: dict[str, Any] = {"name": name, "unit": units[i]}
        for f_name in STAT_FIELDS:
            entry[f_name] = quantity(getattr(whole, f_name)[i], units[i])
        entry["n_samples"] = whole.n_samples[i]
        if whole.spikes is not None:
            entry["n_spikes_excluded"] = whole.spikes.n_excluded[i]
        if moving is not None:
            entry["moving_max"] = {
                f_name: quantity(np.nanmax(getattr(moving, f_name)[i]), units[i])
                for f_name in ("rms", "zero_to_peak", "peak_to_peak")
            }
        per_channel.append(entry)
    summary = {
        "kind": "statistics",
        "run": main.run.name,
        "sigma_form": whole.sigma_form,
        "time_rate_fraction": whole.time_rate_fraction,
        "spike_method": p.spike_method,
        "moving": resolved["moving"],
        "channels": per_channel,
    }
    return finish(ctx, "statistics", main.equipment.id, result, resolved, summary)
