"""The standard analyses as job kinds (issue 6): spectrum, statistics, waterfall, spectrogram, lines,
transfer.

Each kind has

* a parameter model (:mod:`dmhub.analyses.schemas`), validated by the jobs API before the job exists;
* ``prepare`` — resolves the inputs the caller may see and checks what needs them (segment longer than the
  record, a frequency above Nyquist, unknown channels, a background run of another equipment), raising a
  422 whose ``loc`` names the field; returns the job's scope (the equipment's organisation, so a supplier
  sees only its own) and the recordings it reads with their content hashes;
* ``run`` — reads the recordings' immutable blobs, computes with the functions of :mod:`dmhub.science`
  only, writes the arrays as one HDF5 blob and returns a small JSON summary with units; the Analysis row is
  written by ``commit`` inside the transaction that marks the job succeeded, so no partial result is ever
  visible.

A result records the parameters as requested, the parameters actually used (the defaults of the equipment
kind filled in, run speeds), its inputs with their SHA-256 and the software version; recomputing it with
the same inputs gives the same arrays bit for bit (and the same blob: the HDF5 writer is deterministic).
"""

from __future__ import annotations

import json
import math
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from functools import partial
from typing import Any, cast

import numpy as np
import pydantic
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.audit import service as audit
from dmhub.core.config import Settings
from dmhub.core.errors import ProblemError
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobKind, JobOutcome, JobScope, register
from dmhub.measurements.jig import interpolate_q, read_q
from dmhub.projects.access import ProjectAccess
from dmhub.science import background as sci_background
from dmhub.science import cross_spectra as sci_cross
from dmhub.science import design as sci_design
from dmhub.science import lines as sci_lines
from dmhub.science import sensors as sci_sensors
from dmhub.science import spectra as sci_spectra
from dmhub.science import stats as sci_stats
from dmhub.science import timefreq as sci_timefreq
from dmhub.science.units import RPM_PER_RAD_S

from .defaults import (
    WHEEL_KINDS,
    ParameterError,
    ProcessingDefaults,
    ResolvedPreprocessing,
    ResolvedSpectral,
    check_frequency,
    check_working_memory,
    defaults_for,
    resolve_preprocessing,
    resolve_spectral,
)
from .inputs import (
    FieldErrors,
    JigCorrectionInfo,
    LazySignal,
    Prefetcher,
    RecordingInfo,
    Resolved,
    check_channels,
    load,
    read_channels,
    resolve_jig_correction,
    resolve_recording,
    resolve_run,
    resolve_runs,
    software_version,
    tach_pulse_times,
)
from .models import Analysis
from .results import Array, Axis, ResultData, Table, jsonable, quantity, write_result_blob
from .schemas import (
    BackgroundParams,
    LinesParams,
    SpectrogramParams,
    SpectrumParams,
    StatisticsParams,
    TransferParams,
    WaterfallParams,
)
from .streamed import source_phase, source_psd, spectrum_source

FloatArray = NDArray[np.float64]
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


# --- shared machinery ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Plan:
    """The effective processing for one sampling rate: preprocessing, segment grid, where they came from."""

    defaults: ProcessingDefaults
    pre: ResolvedPreprocessing
    spec: ResolvedSpectral | None
    notes: tuple[str, ...]

    def as_dict(self, fs_hz: float) -> dict[str, Any]:
        out: dict[str, Any] = {"defaults_case": self.defaults.case, "preprocessing": self.pre.as_dict()}
        if self.spec is not None:
            out["spectral"] = self.spec.as_dict(fs_hz)
        if self.notes:
            out["notes"] = list(self.notes)
        return out


def make_plan(
    params: Any,
    equipment_kind: str,
    method: str | None,
    fs_hz: float,
    n_samples: int,
    *,
    max_memory_bytes: int | None,
    spectral: bool = True,
    preprocessing_defaults: bool = True,
) -> Plan:
    """Raises :class:`ParameterError` naming the field. ``max_memory_bytes`` (the app's
    ``job_max_memory_bytes``) bounds the spectral estimate; it is needed when ``spectral``."""
    defaults = defaults_for(equipment_kind, method)
    notes: list[str] = []
    pre = resolve_preprocessing(params, defaults if preprocessing_defaults else None, fs_hz, notes)
    spec = None
    if spectral:
        if max_memory_bytes is None:
            raise TypeError("make_plan(spectral=True) needs max_memory_bytes")
        spec = resolve_spectral(params, defaults, fs_hz, n_samples, notes, max_memory_bytes=max_memory_bytes)
    return Plan(defaults, pre, spec, tuple(notes))


def plan_or_error(errors: FieldErrors, build: Callable[[], Plan]) -> Plan | None:
    try:
        return build()
    except ParameterError as exc:
        errors.add([exc.field], str(exc))
        return None


def frequency_or_error(errors: FieldErrors, name: str, value: float | None, fs_hz: float) -> None:
    try:
        check_frequency(name, value, fs_hz)
    except ParameterError as exc:
        errors.add([exc.field], str(exc))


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


def in_job(build: Callable[[], Any]) -> Any:
    """Run the input resolution again inside the job; what was fine when it was requested but is not any
    more (a recording deleted, a run edited) fails the job with the reason."""
    try:
        return build()
    except ProblemError as exc:
        details = "; ".join(f"{'.'.join(str(p) for p in e['loc'][2:])}: {e['msg']}" for e in exc.errors or [])
        raise JobFailed(f"the inputs changed since the job was requested: {details or exc.detail}") from None


def requested_sha256(ctx: JobContext, kind: str, input_id: uuid.UUID) -> str | None:
    """The content hash an input of ``kind`` had when the job was requested (None: not an input)."""
    return next((i.sha256 for i in ctx.inputs if i.kind == kind and i.id == input_id), None)


def check_inputs(ctx: JobContext, recs: Sequence[RecordingInfo]) -> None:
    """The recordings read are those the job was requested with (same blobs)."""
    for rec in recs:
        if requested_sha256(ctx, "recording", rec.id) != rec.sha256:
            raise JobFailed(
                f"recording {rec.id} is not the one this job was requested for (content {rec.sha256[:12]}…); "
                "start the analysis again"
            )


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


def science(step: str, fn: Callable[[], Any]) -> Any:
    try:
        return fn()
    except ValueError as exc:
        raise JobFailed(f"{step}: {exc}") from None


def base_metadata(ctx: JobContext, kind: str, resolved: dict[str, Any]) -> dict[str, Any]:
    return {
        "analysis_kind": kind,
        "params": ctx.params,
        "resolved": jsonable(resolved),
        "inputs": [{"kind": i.kind, "id": str(i.id), "sha256": i.sha256} for i in ctx.inputs],
        "software_version": software_version(),
    }


