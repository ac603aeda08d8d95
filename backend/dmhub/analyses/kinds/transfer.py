"""The ``transfer`` job kind: H1 FRFs and coherence; jig correction Q = S·R#."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobOutcome, JobScope
from dmhub.jobs.results import check_inputs, science
from dmhub.projects.access import ProjectAccess
from dmhub.science import jig as sci_jig
from dmhub.science import sensors as sci_sensors
from dmhub.science import spectra as sci_spectra

from ..defaults import Plan, make_plan
from ..inputs import FieldErrors, Resolved, check_channels, read_channels, resolve_recording
from ..results import Array, Axis, ResultData, Table, quantity
from ..schemas import TransferParams
from .common import (
    FloatArray,
    base_metadata,
    finish,
    freq_axis,
    inputs_in_job,
    plan_or_error,
    prepare_from,
    psd_unit,
    ratio_unit,
    scope_of,
    unique_refs,
)

# --- transfer -----------------------------------------------------------------------------------------------


AXES = ("x", "y", "z")


@dataclass
class TransferInputs:
    main: Resolved | None
    excitations: list[Resolved]
    operating: Resolved | None
    plan: Plan | None

    @property
    def first(self) -> Resolved:
        if self.main is not None:
            return self.main
        return self.excitations[0]


def _transfer_inputs(
    session: Session, access: ProjectAccess | None, p: TransferParams, max_memory_bytes: int
) -> TransferInputs:
    errors = FieldErrors()
    main = None
    lengths: list[int] = []
    if p.recording_id is not None:
        main = resolve_recording(session, access, p.recording_id, ["recording_id"])
        check_channels(errors, main.recording, p.excitation_channels, ["excitation_channels"])
        check_channels(errors, main.recording, p.response_channels, ["response_channels"])
        lengths.append(main.recording.n_samples)
    excitations: list[Resolved] = []
    operating = None
    reference: Resolved | None = main
    if p.jig is not None:
        jig = p.jig
        n_points = len(jig.points_m)
        if len(jig.excitations) != 3 * n_points:
            errors.add(
                ["jig", "excitations"],
                f"{n_points} point(s) need 3 × {n_points} = {3 * n_points} excitation tests (x, y, z at each), got {len(jig.excitations)}",
            )
        combos: set[tuple[int, str]] = set()
        for i, ex in enumerate(jig.excitations):
            loc: list[str | int] = ["jig", "excitations", i]
            if ex.point >= n_points:
                errors.add(
                    [*loc, "point"], f"point={ex.point} is not an index into points_m ({n_points} points)"
                )
            if (ex.point, ex.axis) in combos:
                errors.add([*loc, "axis"], f"point {ex.point} along {ex.axis} is excited twice")
            combos.add((ex.point, ex.axis))
            try:
                r = resolve_recording(session, access, ex.recording_id, [*loc, "recording_id"])
            except ProblemError as exc:
                errors.items.extend(exc.errors or [])
                continue
            if reference is not None and r.equipment.id != reference.equipment.id:
                errors.add(
                    [*loc, "recording_id"], f"this recording is of another equipment ({r.equipment.name!r})"
                )
                continue
            if reference is not None and r.recording.fs_hz != reference.recording.fs_hz:
                errors.add(
                    [*loc, "recording_id"],
                    f"sampled at {r.recording.fs_hz:g} Hz, not {reference.recording.fs_hz:g} Hz",
                )
                continue
            if ex.channel not in r.recording.channels:
                errors.add(
                    [*loc, "channel"],
                    f"unknown channel {ex.channel!r}; the recording has {', '.join(r.recording.channels)}",
                )
            missing = [c for c in p.response_channels if c not in r.recording.channels]
            if missing:
                errors.add(
                    [*loc, "recording_id"], f"the recording has no response channel(s) {', '.join(missing)}"
                )
            reference = reference or r
            excitations.append(r)
            lengths.append(r.recording.n_samples)
        if jig.apply_to_recording_id is not None:
            loc = ["jig", "apply_to_recording_id"]
            try:
                operating = resolve_recording(session, access, jig.apply_to_recording_id, loc)
            except ProblemError as exc:
                errors.items.extend(exc.errors or [])
            else:
                if reference is not None and operating.equipment.id != reference.equipment.id:
                    errors.add(loc, f"this recording is of another equipment ({operating.equipment.name!r})")
                elif reference is not None and operating.recording.fs_hz != reference.recording.fs_hz:
                    errors.add(
                        loc,
                        f"sampled at {operating.recording.fs_hz:g} Hz, not {reference.recording.fs_hz:g} Hz: Q is on another grid",
                    )
                missing = [c for c in p.response_channels if c not in operating.recording.channels]
                if missing:
                    errors.add(loc, f"the recording has no channel(s) {', '.join(missing)}")
                lengths.append(operating.recording.n_samples)
    if p.average != "mean":
        errors.add(["average"], "H1 and coherence use mean averaging: average must be 'mean'")
    plan = None
    if reference is not None and lengths:
        ref_rec = reference.recording
        plan = plan_or_error(
            errors,
            lambda: make_plan(
                p,
                reference.equipment.kind,
                reference.equipment.method,
                ref_rec.fs_hz,
                min(lengths),
                max_memory_bytes=max_memory_bytes,
                preprocessing_defaults=False,
            ),  # type: ignore[union-attr]
        )
    errors.raise_if_any()
    return TransferInputs(main, excitations, operating, plan)


def _transfer_scope(inputs: TransferInputs) -> tuple[JobScope, tuple[InputRef, ...]]:
    recs = [
        r.recording
        for r in ([inputs.main] if inputs.main else [])
        + inputs.excitations
        + ([inputs.operating] if inputs.operating else [])
    ]
    return scope_of(inputs.first), unique_refs(recs)


prepare_transfer = prepare_from(_transfer_inputs, _transfer_scope)


def layout_frf(
    tf: sci_spectra.TransferFunctionResult,
    excitation: Sequence[str],
    h1_units: Sequence[str],
) -> tuple[dict[str, Axis], dict[str, Table]]:
    """The FRF part of a transfer result: the ``excitation`` axis and the ``frf`` table (H1 and the
    coherence per response × excitation × frequency)."""
    h1_units = tuple(h1_units)
    axes: dict[str, Axis] = {}
    tables: dict[str, Table] = {}
    axes["excitation"] = Axis(
        "excitation", np.array(excitation, dtype=object).astype(str), "", "excitation (input) channel"
    )
    tables["frf"] = Table(
        "frf",
        (
            Array(
                "h1",
                tf.h1,
                ("channel", "excitation", "freq_hz"),
                h1_units,
                "H1 = P_xy / P_xx (x excitation, y response)",
            ),
            Array(
                "coherence",
                tf.coherence,
                ("channel", "excitation", "freq_hz"),
                "1",
                "magnitude-squared coherence",
            ),
        ),
    )
    return axes, tables


def layout_jig(
    correction: sci_sensors.JigCorrection,
    r_matrix: NDArray[np.complex128],
    response: Sequence[str],
    n_points: int,
) -> tuple[dict[str, Axis], dict[str, Table]]:
    """The jig part of a transfer result: the axes of Q and R, the tables ``jig_q`` (Q = S·R#),
    ``jig_quality`` (rank, condition number of R) and ``jig_frf`` (the measured R)."""
    axes: dict[str, Axis] = {}
    tables: dict[str, Table] = {}
    labels = [f"p{k}{a}" for k in range(n_points) for a in AXES]
    axes["w_component"] = Axis(
        "w_component",
        np.array(response, dtype=object).astype(str),
        "",
        "blocked-force component W (row of Q)",
    )
    axes["f_component"] = Axis(
        "f_component",
        np.array(response, dtype=object).astype(str),
        "",
        "dynamometer output F₁ (column of Q)",
    )
    axes["excitation_test"] = Axis(
        "excitation_test",
        np.array(labels, dtype=object).astype(str),
        "",
        "excitation point and axis (column of R)",
    )
    tables["jig_q"] = Table(
        "jig_q",
        (
            Array(
                "q",
                correction.q,
                ("freq_hz", "w_component", "f_component"),
                "1",
                "Q(ω) = S·R#(ω) (eq. 7.2.1.1-9)",
            ),
        ),
    )
    tables["jig_quality"] = Table(
        "jig_quality",
        (
            Array(
                "rank",
                correction.rank,
                ("freq_hz",),
                "",
                "numerical rank of R (6 for a usable measurement)",
            ),
            Array("condition_number", correction.condition_number, ("freq_hz",), "1", "σ_max/σ_min of R"),
        ),
    )
    tables["jig_frf"] = Table(
        "jig_frf",
        (
            Array(
                "r",
                r_matrix,
                ("freq_hz", "f_component", "excitation_test"),
                "",
                "measured R(ω): dynamometer output per excitation force",
            ),
        ),
    )
    return axes, tables


def layout_corrected(
    psd_before: FloatArray, psd_after: FloatArray, df: float, units: Sequence[str]
) -> dict[str, Table]:
    """The ``corrected`` table of a transfer result: the operating run's PSD and narrowband RMS
    before (F₁) and after (W = Q·F₁) the jig correction."""
    units = tuple(units)
    psd_units = tuple(psd_unit(u) for u in units)
    return {
        "corrected": Table(
            "corrected",
            (
                Array(
                    "psd",
                    psd_before,
                    ("channel", "freq_hz"),
                    psd_units,
                    "PSD of the dynamometer output F₁",
                ),
                Array("psd_corrected", psd_after, ("channel", "freq_hz"), psd_units, "PSD of W = Q·F₁"),
                Array(
                    "narrowband_rms",
                    np.sqrt(psd_before * df),
                    ("channel", "freq_hz"),
                    units,
                    "sqrt(PSD·Δf) of F₁",
                ),
                Array(
                    "narrowband_rms_corrected",
                    np.sqrt(np.maximum(psd_after, 0.0) * df),
                    ("channel", "freq_hz"),
                    units,
                    "sqrt(PSD·Δf) of W",
                ),
            ),
        )
    }


def run_transfer(ctx: JobContext) -> JobOutcome:
    p = TransferParams.model_validate(ctx.params)
    inputs: TransferInputs = inputs_in_job(ctx, _transfer_inputs, p)
    plan = inputs.plan
    assert plan is not None and plan.spec is not None
    kwargs = plan.spec.kwargs()
    first = inputs.first
    fs = first.recording.fs_hz
    recs = [
        r.recording
        for r in ([inputs.main] if inputs.main else [])
        + inputs.excitations
        + ([inputs.operating] if inputs.operating else [])
    ]
    check_inputs(ctx, recs)
    response = tuple(p.response_channels)
    units = tuple(first.recording.unit_of(c) for c in response)
    axes: dict[str, Axis] = {}
    tables: dict[str, Table] = {}
    summary: dict[str, Any] = {"kind": "transfer", "response_channels": list(response)}
    resolved: dict[str, Any] = {"fs_hz": fs, "response_channels": list(response), **plan.as_dict(fs)}
    freq: FloatArray | None = None
    if inputs.main is not None:
        main = inputs.main
        excitation = tuple(p.excitation_channels or ())
        ex_units = [main.recording.unit_of(c) for c in excitation]
        ctx.progress(0.05, "reading")
        xe = read_channels(ctx.blobs, main.recording, excitation)
        ye = read_channels(ctx.blobs, main.recording, response)
        ctx.progress(0.2, "H1 and coherence")
        tf = science(
            "FRF", lambda: sci_spectra.transfer_function_h1(xe[None, :, :], ye[:, None, :], fs, **kwargs)
        )
        freq = tf.freq_hz
        same = len(set(ex_units)) == 1
        h1_units = tuple(ratio_unit(u, ex_units[0]) if same else f"{u}/(excitation unit)" for u in units)
        frf_axes, frf_tables = layout_frf(tf, excitation, h1_units)
        axes |= frf_axes
        tables |= frf_tables
        pairs = []
        for i, resp in enumerate(response):
            for j, exc in enumerate(excitation):
                mag = np.abs(tf.h1[i, j])
                k = int(np.nanargmax(mag[1:])) + 1 if mag.size > 1 else 0
                pairs.append(
                    {
                        "response": resp,
                        "excitation": exc,
                        "unit": ratio_unit(units[i], ex_units[j]),
                        "max_magnitude": {
                            **quantity(mag[k], ratio_unit(units[i], ex_units[j])),
                            "frequency_hz": tf.freq_hz[k],
                        },
                        "mean_coherence": float(np.nanmean(tf.coherence[i, j])),
                    }
                )
        summary["frf"] = {"recording": main.run.name, "pairs": pairs}
        resolved["frf"] = {"recording_id": str(main.recording.id), "excitation_channels": list(excitation)}
    if p.jig is not None:
        jig = p.jig
        n_tests = len(jig.excitations)
        r_matrix: NDArray[np.complex128] | None = None
        for t, (ex, r) in enumerate(zip(jig.excitations, inputs.excitations, strict=True)):
            ctx.progress(0.3 + 0.4 * t / n_tests, f"excitation test {t + 1} of {n_tests}")
            xe1 = read_channels(ctx.blobs, r.recording, [ex.channel])[0]
            ye1 = read_channels(ctx.blobs, r.recording, response)
            tf1 = science(
                f"jig.excitations[{t}] FRF", partial(sci_spectra.transfer_function_h1, xe1, ye1, fs, **kwargs)
            )
            if r_matrix is None:
                freq = tf1.freq_hz
                r_matrix = np.empty((tf1.freq_hz.size, 6, 3 * len(jig.points_m)), dtype=np.complex128)
            column = 3 * ex.point + AXES.index(ex.axis)
            if not np.all(np.isfinite(tf1.h1)):
                bad = tf1.freq_hz[~np.all(np.isfinite(tf1.h1), axis=0)]
                raise JobFailed(
                    f"jig.excitations[{t}]: the excitation channel {ex.channel!r} has no power at {bad[:3].tolist()} Hz; R cannot be formed there"
                )
            r_matrix[:, :, column] = tf1.h1.T
        assert r_matrix is not None and freq is not None
        geometry = science(
            "jig geometry",
            lambda: sci_sensors.excitation_geometry_matrix(jig.points_m, reference_m=jig.reference_m),
        )
        ctx.progress(0.75, "Q = S·R#")
        correction = science(
            "jig correction",
            lambda: sci_sensors.jig_correction_matrix(r_matrix, geometry, freq, rcond=jig.rcond),
        )
        jig_axes, jig_tables = layout_jig(correction, r_matrix, response, len(jig.points_m))
        axes |= jig_axes
        tables |= jig_tables
        identity = np.eye(6)
        deviation = np.linalg.norm(correction.q - identity, axis=(1, 2)) / math.sqrt(6.0)
        near = deviation <= 0.1
        quasi_static = None
        if near.size > 1 and near[1]:
            stop = int(np.argmin(near[1:])) + 1 if not np.all(near[1:]) else near.size
            quasi_static = float(freq[stop - 1])
        summary["jig"] = {
            "points": len(jig.points_m),
            "min_rank": int(correction.rank.min()),
            "max_condition_number": float(np.max(correction.condition_number)),
            "quasi_static_up_to_hz": quasi_static,
            "quasi_static_criterion": "‖Q − I‖_F / √6 ≤ 0.1 from the lowest bin up",
        }
        resolved["jig"] = {
            "excitation_recordings": [str(r.recording.id) for r in inputs.excitations],
            "points_m": jig.points_m,
            "reference_m": jig.reference_m,
            "rcond": jig.rcond,
            "correction": jig.correction,
        }
        if inputs.operating is not None:
            op = inputs.operating
            ctx.progress(0.85, f"correcting {op.run.name}")
            xo = read_channels(ctx.blobs, op.recording, response)
            df = fs / plan.spec.nfft
            psd_before, psd_after = science(
                "jig correction",
                lambda: sci_jig.apply_jig_to_psd(xo, fs, kwargs, correction.q, jig.correction),
            )
            tables |= layout_corrected(psd_before, psd_after, df, units)
            summary["corrected"] = {
                "recording": op.run.name,
                "correction": jig.correction,
                "channels": [
                    {
                        "name": name,
                        "rms_before": quantity(math.sqrt(float(np.sum(psd_before[i])) * df), units[i]),
                        "rms_after": quantity(
                            math.sqrt(max(float(np.sum(psd_after[i])), 0.0) * df), units[i]
                        ),
                    }
                    for i, name in enumerate(response)
                ],
            }
            resolved["jig"]["apply_to_recording_id"] = str(op.recording.id)
    assert freq is not None
    axes["freq_hz"] = freq_axis(freq)  # last: the frequency axis of every table above
    summary["grid"] = {
        "fs_hz": fs,
        "df_hz": fs / plan.spec.nfft,
        "segment_samples": plan.spec.segment_samples,
        "nfft": plan.spec.nfft,
        "window": plan.spec.window,
        "overlap": plan.spec.overlap,
    }
    result = ResultData("transfer", response, units, axes, tables, base_metadata(ctx, "transfer", resolved))
    return finish(ctx, "transfer", first.equipment.id, result, resolved, summary)
