"""The background runs of ``spectrum`` and ``lines``: resolved, checked against the main run, compared."""

from __future__ import annotations

import uuid
from collections.abc import Callable, Sequence
from functools import partial
from typing import Any, cast

from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.jobs.registry import JobContext
from dmhub.jobs.results import science
from dmhub.projects.access import ProjectAccess
from dmhub.science import background as sci_background
from dmhub.science import spectra as sci_spectra

from ..defaults import Plan
from ..inputs import FieldErrors, Resolved, load, resolve_run
from ..schemas import BackgroundParams
from .common import FloatArray

# --- spectrum ----------------------------------------------------------------------------------------------


def _background_runs(
    session: Session,
    access: ProjectAccess | None,
    p: BackgroundParams,
    main: Resolved,
    channels: Sequence[str],
    plan: Plan | None,
    errors: FieldErrors,
) -> list[Resolved]:
    """The background runs of ``p`` (``background_run_ids`` and, with ``use_linked_backgrounds``, the run's
    own), each checked against the main recording: same equipment, sampling rate, channels, long enough for
    the segment; errors name the field (``background_run_ids.<i>``). ``snr_threshold_db`` defaults to 6 dB.
    Shared by ``spectrum`` and ``lines``."""
    wanted: list[tuple[uuid.UUID, list[str | int]]] = [
        (run_id, ["background_run_ids", i]) for i, run_id in enumerate(p.background_run_ids)
    ]
    if p.use_linked_backgrounds:
        for run_id in main.run.background_ids:
            if run_id not in p.background_run_ids:
                wanted.append((run_id, ["use_linked_backgrounds"]))
    found: list[Resolved] = []
    seen: set[uuid.UUID] = set()
    for run_id, loc in wanted:
        if run_id in seen:
            errors.add(loc, f"background run {run_id} is given twice")
            continue
        seen.add(run_id)
        try:
            b = resolve_run(session, access, run_id, loc)
        except ProblemError as exc:
            errors.items.extend(exc.errors or [])
            continue
        if b.equipment.id != main.equipment.id:
            errors.add(
                loc,
                f"run {b.run.name!r} belongs to another equipment ({b.equipment.name!r}); a background must be "
                f"measured on the same equipment ({main.equipment.name!r})",
            )
            continue
        if b.recording.fs_hz != main.recording.fs_hz:
            errors.add(
                loc,
                f"run {b.run.name!r} was sampled at {b.recording.fs_hz:g} Hz, the recording at "
                f"{main.recording.fs_hz:g} Hz: their spectra are on different grids",
            )
            continue
        missing = [c for c in channels if c not in b.recording.channels]
        if missing:
            errors.add(loc, f"run {b.run.name!r} has no channel(s) {', '.join(missing)}")
            continue
        if plan is not None and plan.spec is not None and plan.spec.segment_samples > b.recording.n_samples:
            errors.add(
                loc,
                f"run {b.run.name!r} is {b.recording.n_samples} samples long, shorter than the segment "
                f"({plan.spec.segment_samples} samples)",
            )
            continue
        found.append(b)
    return found


def background_comparison(
    ctx: JobContext,
    backgrounds: Sequence[Resolved],
    channels: Sequence[str],
    fs: float,
    plan: Plan,
    psd: sci_spectra.PsdResult,
    threshold_db: float,
    *,
    progress_from: float,
    progress_span: float,
    correct: Callable[[FloatArray, sci_spectra.PsdResult], sci_spectra.PsdResult] | None = None,
) -> sci_background.BackgroundComparison:
    """The background runs' PSDs on the operating PSD's grid (same preprocessing and segment grid) and the
    per-bin S/N against their maximum (:func:`dmhub.science.background.compare_with_background`).
    ``correct(samples, psd)``, when given, is applied to each background PSD as it was to the operating
    one (the spectrum's jig correction), so both are compared in the same quantity."""
    assert plan.spec is not None
    spec = plan.spec
    kwargs = spec.kwargs()
    bg_psds = []
    for k, b in enumerate(backgrounds):
        ctx.progress(progress_from + progress_span * k / len(backgrounds), f"background {b.run.name}")
        xb = science(
            "background preprocessing", partial(load, ctx.blobs, b.recording, channels, fs, plan.pre)
        )
        bg_psd = science(
            "background PSD", partial(sci_spectra.psd_welch, xb, fs, average=spec.average, **kwargs)
        )
        bg_psds.append(bg_psd if correct is None else correct(xb, bg_psd))
    return cast(
        sci_background.BackgroundComparison,
        science(
            "S/N",
            lambda: sci_background.compare_with_background(psd, bg_psds, threshold_db=float(threshold_db)),
        ),
    )


def background_resolved(backgrounds: Sequence[Resolved], p: BackgroundParams) -> dict[str, Any]:
    """The background runs used and the S/N threshold, for a result's ``resolved`` parameters."""
    return {
        "background_runs": [
            {"run_id": str(b.run.id), "recording_id": str(b.recording.id), "name": b.run.name}
            for b in backgrounds
        ],
        "snr_threshold_db": p.snr_threshold_db if backgrounds else None,
    }