def finish(
    ctx: JobContext,
    kind: str,
    equipment_id: uuid.UUID,
    result: ResultData,
    resolved: dict[str, Any],
    summary: dict[str, Any],
) -> JobOutcome:
    """Store the result blob and return the outcome whose ``commit`` writes the Analysis row."""
    ctx.progress(0.95, "storing the result")
    sha, size = write_result_blob(result, ctx.blobs)
    summary = jsonable(summary)
    resolved_json = jsonable(resolved)
    params = dict(ctx.params)
    inputs = [{"kind": i.kind, "id": str(i.id), "sha256": i.sha256} for i in ctx.inputs]
    version = software_version()
    job_id = ctx.job_id

    def commit(session: Session) -> dict[str, Any]:
        from dmhub.equipment.models import Equipment

        existing = session.query(Analysis).filter(Analysis.job_id == job_id).one_or_none()
        if existing is not None:  # the same job finishing twice must not write two results
            return {"analysis_id": str(existing.id)}
        equipment = session.get(Equipment, equipment_id)
        if equipment is None:
            raise JobFailed("the equipment was deleted while the analysis ran")
        row = Analysis(
            id=uuid.uuid4(),
            project_id=equipment.project_id,
            equipment_id=equipment.id,
            organisation_id=equipment.organisation_id,
            kind=kind,
            job_id=job_id,
            params=params,
            resolved=resolved_json,
            inputs=inputs,
            software_version=version,
            summary=summary,
            result_sha256=sha,
            result_size_bytes=size,
        )
        session.add(row)
        session.flush()
        from dmhub.auth.models import User
        from dmhub.jobs.models import Job

        job = session.get(Job, job_id)
        requester = session.get(User, job.requested_by_id) if job and job.requested_by_id else None
        audit.record(  # on behalf of who asked for it; where from is on the job.created event
            session,
            requester,
            "analysis.created",
            row,
            details={"kind": kind, "job_id": str(job_id), "worker": job.lease_owner if job else None},
            via="job",
        )
        return {"analysis_id": str(row.id)}

    return JobOutcome(summary=summary, blobs=[("result", sha)], commit=commit)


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


# --- jig correction applied to a spectrum (transfer and spectrum) ------------------------------------------

#: The six interface channels a jig correction Q applies to, in the order of Q's rows and columns.
INTERFACE_CHANNELS: tuple[tuple[str, str], ...] = (
    ("Fx", "force"),
    ("Fy", "force"),
    ("Fz", "force"),
    ("Mx", "torque"),
    ("My", "torque"),
    ("Mz", "torque"),
)


def cross_spectral_matrix(x: FloatArray, fs: float, kwargs: dict[str, Any]) -> NDArray[np.complex128]:
    """``S[i, j] = ⟨F_i F_j*⟩`` (n, n, n_freq) of the rows of ``x``: mean-averaged Welch cross-spectra
    (:func:`dmhub.science.spectra.csd_welch`, which gives ⟨F_i* F_j⟩) of each row against itself and the
    rows after it, the lower triangle by Hermitian symmetry: n (n + 1) channel FFTs instead of 2 n², and
    no (n, n, samples) copy of the signal."""
    n = x.shape[0]
    out: NDArray[np.complex128] | None = None
    for i in range(n):
        c = sci_spectra.csd_welch(x[i], x[i:], fs, **kwargs).csd  # (n - i, n_freq): ⟨F_i* F_j⟩, j ≥ i
        if out is None:
            out = np.empty((n, n, c.shape[-1]), dtype=np.complex128)
        out[i, i:] = np.conj(c)
        out[i + 1 :, i] = c[1:]
    assert out is not None
    return out


def apply_jig_to_psd(
    x: FloatArray,
    fs: float,
    kwargs: dict[str, Any],
    q: NDArray[np.complex128],
    mode: str,
    *,
    psd: sci_spectra.PsdResult | None = None,
) -> tuple[FloatArray, FloatArray]:
    """The PSDs (6, n_freq) of the six dynamometer outputs F₁ before and after the jig correction
    W = Q·F₁ (eq. 7.2.1.1-8): the application of Q shared by ``transfer`` (``jig.apply_to_recording_id``)
    and ``spectrum`` (``jig_correction_id``).

    ``x`` holds Fx, Fy, Fz, Mx, My, Mz in this order (the rows and columns of Q); ``q`` (n_freq, 6, 6) is Q
    on the PSD grid of ``kwargs`` (segment, nfft, overlap, window). ``mode``:

    * ``"matrix"``: S_WW = Q S_FF Qᴴ on the 6×6 cross-spectral matrix S_FF (mean-averaged,
      :func:`cross_spectral_matrix`); the corrected PSD is its diagonal, "before" the diagonal of S_FF;
    * ``"per-axis-gain"``: |Q_ii|² on each axis's PSD, applied as |Q_ii| on the narrowband RMS (the
      paddle-drive case, §10.4.3.3); "before" is ``psd`` (:func:`psd_welch` of ``x`` when not given).
    """
    df = fs / kwargs["nfft"]
    if mode == "matrix":
        s_ff = science("cross-spectral matrix", lambda: cross_spectral_matrix(x, fs, kwargs))

        def sandwich() -> NDArray[np.complex128]:
            qs = np.stack([sci_sensors.apply_jig_correction(q, s_ff[:, j, :]) for j in range(6)], axis=1)
            return np.stack(
                [sci_sensors.apply_jig_correction(q, np.conj(qs[j, :, :])) for j in range(6)], axis=1
            )

        qsqh = science("jig correction", sandwich)
        before = np.real(np.diagonal(s_ff, axis1=0, axis2=1)).T.copy()
        after = np.real(np.diagonal(qsqh, axis1=0, axis2=1)).T.copy()
        return before, after
    psd0 = psd if psd is not None else science("PSD", lambda: sci_spectra.psd_welch(x, fs, **kwargs))
    narrow0 = sci_spectra.narrowband_rms(psd0).rms
    gains = np.abs(np.diagonal(q, axis1=1, axis2=2))
    corrected = np.abs(science("jig correction", lambda: sci_sensors.apply_jig_correction(gains, narrow0)))
    return psd0.psd, corrected**2 / df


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


@dataclass
class SpectrumInputs:
    """The main recording, its channels and plan, and the checked background runs (``spectrum``, ``lines``)."""

    main: Resolved
    channels: tuple[str, ...]
    plan: Plan | None
    backgrounds: list[Resolved] = field(default_factory=list)
    jig: JigCorrectionInfo | None = None


