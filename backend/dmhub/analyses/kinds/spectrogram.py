"""The ``spectrogram`` job kind: the STFT as a one-sided PSD."""

from __future__ import annotations

from collections.abc import Sequence
from functools import partial

import numpy as np
from sqlalchemy.orm import Session

from dmhub.jobs.registry import JobContext, JobOutcome
from dmhub.jobs.results import check_inputs, science
from dmhub.projects.access import ProjectAccess
from dmhub.science import spectra as sci_spectra
from dmhub.science import timefreq as sci_timefreq

from ..inputs import FieldErrors, resolve_recording
from ..results import Array, Axis, ResultData, Table, quantity
from ..schemas import SpectrogramParams
from .common import (
    MAX_SPECTROGRAM_VALUES,
    base_metadata,
    channels_and_plan,
    finish,
    freq_axis,
    inputs_in_job,
    prepare_from,
    psd_unit,
    read_preprocessed,
    recording_resolved,
    recording_scope,
)
from .statistics import RecordingInputs

# --- spectrogram --------------------------------------------------------------------------------------------


def _spectrogram_inputs(
    session: Session,
    access: ProjectAccess | None,
    p: SpectrogramParams,
    max_memory_bytes: int,
) -> RecordingInputs:
    errors = FieldErrors()
    main = resolve_recording(session, access, p.recording_id, ["recording_id"])
    rec = main.recording
    channels, plan = channels_and_plan(errors, main, p, max_memory_bytes=max_memory_bytes)
    if p.average != "mean":
        errors.add(["average"], "a spectrogram keeps every segment; average does not apply (leave it 'mean')")
    if plan is not None and plan.spec is not None:
        grid = sci_spectra.make_segment_grid(
            rec.n_samples, rec.fs_hz, segment_samples=plan.spec.segment_samples, overlap=plan.spec.overlap
        )
        values = len(channels) * (plan.spec.nfft // 2 + 1) * grid.n_segments
        if values > MAX_SPECTROGRAM_VALUES:
            errors.add(
                ["overlap" if p.overlap else "segment_s"],
                f"the spectrogram would hold {values:.3g} values (limit {MAX_SPECTROGRAM_VALUES:.0e}); use fewer "
                "channels, longer segments or less overlap",
            )
    errors.raise_if_any()
    return RecordingInputs(main, channels, plan)


prepare_spectrogram = prepare_from(_spectrogram_inputs, recording_scope)


def layout_spectrogram(
    sg: sci_timefreq.SpectrogramResult, units: Sequence[str]
) -> tuple[dict[str, Axis], dict[str, Table]]:
    """The axes and table of a spectrogram result: the PSD per channel × frequency × segment time."""
    psd_units = tuple(psd_unit(u) for u in units)
    axes = {
        "freq_hz": freq_axis(sg.freq_hz),
        "time_s": Axis("time_s", sg.time_s, "s", "centre of each segment (sample 0 at t = 0)"),
    }
    tables = {
        "spectrogram": Table(
            "spectrogram",
            (
                Array(
                    "psd", sg.psd, ("channel", "freq_hz", "time_s"), psd_units, "periodogram of each segment"
                ),
            ),
        )
    }
    return axes, tables


def run_spectrogram(ctx: JobContext) -> JobOutcome:
    p = SpectrogramParams.model_validate(ctx.params)
    inputs: RecordingInputs = inputs_in_job(ctx, _spectrogram_inputs, p)
    main, channels, plan = inputs.main, inputs.channels, inputs.plan
    assert plan is not None and plan.spec is not None
    rec = main.recording
    check_inputs(ctx, [rec])
    fs = rec.fs_hz
    units = tuple(rec.unit_of(c) for c in channels)
    x = read_preprocessed(ctx, rec, channels, plan)
    ctx.progress(0.3, "STFT")
    sg = science("spectrogram", partial(sci_timefreq.spectrogram, x, fs, **plan.spec.kwargs()))
    psd_units = tuple(psd_unit(u) for u in units)
    axes, tables = layout_spectrogram(sg, units)
    resolved = {
        **recording_resolved(main, channels, plan),
    }
    result = ResultData(
        "spectrogram", channels, units, axes, tables, base_metadata(ctx, "spectrogram", resolved)
    )
    per_channel = []
    for i, name in enumerate(channels):
        k, j = np.unravel_index(int(np.argmax(sg.psd[i])), sg.psd[i].shape)
        per_channel.append(
            {
                "name": name,
                "unit": units[i],
                "psd_unit": psd_units[i],
                "max_psd": {
                    **quantity(sg.psd[i, k, j], psd_units[i]),
                    "frequency_hz": sg.freq_hz[k],
                    "time_s": sg.time_s[j],
                },
            }
        )
    summary = {
        "kind": "spectrogram",
        "run": main.run.name,
        "n_segments": int(sg.time_s.size),
        "grid": {
            "fs_hz": fs,
            "df_hz": sg.df_hz,
            "segment_samples": sg.segment_samples,
            "step_samples": sg.step_samples,
            "nfft": sg.nfft,
            "window": sg.window,
            "overlap": sg.overlap,
        },
        "channels": per_channel,
    }
    return finish(ctx, "spectrogram", main.equipment.id, result, resolved, summary)