def _spectrum_jig(
    session: Session,
    p: SpectrumParams,
    main: Resolved,
    channels: Sequence[str],
    plan: Plan | None,
    errors: FieldErrors,
) -> JigCorrectionInfo | None:
    """The stored jig correction of ``jig_correction_id``, checked against the spectrum: a correction of
    the recording's equipment (else the answer for one that does not exist), the six interface channels
    Fx … Mz (forces and torques) among those analysed, mean averaging for the matrix form, and at least
    one bin of the PSD grid within Q's frequency range."""
    assert p.jig_correction_id is not None
    loc: list[str | int] = ["jig_correction_id"]
    try:
        jig = resolve_jig_correction(session, p.jig_correction_id, main.equipment, loc)
    except ProblemError as exc:
        errors.items.extend(exc.errors or [])
        return None
    rec = main.recording
    names = [name for name, _ in INTERFACE_CHANNELS]
    absent = [n for n in names if n not in rec.channels]
    if absent:
        errors.add(
            loc,
            f"a jig correction applies to the six interface channels {', '.join(names)}; the recording has "
            f"no {', '.join(absent)} (derive its interface recording first)",
        )
        return jig
    for name, wanted in INTERFACE_CHANNELS:
        if rec.quantity_of(name) != wanted:
            errors.add(
                loc,
                f"channel {name!r} is {rec.quantity_of(name)} in {rec.unit_of(name)}, not a {wanted}: Q "
                "applies to the interface forces [N] and torques [N m]",
            )
    left_out = [n for n in names if n not in channels]
    if left_out:
        errors.add(
            ["channels"],
            f"the jig correction needs the six interface channels {', '.join(names)} analysed together; add "
            f"{', '.join(left_out)}",
        )
    if (p.jig_correction or "matrix") == "matrix" and p.average != "mean":
        errors.add(
            ["average"],
            f"the matrix jig correction uses the cross-spectral matrix of mean-averaged segments: average "
            f"must be 'mean' (not {p.average!r}), or use jig_correction 'per-axis-gain'",
        )
    if plan is not None and plan.spec is not None:
        freq = np.fft.rfftfreq(plan.spec.nfft, 1.0 / rec.fs_hz)
        if not np.any((freq >= jig.f_min_hz) & (freq <= jig.f_max_hz)):
            errors.add(
                loc,
                f"Q of {jig.name!r} covers {jig.f_min_hz:g}–{jig.f_max_hz:g} Hz, where the spectrum "
                f"(0–{freq[-1]:g} Hz, Δf = {rec.fs_hz / plan.spec.nfft:g} Hz) has no bin",
            )
    return jig


def _spectrum_inputs(
    session: Session, access: ProjectAccess | None, p: SpectrumParams, max_memory_bytes: int
) -> SpectrumInputs:
    errors = FieldErrors()
    main = resolve_recording(session, access, p.recording_id, ["recording_id"], spectra=True)
    rec = main.recording
    if rec.is_spectrum:
        return _measured_psd_inputs(p, main, errors)
    channels = check_channels(errors, rec, p.channels, ["channels"])
    plan = plan_or_error(
        errors,
        lambda: make_plan(
            p,
            main.equipment.kind,
            main.equipment.method,
            rec.fs_hz,
            rec.n_samples,
            max_memory_bytes=max_memory_bytes,
        ),
    )
    frequency_or_error(errors, "reference_hz", p.reference_hz, rec.fs_hz)
    backgrounds = _background_runs(session, access, p, main, channels, plan, errors)
    jig = None
    if p.jig_correction_id is not None:
        jig = _spectrum_jig(session, p, main, channels, plan, errors)
    if p.cross_spectra and p.jig_correction_id is not None:
        errors.add(
            ["cross_spectra"],
            "the cross-spectral matrix of a jig-corrected spectrum (S_W = conj(Q)·S_F·Qᵀ) is not computed yet; "
            "leave out jig_correction_id or cross_spectra",
        )
    if p.cross_spectra and p.average != "mean":
        errors.add(
            ["cross_spectra"],
            f"a cross-spectral matrix is a mean of segment products; average={p.average!r} does not define one "
            "(use average 'mean')",
        )
    errors.raise_if_any()
    return SpectrumInputs(main, channels, plan, backgrounds, jig)


# --- a measured PSD (a recording of kind spectrum) -------------------------------------------------------

#: Parameters of the Welch estimate and of what it needs time samples for: they do not apply to a PSD
#: imported as measured, and are refused when given (a silently ignored window or segment would be a
#: result that does not say what the request asked).
WELCH_ONLY_PARAMS = (
    "window",
    "resolution_hz",
    "segment_s",
    "segment_samples",
    "overlap",
    "nfft",
    "zero_pad_pow2",
    "remove_mean",
    "detrend_order",
    "highpass_hz",
    "lowpass_hz",
    "filter_order",
    "reference_hz",
    "jig_correction_id",
    "jig_correction",
    "snr_threshold_db",
)
MEASURED_PSD_RTOL = 1e-6
"""How closely the lines of a measured PSD must lie on the lattice k·Δf (relative to f_max)."""


def _measured_psd_inputs(p: SpectrumParams, main: Resolved, errors: FieldErrors) -> SpectrumInputs:
    """The checks of a spectrum analysis of a measured PSD: a PSD (not an auto spectrum or FRF) on a
    uniform grid of lines k·Δf, and none of the parameters that only a Welch estimate from time samples
    uses. ``phase`` (default true) is ignored: the result records that a measured PSD has none."""
    rec = main.recording
    info = rec.spectrum or {}
    kind = info.get("kind")
    loc: list[str | int] = ["recording_id"]
    if kind != "psd":
        what = {
            "autospectrum": "auto spectra",
            "cross_spectrum": "cross spectra",
            "spectrum": "amplitude spectra",
        }
        held = what.get(str(kind), "frequency response functions" if rec.kind == "frf" else f"{kind} spectra")
        errors.add(
            loc,
            f"recording {rec.id} holds measured {held}; the spectrum analysis takes time series or a measured "
            "PSD (export the spectra as PSDs in unit²/Hz: an auto spectrum's window noise bandwidth is not "
            "in the file, so it cannot be turned into a PSD here)",
        )
    elif not info.get("uniform", False):
        errors.add(
            loc,
            f"recording {rec.id} is a measured PSD on a non-uniform frequency grid; narrowband and "
            "cumulative RMS need equally spaced lines (export it on a uniform grid)",
        )
    else:
        df, f_min, f_max = float(info["df_hz"]), float(info["f_min_hz"]), float(info["f_max_hz"])
        if not (
            df > 0
            and abs(f_min / df - round(f_min / df)) * df <= MEASURED_PSD_RTOL * f_max
            and abs(f_max / df - round(f_max / df)) * df <= MEASURED_PSD_RTOL * f_max
        ):
            errors.add(
                loc,
                f"recording {rec.id}: the PSD's lines ({f_min:g}–{f_max:g} Hz, Δf = {df:g} Hz) are not at "
                "whole multiples of Δf, so they are not the bins of a spectrum estimate",
            )
    channels = check_channels(errors, rec, p.channels, ["channels"])
    for name in WELCH_ONLY_PARAMS:  # a value given is a request
        if name == "snr_threshold_db" and p.snr_threshold_db == SpectrumParams.model_fields[name].default:
            continue  # the default (6 dB) is in every stored request; it only acts with background runs
        if name in p.model_fields_set and getattr(p, name) is not None:
            errors.add(
                [name],
                f"{name} does not apply to recording {rec.id}: it is a PSD imported as measured, not "
                "estimated here from time samples; leave it out",
            )
    if p.average != "mean":
        errors.add(["average"], "a measured PSD is used as it is; average does not apply (leave it 'mean')")
    if p.cross_spectra:
        errors.add(
            ["cross_spectra"],
            f"recording {rec.id} is a measured PSD: it has no phase, so no cross spectra (analyse time series)",
        )
    if p.background_run_ids or p.use_linked_backgrounds:
        errors.add(
            ["background_run_ids"],
            "background comparison of a measured PSD is not supported yet; analyse it without backgrounds",
        )
    errors.raise_if_any()
    return SpectrumInputs(main, channels, None)


def run_measured_psd(ctx: JobContext, p: SpectrumParams, inputs: SpectrumInputs) -> JobOutcome:
    """The ``spectrum`` result of a measured PSD: the same arrays as from a Welch estimate (psd,
    narrowband_rms, amplitude) with no estimation — ``psd`` is the file's PSD in SI, narrowband RMS and
    cumulative RMS use its Δf, the amplitude is ``sqrt(c·PSD·Δf)`` (c = 2, 1 at DC and f_max: the 0-p
    amplitude of a line centred on a bin of a rectangular-window estimate — the file does not say which
    window its analyser used)."""
    from dmhub.ingest.spectra import read_spectrum

    main, channels = inputs.main, inputs.channels
    rec = main.recording
    check_inputs(ctx, [rec])
    ctx.progress(0.1, f"reading the measured PSD of {main.run.name}")
    try:
        spectrum = read_spectrum(ctx.blobs.path_for(rec.sha256))
    except (OSError, KeyError, ValueError) as exc:
        raise JobFailed(f"recording {rec.id}: its spectra cannot be read ({exc})") from None
    names = spectrum.channel_names
    rows = [names.index(c) for c in channels]
    measured = np.asarray(spectrum.values[rows], dtype=np.float64)
    base_units = tuple(spectrum.channels[i].base_unit for i in rows)
    df = spectrum.df_hz
    f_max = float(spectrum.freq_hz[-1])
    first = round(float(spectrum.freq_hz[0]) / df)
    nfft = round(2.0 * f_max / df)
    fs = nfft * df
    # The measured lines are bins first … first + n_freq − 1 of the one-sided grid of an nfft-point
    # estimate at fs = 2·f_max; the lines below the first (none for a PSD from 0 Hz) are zero power.
    full = np.zeros((len(rows), first + spectrum.n_freq), dtype=np.float64)
    full[:, first:] = measured
    grid = np.arange(first + spectrum.n_freq, dtype=np.float64) * df
    grid[first:] = spectrum.freq_hz
    psd_full = sci_spectra.PsdResult(
        freq_hz=grid,
        psd=full,
        df_hz=df,
        fs_hz=fs,
        window="rectangular",
        periodic=True,
        segment_samples=nfft,
        nfft=nfft,
        overlap=0.0,
        n_segments=1,
        average="mean",
        unit="",
        processing=("measured PSD imported",),
    )
    ctx.progress(0.4, "narrowband and cumulative RMS")
    narrow = science("narrowband RMS", lambda: sci_spectra.narrowband_rms(psd_full))
    amplitude = science("amplitude", lambda: sci_spectra.amplitude_from_psd(psd_full))
    total = science("cumulative RMS", lambda: sci_spectra.cumulative_rms(psd_full))
    keep = slice(first, None)
    freq = spectrum.freq_hz
    psd_units = tuple(psd_unit(u) for u in base_units)
    source = f"measured PSD imported from {spectrum.file} (UFF 58, function type {spectrum.function_type})"
    arrays = [
        Array("psd", measured, ("channel", "freq_hz"), psd_units, f"one-sided PSD: {source}, in SI"),
        Array(
            "narrowband_rms",
            narrow.rms[:, keep],
            ("channel", "freq_hz"),
            base_units,
            "sqrt(PSD·Δf) per bin [rms]",
        ),
        Array(
            "amplitude",
            amplitude.amplitude[:, keep],
            ("channel", "freq_hz"),
            base_units,
            "one-sided 0-p amplitude sqrt(c·PSD·Δf) of a bin-centred line (rectangular-window equivalent)",
        ),
    ]
    resolved = {
        "recording_id": str(rec.id),
        "run_id": str(main.run.id),
        "channels": list(channels),
        "source": source,
        "measured_psd": {
            "file": spectrum.file,
            "function_type": spectrum.function_type,
            "df_hz": df,
            "f_min_hz": float(freq[0]),
            "f_max_hz": f_max,
            "n_freq": spectrum.n_freq,
            "original_units": [spectrum.channels[i].original_unit for i in rows],
            "scale_to_si": [spectrum.channels[i].scale_to_si for i in rows],
        },
        "welch": "not applied: the PSD is used as measured (window, segments, preprocessing do not apply)",
        "phase": "not available: a measured PSD has no phase" if p.phase else None,
        "background_runs": [],
        "snr_threshold_db": None,
    }
    result = ResultData(
        "spectrum",
        channels,
        base_units,
        {"freq_hz": Axis("freq_hz", freq, "Hz", f"the lines of the {source}")},
        {"spectrum": Table("spectrum", tuple(arrays))},
        base_metadata(ctx, "spectrum", resolved),
    )
    per_channel = []
    cumulative = total.rms[:, keep]
    start = 1 if freq[0] == 0 and freq.size > 1 else 0
    for i, name in enumerate(channels):
        k = start + int(np.argmax(measured[i, start:]))
        per_channel.append(
            {
                "name": name,
                "unit": base_units[i],
                "psd_unit": psd_units[i],
                "rms_total": quantity(cumulative[i, -1], base_units[i]),
                "peak": {
                    "frequency_hz": freq[k],
                    "psd": quantity(measured[i, k], psd_units[i]),
                    "narrowband_rms": quantity(narrow.rms[i, first + k], base_units[i]),
                    "amplitude": quantity(amplitude.amplitude[i, first + k], base_units[i]),
                },
            }
        )
    summary = {
        "kind": "spectrum",
        "run": main.run.name,
        "source": "measured_psd",
        "grid": {
            "fs_hz": fs,
            "df_hz": df,
            "segment_samples": None,
            "segment_s": 1.0 / df,
            "nfft": nfft,
            "n_segments": None,
            "window": None,
            "overlap": None,
            "average": None,
            "normalised_random_error": None,
        },
        "channels": per_channel,
        "backgrounds": 0,
        "snr_threshold_db": None,
    }
    return finish(ctx, "spectrum", main.equipment.id, result, resolved, summary)


def prepare_spectrum(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    inputs = _spectrum_inputs(session, access, cast(SpectrumParams, params), settings.job_max_memory_bytes)
    refs = unique_refs([inputs.main.recording, *(b.recording for b in inputs.backgrounds)])
    if inputs.jig is not None:
        refs = (*refs, jig_ref(inputs.jig))
    return scope_of(inputs.main), refs


@dataclass(frozen=True)
class SpectrumJig:
    """A stored Q on a spectrum's PSD grid (:func:`dmhub.measurements.jig.interpolate_q`): the rows of the
    six interface channels among the analysed ones, Q (identity outside its range) and the bins within
    its range."""

    info: JigCorrectionInfo
    mode: str
    rows: tuple[int, ...]
    q: NDArray[np.complex128]
    inside: NDArray[np.bool_]
    fs_hz: float
    kwargs: dict[str, Any]

    def correct(self, x: FloatArray, psd: sci_spectra.PsdResult) -> sci_spectra.PsdResult:
        """``psd`` (of the analysed channels, samples ``x``) with the interface rows replaced by the PSD of
        W = Q·F₁ (:func:`apply_jig_to_psd`) at the bins within Q's range; the other bins and channels keep
        their values. A matrix-corrected PSD that rounding leaves below zero is clipped to zero."""
        rows = list(self.rows)
        before = psd.psd[rows]
        _, after = apply_jig_to_psd(
            np.asarray(x)[rows], self.fs_hz, self.kwargs, self.q, self.mode, psd=replace(psd, psd=before)
        )
        out = psd.psd.copy()
        out[rows] = np.where(self.inside, np.maximum(after, 0.0), before)
        return replace(psd, psd=out, processing=(*psd.processing, f"jig correction ({self.mode})"))

    def flags(self, n_channels: int) -> NDArray[np.bool_]:
        """(channels, n_freq): whether each bin of each channel is corrected."""
        out = np.zeros((n_channels, self.inside.size), dtype=bool)
        out[list(self.rows)] = self.inside
        return out


def spectrum_jig(
    ctx: JobContext,
    jig: JigCorrectionInfo,
    p: SpectrumParams,
    channels: Sequence[str],
    fs: float,
    spec: ResolvedSpectral,
    freq_hz: FloatArray,
) -> SpectrumJig:
    """Read the stored Q (the blob the job was requested with) and put it on the PSD grid."""
    try:
        freq_q, q = read_q(ctx.blobs.path_for(jig.q_sha256))
    except (OSError, KeyError, ValueError) as exc:
        raise JobFailed(f"jig correction {jig.id} ({jig.name!r}): its Q cannot be read ({exc})") from None
    q_on, inside = interpolate_q(freq_q, q, freq_hz)
    rows = tuple(channels.index(name) for name, _ in INTERFACE_CHANNELS)
    return SpectrumJig(jig, p.jig_correction or "matrix", rows, q_on, inside, fs, spec.kwargs())


def _jig_summary(sj: SpectrumJig, plan: Plan, freq_hz: FloatArray) -> dict[str, Any]:
    """The bins corrected and whether they cover the equipment kind's band of interest (``band_hz`` of
    the defaults; an open end is the grid's end, DC excluded)."""
    lo, hi = plan.defaults.band_hz
    band = (freq_hz > 0) if lo is None else (freq_hz >= lo)
    if hi is not None:
        band &= freq_hz <= hi
    corrected = freq_hz[sj.inside]
    return {
        "id": str(sj.info.id),
        "name": sj.info.name,
        "mode": sj.mode,
        "q_range_hz": [sj.info.f_min_hz, sj.info.f_max_hz],
        "corrected_bins": int(sj.inside.sum()),
        "uncorrected_bins": int((~sj.inside).sum()),
        "corrected_band_hz": [float(corrected[0]), float(corrected[-1])] if corrected.size else None,
        "band_of_interest_hz": [lo, hi],
        "band_of_interest_covered": bool(np.all(sj.inside[band])),
    }


def run_spectrum(ctx: JobContext) -> JobOutcome:
    p = SpectrumParams.model_validate(ctx.params)
    with ctx.database.session() as session:
        inputs: SpectrumInputs = in_job(
            lambda: _spectrum_inputs(session, None, p, ctx.settings.job_max_memory_bytes)
        )
    if inputs.main.recording.is_spectrum:
        return run_measured_psd(ctx, p, inputs)
    main, channels, plan = inputs.main, inputs.channels, inputs.plan
    assert plan is not None and plan.spec is not None
    rec = main.recording
    check_inputs(ctx, [rec, *(b.recording for b in inputs.backgrounds)])
    if inputs.jig is not None:
        check_jig_input(ctx, inputs.jig)
    fs = rec.fs_hz
    units = tuple(rec.unit_of(c) for c in channels)
    spec = plan.spec
    kwargs = spec.kwargs()
    ctx.progress(0.05, f"reading {len(channels)} channel(s) of {main.run.name}")
    # only the PSD and phase needed: a large recording is streamed from its mapped chunks (x is then None)
    stream = inputs.jig is None and not p.cross_spectra
    src = science(
        "preprocessing", lambda: spectrum_source(ctx.blobs, rec, channels, fs, plan.pre, stream=stream)
    )
    x = src.x
    ctx.progress(0.3, "PSD")
    psd = science("PSD", lambda: source_psd(src, average=spec.average, kwargs=kwargs))
    uncorrected: sci_spectra.PsdResult | None = None
    sj: SpectrumJig | None = None
    if inputs.jig is not None:
        ctx.progress(0.4, f"jig correction {inputs.jig.name}")
        sj = spectrum_jig(ctx, inputs.jig, p, channels, fs, spec, psd.freq_hz)
        assert x is not None  # never streamed with a jig correction
        uncorrected, psd = psd, sj.correct(x, psd)
    narrow = sci_spectra.narrowband_rms(psd)
    amplitude = sci_spectra.amplitude_from_psd(psd)
    total = sci_spectra.cumulative_rms(psd)
    phase = None
    if p.phase:
        ctx.progress(0.5, "phase spectrum")
        of_x = uncorrected if uncorrected is not None else psd  # the PSD's own bins: not computed again
        phase = science("phase", lambda: source_phase(src, of_x, reference_hz=p.reference_hz, kwargs=kwargs))
    matrix = None
    if p.cross_spectra:
        ctx.progress(0.55, "cross-spectral matrix")
        matrix = science(
            "cross-spectral matrix",
            lambda: sci_cross.cross_spectral_matrix(src.x, fs, channels=channels, units=units, **kwargs),
        )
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
            progress_from=0.6,
            progress_span=0.3,
            correct=sj.correct if sj is not None else None,
        )

    psd_units = tuple(psd_unit(u) for u in units)
    psd_text = "one-sided PSD (eq. 6.3.1.1-9, App. VI.2)"
    if sj is not None:
        psd_text += " of W = Q·F₁ where jig_corrected (the stored jig correction), else of F₁"
    arrays = [
        Array("psd", psd.psd, ("channel", "freq_hz"), psd_units, psd_text),
        Array("narrowband_rms", narrow.rms, ("channel", "freq_hz"), units, "sqrt(PSD·Δf) per bin [rms]"),
        Array(
            "amplitude",
            amplitude.amplitude,
            ("channel", "freq_hz"),
            units,
            "one-sided 0-p amplitude, coherent-gain corrected",
        ),
    ]
    if phase is not None:
        arrays.append(
            Array(
                "phase_rad",
                phase.phase_rad,
                ("channel", "freq_hz"),
                "rad",
                "phase relative to the reference bin (eq. 6.3.1.1-6)"
                + (" of the uncorrected outputs F₁" if sj is not None else ""),
            )
        )
    if comparison is not None:
        arrays += [
            Array(
                "background_psd",
                comparison.background_psd,
                ("channel", "freq_hz"),
                psd_units,
                "per-bin maximum of the background runs",
            ),
            Array("snr_db", comparison.snr_db, ("channel", "freq_hz"), "dB", "10·log10(PSD / background)"),
            Array(
                "assessable", comparison.assessable, ("channel", "freq_hz"), "", "S/N at least the threshold"
            ),
            Array(
                "background_source",
                comparison.background_source,
                ("channel", "freq_hz"),
                "",
                "index of the background run giving the maximum",
            ),
        ]
    if sj is not None and uncorrected is not None:
        arrays += [
            Array(
                "psd_uncorrected",
                uncorrected.psd,
                ("channel", "freq_hz"),
                psd_units,
                "one-sided PSD of the dynamometer outputs F₁ before the jig correction",
            ),
            Array(
                "jig_corrected",
                sj.flags(len(channels)),
                ("channel", "freq_hz"),
                "",
                "the bin is corrected with Q (an interface channel, within Q's frequency range)",
            ),
        ]
    resolved = {
        "recording_id": str(rec.id),
        "run_id": str(main.run.id),
        "channels": list(channels),
        "fs_hz": fs,
        "n_samples": rec.n_samples,
        **plan.as_dict(fs),
        **background_resolved(inputs.backgrounds, p),
    }
    if sj is not None:
        resolved["jig_correction"] = {
            "id": str(sj.info.id),
            "name": sj.info.name,
            "q_sha256": sj.info.q_sha256,
            "mode": sj.mode,
            "channels": [name for name, _ in INTERFACE_CHANNELS],
            "q_range_hz": [sj.info.f_min_hz, sj.info.f_max_hz],
            "interpolation": "linear in the real and imaginary parts of Q, within Q's range only",
            "outside_q_range": "left uncorrected (jig_corrected false)",
            "backgrounds": "corrected as the operating PSD" if inputs.backgrounds else None,
            "phase": "of the uncorrected outputs" if p.phase else None,
        }
    tables = {"spectrum": Table("spectrum", tuple(arrays))}
    if matrix is not None:
        tables[CROSS_SPECTRA_TABLE] = cross_spectra_table(matrix)
        resolved["cross_spectra"] = {
            "convention": "S_ij = one-sided <X_i* X_j> / (fs Σw²), unit_i·unit_j/Hz (eq. VI.1.3-10)",
            "grid": "the PSD's segment grid; diagonal = psd",
        }
    result = ResultData(
        "spectrum",
        channels,
        units,
        {"freq_hz": freq_axis(psd.freq_hz)},
        tables,
        base_metadata(ctx, "spectrum", resolved),
    )
    per_channel = []
    first = 1 if psd.freq_hz.size > 1 else 0
    uncorrected_total = sci_spectra.cumulative_rms(uncorrected) if uncorrected is not None else None
    for i, name in enumerate(channels):
        k = first + int(np.argmax(psd.psd[i, first:]))
        entry: dict[str, Any] = {
            "name": name,
            "unit": units[i],
            "psd_unit": psd_units[i],
            "rms_total": quantity(total.rms[i, -1], units[i]),
            "peak": {
                "frequency_hz": psd.freq_hz[k],
                "psd": quantity(psd.psd[i, k], psd_units[i]),
                "narrowband_rms": quantity(narrow.rms[i, k], units[i]),
                "amplitude": quantity(amplitude.amplitude[i, k], units[i]),
            },
        }
        if phase is not None:
            entry["phase_reference_hz"] = phase.reference_hz[i]
        if comparison is not None:
            entry["assessable_fraction"] = comparison.assessable_fraction[i]
        if uncorrected_total is not None:
            entry["rms_total_uncorrected"] = quantity(uncorrected_total.rms[i, -1], units[i])
        per_channel.append(entry)
    summary = {
        "kind": "spectrum",
        "run": main.run.name,
        "grid": grid_summary(psd),
        "channels": per_channel,
        "backgrounds": len(inputs.backgrounds),
        "snr_threshold_db": resolved["snr_threshold_db"],
    }
    if sj is not None:
        summary["jig_correction"] = _jig_summary(sj, plan, psd.freq_hz)
    if matrix is not None:
        summary["cross_spectra"] = {"channels": list(channels), "n_freq": int(matrix.freq_hz.size)}
    return finish(ctx, "spectrum", main.equipment.id, result, resolved, summary)


#: The table of a spectrum result that holds the cross-spectral matrix (``cross_spectra: true``).
CROSS_SPECTRA_TABLE = "cross_spectra"


def cross_spectra_table(matrix: sci_cross.CrossSpectralMatrix) -> Table:
    """``csd`` (freq_hz, channel_i, channel_j) complex, ``S_ij = ⟨X_i*·X_j⟩`` in unit_i·unit_j/Hz."""
    units = [[f"{a}·{b}/Hz" if a != b else psd_unit(a) for b in matrix.units] for a in matrix.units]
    return Table(
        CROSS_SPECTRA_TABLE,
        (
            Array(
                "csd",
                matrix.csd,
                ("freq_hz", "channel_i", "channel_j"),
                json.dumps(units, ensure_ascii=False),
                "one-sided cross-spectral matrix S_ij = <X_i* X_j> (eq. VI.1.3-10); unit: [i][j] JSON",
            ),
        ),
    )


def cross_spectra_of(result: ResultData) -> sci_cross.CrossSpectralMatrix | None:
    """The cross-spectral matrix stored in a spectrum result, or None."""
    table = result.tables.get(CROSS_SPECTRA_TABLE)
    if table is None:
        return None
    freq = np.asarray(result.axes["freq_hz"].values, dtype=np.float64)
    grid = result.metadata.get("resolved", {}).get("grid") or {}
    df = float(freq[1] - freq[0]) if freq.size > 1 else float(grid.get("df_hz") or 0.0)
    return sci_cross.CrossSpectralMatrix(
        freq_hz=freq,
        csd=np.asarray(table.array("csd").data, dtype=np.complex128),
        channels=tuple(result.channels),
        units=tuple(result.channel_units),
        df_hz=df,
        n_averaged=0,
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
    channels = check_channels(errors, rec, p.channels, ["channels"])
    plan = plan_or_error(
        errors,
        lambda: make_plan(
            p,
            main.equipment.kind,
            main.equipment.method,
            rec.fs_hz,
            rec.n_samples,
            max_memory_bytes=None,
            spectral=False,
            preprocessing_defaults=False,
        ),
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


def prepare_statistics(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    inputs = _statistics_inputs(
        session, access, cast(StatisticsParams, params), settings.job_max_memory_bytes
    )
    return scope_of(inputs.main), (ref(inputs.main.recording),)


def run_statistics(ctx: JobContext) -> JobOutcome:
    p = StatisticsParams.model_validate(ctx.params)
    with ctx.database.session() as session:
        inputs: RecordingInputs = in_job(
            lambda: _statistics_inputs(session, None, p, ctx.settings.job_max_memory_bytes)
        )
    main, channels, plan = inputs.main, inputs.channels, inputs.plan
    assert plan is not None
    rec = main.recording
    check_inputs(ctx, [rec])
    fs = rec.fs_hz
    units = tuple(rec.unit_of(c) for c in channels)
    ctx.progress(0.05, "reading")
    x = science("preprocessing", lambda: load(ctx.blobs, rec, channels, fs, plan.pre))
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
    resolved = {
        "recording_id": str(rec.id),
        "run_id": str(main.run.id),
        "channels": list(channels),
        "fs_hz": fs,
        "n_samples": rec.n_samples,
        **plan.as_dict(fs),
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


# --- waterfall ----------------------------------------------------------------------------------------------


@dataclass
class WaterfallInputs:
    runs: list[Resolved]
    channels: tuple[str, ...]
    plan: Plan | None


def _waterfall_inputs(
    session: Session, access: ProjectAccess | None, p: WaterfallParams, max_memory_bytes: int
) -> WaterfallInputs:
    errors = FieldErrors()
    runs: list[Resolved] = []
    if p.run_ids is not None:
        seen: set[uuid.UUID] = set()
        resolved_runs = resolve_runs(session, access, p.run_ids)
        for i, run_id in enumerate(p.run_ids):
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
            if r.run.speed_rad_s is None:
                errors.add(
                    loc,
                    f"run {r.run.name!r} has no speed in its condition (speed_rpm); a waterfall stacks runs by speed",
                )
                continue
            if p.tach_channel is not None and p.tach_channel not in r.recording.channels:
                errors.add(
                    ["tach_channel"],
                    f"run {r.run.name!r} has no channel {p.tach_channel!r} (the tach for the phases); it has "
                    f"{', '.join(r.recording.channels)}",
                )
                continue
            runs.append(r)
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


def prepare_waterfall(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    inputs = _waterfall_inputs(session, access, cast(WaterfallParams, params), settings.job_max_memory_bytes)
    return scope_of(inputs.runs[0]), unique_refs([r.recording for r in inputs.runs])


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


def run_waterfall(ctx: JobContext) -> JobOutcome:
    p = WaterfallParams.model_validate(ctx.params)
    with ctx.database.session() as session:
        inputs: WaterfallInputs = in_job(
            lambda: _waterfall_inputs(session, None, p, ctx.settings.job_max_memory_bytes)
        )
    runs, channels, plan = inputs.runs, inputs.channels, inputs.plan
    assert plan is not None and plan.spec is not None
    spec = plan.spec
    check_inputs(ctx, [r.recording for r in runs])
    first = runs[0]
    fs = first.recording.fs_hz
    units = tuple(first.recording.unit_of(c) for c in channels)
    kwargs = spec.kwargs()
    phase_table: HarmonicPhaseTable | None = None
    if p.run_ids is not None:
        speeds = [abs(float(r.run.speed_rad_s)) for r in runs]  # type: ignore[arg-type]
        order = [int(i) for i in np.argsort(np.asarray(speeds), kind="stable")]
        loaders = [partial(load, ctx.blobs, r.recording, channels, fs, plan.pre) for r in runs]

        def before_each(i: int, position: int) -> None:
            ctx.progress(
                0.02 + 0.9 * position / len(runs), f"run {position + 1} of {len(runs)}: {runs[i].run.name}"
            )

        fits: dict[int, sci_lines.HarmonicPhases | str] = {}

        def phased(i: int, lazy: LazySignal) -> FloatArray:
            data = np.asarray(lazy)
            if p.phases:  # on the samples the PSD is computed from, before the buffer is reused
                fits[i] = run_harmonic_phases(ctx, p, runs[i], data, fs, speeds[i], kwargs)
            return data

        with Prefetcher(loaders, order, before_each) as prefetch:
            pairs = [
                (
                    speeds[i],
                    LazySignal(
                        (len(channels), r.recording.n_samples),
                        partial(phased, i, prefetch.lazy(i, (len(channels), r.recording.n_samples))),
                    ),
                )
                for i, r in enumerate(runs)
            ]
            wf = science(
                "waterfall",
                lambda: sci_timefreq.waterfall_from_runs(
                    pairs, fs, speed_unit="rad/s", average=spec.average, **kwargs
                ),  # type: ignore[arg-type]
            )
        row_source = np.array([str(runs[int(i)].run.id) for i in wf.source_index], dtype=object).astype(str)
        row_names = [runs[int(i)].run.name for i in wf.source_index]
        if p.phases:
            phase_table = harmonic_phase_table(p, [fits[int(i)] for i in wf.source_index], len(channels))
    else:
        rec = first.recording
        ctx.progress(0.05, "reading")
        x = science("preprocessing", lambda: load(ctx.blobs, rec, channels, fs, plan.pre))
        width = p.speed_bin_width_rpm / RPM_PER_RAD_S
        if p.speed_channel is not None:
            speed = np.abs(read_channels(ctx.blobs, rec, [p.speed_channel])[0])
            ctx.progress(0.3, "speed-binned waterfall")
            wf = science(
                "waterfall",
                lambda: sci_timefreq.speed_binned_waterfall(
                    x, fs, speed_rad_s=speed, speed_bin_width_rad_s=width, **kwargs
                ),
            )
        else:
            tach = read_channels(ctx.blobs, rec, [p.tach_channel])[0]  # type: ignore[list-item]
            pulses = tach_pulse_times(tach, fs, p.tach_threshold)
            if pulses.size < 3:
                raise JobFailed(
                    f"the tach channel {p.tach_channel!r} has {pulses.size} pulse edge(s); at least 3 are needed (check tach_threshold)"
                )
            ctx.progress(0.3, "speed-binned waterfall")
            wf = science(
                "waterfall",
                lambda: sci_timefreq.speed_binned_waterfall(
                    x,
                    fs,
                    pulse_times_s=pulses,
                    pulses_per_rev=p.pulses_per_rev,
                    speed_bin_width_rad_s=width,
                    **kwargs,
                ),
            )
        row_source = np.array([f"bin {int(i)}" for i in wf.source_index], dtype=object).astype(str)
        row_names = list(row_source)
    orders = waterfall_orders(p, first.equipment.kind, first.equipment.properties_si)
    lines = sci_timefreq.order_lines(wf.speed_rad_s, orders)
    psd_units = tuple(psd_unit(u) for u in units)
    axes = {
        "speed_rad_s": Axis("speed_rad_s", wf.speed_rad_s, "rad/s", "speed of each row"),
        "freq_hz": freq_axis(wf.freq_hz),
        "order": Axis("order", lines.orders, "1", "order h of each order line (f = h·Ω/2π)"),
    }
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
                    units,
                    "sqrt(PSD·Δf) [rms]",
                ),
            ),
        ),
        "rows": Table(
            "rows",
            (
                Array("speed_rpm", wf.speed_rpm, ("speed_rad_s",), "rpm", "speed of each row"),
                Array("n_segments", wf.n_segments, ("speed_rad_s",), "", "segments averaged"),
                Array(
                    "source", row_source, ("speed_rad_s",), "", "run id (constant-speed runs) or speed bin"
                ),
            ),
        ),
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
    phase_summary = None
    if phase_table is not None:
        axes["harmonic"] = Axis(
            "harmonic", phase_table.orders.astype(np.float64), "1", "integer order h of the phase fits"
        )
        tables["harmonic_phases"] = phase_table.table(units)
        tables["rows"] = Table(
            "rows",
            (
                *tables["rows"].arrays,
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
            ),
        )
        phase_summary = phase_table.summary()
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
                "psd_unit": psd_units[i],
                "max_narrowband_rms": {
                    **quantity(nb[row, col], units[i]),
                    "speed_rpm": wf.speed_rpm[row],
                    "frequency_hz": wf.freq_hz[col],
                },
            }
        )
    summary = {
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
    if phase_summary is not None:
        summary["harmonic_phases"] = phase_summary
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
    channels = check_channels(errors, rec, p.channels, ["channels"])
    plan = plan_or_error(
        errors,
        lambda: make_plan(
            p,
            main.equipment.kind,
            main.equipment.method,
            rec.fs_hz,
            rec.n_samples,
            max_memory_bytes=max_memory_bytes,
        ),
    )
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


def prepare_spectrogram(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    inputs = _spectrogram_inputs(
        session, access, cast(SpectrogramParams, params), settings.job_max_memory_bytes
    )
    return scope_of(inputs.main), (ref(inputs.main.recording),)


def run_spectrogram(ctx: JobContext) -> JobOutcome:
    p = SpectrogramParams.model_validate(ctx.params)
    with ctx.database.session() as session:
        inputs: RecordingInputs = in_job(
            lambda: _spectrogram_inputs(session, None, p, ctx.settings.job_max_memory_bytes)
        )
    main, channels, plan = inputs.main, inputs.channels, inputs.plan
    assert plan is not None and plan.spec is not None
    rec = main.recording
    check_inputs(ctx, [rec])
    fs = rec.fs_hz
    units = tuple(rec.unit_of(c) for c in channels)
    ctx.progress(0.05, "reading")
    x = science("preprocessing", lambda: load(ctx.blobs, rec, channels, fs, plan.pre))
    ctx.progress(0.3, "STFT")
    sg = science("spectrogram", partial(sci_timefreq.spectrogram, x, fs, **plan.spec.kwargs()))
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
    resolved = {
        "recording_id": str(rec.id),
        "run_id": str(main.run.id),
        "channels": list(channels),
        "fs_hz": fs,
        "n_samples": rec.n_samples,
        **plan.as_dict(fs),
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


# --- lines --------------------------------------------------------------------------------------------------


def _lines_inputs(
    session: Session, access: ProjectAccess | None, p: LinesParams, max_memory_bytes: int
) -> SpectrumInputs:
    errors = FieldErrors()
    main = resolve_recording(session, access, p.recording_id, ["recording_id"])
    rec = main.recording
    channels = check_channels(errors, rec, p.channels, ["channels"])
    plan = plan_or_error(
        errors,
        lambda: make_plan(
            p,
            main.equipment.kind,
            main.equipment.method,
            rec.fs_hz,
            rec.n_samples,
            max_memory_bytes=max_memory_bytes,
        ),
    )
    frequency_or_error(errors, "f_max_hz", p.f_max_hz, rec.fs_hz)
    frequency_or_error(errors, "f_min_hz", p.f_min_hz, rec.fs_hz)
    if p.f_min_hz is not None and p.f_max_hz is not None and p.f_min_hz >= p.f_max_hz:
        errors.add(["f_min_hz"], f"f_min_hz={p.f_min_hz:g} must be below f_max_hz={p.f_max_hz:g}")
    backgrounds = _background_runs(session, access, p, main, channels, plan, errors)
    errors.raise_if_any()
    return SpectrumInputs(main, channels, plan, backgrounds)


def prepare_lines(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    inputs = _lines_inputs(session, access, cast(LinesParams, params), settings.job_max_memory_bytes)
    return scope_of(inputs.main), unique_refs(
        [inputs.main.recording, *(b.recording for b in inputs.backgrounds)]
    )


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


def run_lines(ctx: JobContext) -> JobOutcome:
    p = LinesParams.model_validate(ctx.params)
    with ctx.database.session() as session:
        inputs: SpectrumInputs = in_job(
            lambda: _lines_inputs(session, None, p, ctx.settings.job_max_memory_bytes)
        )
    main, channels, plan = inputs.main, inputs.channels, inputs.plan
    assert plan is not None and plan.spec is not None
    rec = main.recording
    check_inputs(ctx, [rec, *(b.recording for b in inputs.backgrounds)])
    fs = rec.fs_hz
    units = tuple(rec.unit_of(c) for c in channels)
    ctx.progress(0.05, "reading")
    x = science("preprocessing", lambda: load(ctx.blobs, rec, channels, fs, plan.pre))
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
    per_channel = []
    for i, name in enumerate(channels):
        table = extraction.table(i)
        listed = []
        for line in table.lines:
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
                snr_rows.append(snr)
                assessable_rows.append(ok)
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
    resolved = {
        "recording_id": str(rec.id),
        "run_id": str(main.run.id),
        "channels": list(channels),
        "fs_hz": fs,
        "n_samples": rec.n_samples,
        **plan.as_dict(fs),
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
        {"freq_hz": freq_axis(psd.freq_hz)},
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


def prepare_transfer(
    session: Session, access: ProjectAccess, params: pydantic.BaseModel, settings: Settings
) -> tuple[JobScope, tuple[InputRef, ...]]:
    inputs = _transfer_inputs(session, access, cast(TransferParams, params), settings.job_max_memory_bytes)
    recs = [
        r.recording
        for r in ([inputs.main] if inputs.main else [])
        + inputs.excitations
        + ([inputs.operating] if inputs.operating else [])
    ]
    return scope_of(inputs.first), unique_refs(recs)


def run_transfer(ctx: JobContext) -> JobOutcome:
    p = TransferParams.model_validate(ctx.params)
    with ctx.database.session() as session:
        inputs: TransferInputs = in_job(
            lambda: _transfer_inputs(session, None, p, ctx.settings.job_max_memory_bytes)
        )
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
        axes["excitation"] = Axis(
            "excitation", np.array(excitation, dtype=object).astype(str), "", "excitation (input) channel"
        )
        same = len(set(ex_units)) == 1
        h1_units = tuple(ratio_unit(u, ex_units[0]) if same else f"{u}/(excitation unit)" for u in units)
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
        labels = [f"p{k}{a}" for k in range(len(jig.points_m)) for a in AXES]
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
            psd_before, psd_after = apply_jig_to_psd(xo, fs, kwargs, correction.q, jig.correction)
            psd_units = tuple(psd_unit(u) for u in units)
            tables["corrected"] = Table(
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
    axes["freq_hz"] = freq_axis(freq)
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


# --- registration -------------------------------------------------------------------------------------------

KINDS = (
    JobKind(
        "spectrum",
        SpectrumParams,
        prepare_spectrum,
        run_spectrum,
        "PSD, narrowband RMS, amplitude and phase per channel, with background S/N",
    ),
    JobKind(
        "statistics",
        StatisticsParams,
        prepare_statistics,
        run_statistics,
        "table 6.3.4-1 per channel, whole record and moving window",
    ),
    JobKind(
        "waterfall",
        WaterfallParams,
        prepare_waterfall,
        run_waterfall,
        "spectra against speed with order lines",
    ),
    JobKind(
        "spectrogram", SpectrogramParams, prepare_spectrogram, run_spectrogram, "STFT as a one-sided PSD"
    ),
    JobKind("lines", LinesParams, prepare_lines, run_lines, "the labelled line table per channel"),
    JobKind(
        "transfer",
        TransferParams,
        prepare_transfer,
        run_transfer,
        "H1 FRFs and coherence; jig correction Q = S·R#",
    ),
)
for _kind in KINDS:
    register(_kind)
