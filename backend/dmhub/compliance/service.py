"""Compliance: resolving what is judged against what, checking that the quantities match, computing the
per-axis verdicts with :mod:`dmhub.science.compliance`, and reading results back.

What is judged, per envelope line and axis:

* a ``spectrum`` analysis: the PSD or the narrowband RMS ``sqrt(PSD·Δf)`` on the analysis's own bins (Δf
  of the estimate) — the envelope's quantity when ``measured_quantity="auto"`` — with the bins whose S/N
  against the background runs is below the analysis's threshold marked not assessable (the ``assessable``
  mask of the analysis), and the background in the same quantity for the figure;
* a ``lines`` analysis: the line table's band-power rms, with the lines whose S/N at their peak bin is
  below the analysis's threshold marked not assessable (the line table's ``assessable`` column, when the
  analysis was computed against background runs; otherwise every line is assessable);
* a model version: its representation of the axis evaluated in the envelope's quantity (at ``speed_rpm``
  when it depends on speed) — a model has no background, every point is assessable;
* a speed-dependent model version (harmonic model, analytical wheel model, speed spectrum) without
  ``speed_rpm``: judged at every speed of ``speed_range_rpm`` or, by default, of the model's own range
  (the intersection of its speed-dependent axes' ranges; a harmonic table without one takes the version's
  conditions of use) on the grid of :mod:`dmhub.science.speed_compliance` — margin against speed, the
  worst speed, frequency and axis; the per-axis report is the one at that axis's worst speed.

Flight model vs model: the measurement and the model (evaluated in the measurement's quantity on its grid,
or as lines matched by frequency) compared with :func:`~dmhub.science.compliance.compare_with_model`.
"""

from __future__ import annotations

import math
import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from sqlalchemy.orm import Session

from dmhub.analyses.dependencies import visible_analysis
from dmhub.analyses.models import Analysis
from dmhub.analyses.results import ResultData
from dmhub.analyses.service import result_data
from dmhub.compliance.models import ComplianceResult
from dmhub.compliance.schemas import ComplianceParams
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobStore
from dmhub.disturbance_models.dependencies import visible_version
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.disturbance_models.service import problem_at
from dmhub.jobs.results import list_rows, visible_rows
from dmhub.measurements.models import Run
from dmhub.projects.access import ProjectAccess
from dmhub.requirements.dependencies import visible_requirement_set
from dmhub.requirements.models import RequirementSet
from dmhub.requirements.service import requirement_hash, requirement_of
from dmhub.science.compliance import (
    AxisCompliance,
    ComplianceReport,
    ModelComparison,
    check_lines,
    check_representation,
    check_spectrum,
    compare_with_model,
)
from dmhub.science.envelope import AxisEnvelope, EnvelopeLine, Requirement
from dmhub.science.representations import (
    EvaluatedLines,
    EvaluatedSpectrum,
    Representation,
    SpectralQuantity,
    convert_spectrum,
    representation_from_dict,
)
from dmhub.science.speed_compliance import (
    SpeedRangeReport,
    is_speed_dependent,
    judge_line_over_speed,
    model_speed_range,
)
from dmhub.science.units import RAD_S_PER_RPM

PARAMS = ("body", "params")


def _at(*loc: str | int) -> list[str | int]:
    return [*PARAMS, *loc]


# --- resolving -------------------------------------------------------------------------------------------


@dataclass
class Subject:
    """What is judged: a measured analysis, or a model version."""

    kind: str  # "analysis" | "model_version"
    id: uuid.UUID
    sha256: str
    equipment_id: uuid.UUID
    organisation_id: uuid.UUID
    analysis: Analysis | None = None
    version: ModelVersion | None = None
    model: DisturbanceModel | None = None


@dataclass
class Resolved:
    requirement_set: RequirementSet
    requirement: Requirement
    lines: list[EnvelopeLine]
    subject: Subject
    compare: Subject | None
    speed_rad_s: float | None
    run_speed_rad_s: float | None = None
    notes: list[str] = field(default_factory=list)
    speed_range_rad_s: tuple[float, float] | None = None
    speed_range_source: str | None = None


def _model_subject(
    session: Session, access: ProjectAccess | None, version_id: uuid.UUID, loc: list[str | int]
) -> Subject:
    if access is not None:
        found = visible_version(session, version_id, access)
    else:
        version = session.get(ModelVersion, version_id)
        model = session.get(DisturbanceModel, version.model_id) if version is not None else None
        found = (version, model) if version is not None and model is not None else None
    if found is None:
        raise problem_at(loc, f"there is no model version {version_id} in this project")
    version, model = found
    return Subject(
        "model_version",
        version.id,
        version.content_sha256,
        model.equipment_id,
        model.organisation_id,
        version=version,
        model=model,
    )


def resolve(session: Session, access: ProjectAccess | None, p: ComplianceParams) -> Resolved:
    """Find and permission-check everything the job reads (422 naming the parameter otherwise).
    ``access`` is None inside the job (the request already checked visibility)."""
    row = (
        visible_requirement_set(session, p.requirement_set_id, access)
        if access is not None
        else session.get(RequirementSet, p.requirement_set_id)
    )
    if row is None:
        raise problem_at(
            _at("requirement_set_id"), f"there is no requirement set {p.requirement_set_id} in this project"
        )
    requirement = requirement_of(row)
    if p.lines is None:
        lines = list(requirement.lines)
    else:
        unknown = [n for n in p.lines if n not in requirement.line_names]
        if unknown:
            raise problem_at(
                _at("lines"),
                f"the requirement set has no line {', '.join(map(repr, unknown))} (it has "
                f"{', '.join(map(repr, requirement.line_names))})",
            )
        lines = [requirement.line(n) for n in dict.fromkeys(p.lines)]
    notes: list[str] = []
    run_speed = None
    if p.analysis_id is not None:
        analysis = (
            visible_analysis(session, p.analysis_id, access)
            if access is not None
            else session.get(Analysis, p.analysis_id)
        )
        if analysis is None:
            raise problem_at(_at("analysis_id"), f"there is no analysis {p.analysis_id} in this project")
        if analysis.kind not in ("spectrum", "lines"):
            raise problem_at(
                _at("analysis_id"),
                f"analysis {analysis.id} is a {analysis.kind} result: compliance judges a spectrum or a line table",
            )
        subject = Subject(
            "analysis",
            analysis.id,
            analysis.result_sha256,
            analysis.equipment_id,
            analysis.organisation_id,
            analysis=analysis,
        )
        run_id = analysis.resolved.get("run_id")
        run = session.get(Run, uuid.UUID(str(run_id))) if run_id else None
        run_speed = None if run is None or run.speed_rad_s is None else abs(float(run.speed_rad_s))
    else:
        assert p.model_version_id is not None
        subject = _model_subject(session, access, p.model_version_id, _at("model_version_id"))
    compare = None
    if p.compare_model_version_id is not None:
        compare = _model_subject(session, access, p.compare_model_version_id, _at("compare_model_version_id"))
        if compare.organisation_id != subject.organisation_id:
            raise problem_at(_at("compare_model_version_id"), "the model belongs to another organisation")
    if p.speed_rpm is not None:
        speed: float | None = abs(p.speed_rpm) * RAD_S_PER_RPM
    else:
        speed = run_speed
    sweep, source = (None, None) if subject.version is None else _sweep_range(subject.version, p)
    return Resolved(row, requirement, lines, subject, compare, speed, run_speed, notes, sweep, source)


def _sweep_range(version: ModelVersion, p: ComplianceParams) -> tuple[tuple[float, float] | None, str | None]:
    """The speed range a model is judged over [rad/s] and where it came from, or ``None`` (one speed)."""
    if p.speed_range_rpm is not None:
        lo, hi = p.speed_range_rpm
        return (lo * RAD_S_PER_RPM, hi * RAD_S_PER_RPM), "speed_range_rpm"
    if p.speed_rpm is not None:
        return None, None
    try:
        reps = _representations(version)
    except ValueError:
        return None, None
    dependent = [rep for rep in reps.values() if is_speed_dependent(rep)]
    if not dependent:
        return None, None
    cond = version.conditions or {}
    fallback = None
    c_lo, c_hi = cond.get("speed_min_rpm"), cond.get("speed_max_rpm")
    if c_lo is not None and c_hi is not None and 0 <= float(c_lo) < float(c_hi):
        fallback = (float(c_lo) * RAD_S_PER_RPM, float(c_hi) * RAD_S_PER_RPM)
    ranges = []
    for rep in dependent:
        own = model_speed_range(rep) or fallback
        if own is None:
            return None, None  # check() asks for speed_rpm or speed_range_rpm
        ranges.append(own)
    lo, hi = max(a for a, _ in ranges), min(b for _, b in ranges)
    if not lo < hi:
        raise problem_at(
            _at("speed_range_rpm"),
            "the speed-dependent axes of the model share no speed range: give speed_range_rpm or speed_rpm",
        )
    return (lo, hi), "the model's own speed range"


# --- what is measured, per axis --------------------------------------------------------------------------


@dataclass(frozen=True)
class MeasuredChannel:
    channel: str
    unit: str


def _channel_map(
    channels: Sequence[str], units: Sequence[str], p: ComplianceParams
) -> dict[str, MeasuredChannel]:
    """Requirement axis → measured channel (``channel_axes`` or the same name)."""
    unknown = [c for c in p.channel_axes if c not in channels]
    if unknown:
        raise problem_at(
            _at("channel_axes"),
            f"the analysis has no channel(s) {', '.join(unknown)} (it has {', '.join(channels)})",
        )
    out: dict[str, MeasuredChannel] = {}
    for channel, unit in zip(channels, units, strict=True):
        axis = p.channel_axes.get(channel, channel)
        if axis in out:
            raise problem_at(_at("channel_axes"), f"two channels map to axis {axis!r}")
        out[axis] = MeasuredChannel(channel, unit)
    return out


def channels_of(analysis: Analysis) -> tuple[list[str], list[str]]:
    """Channel names and units of an analysis, from its summary (no blob read)."""
    entries = [c for c in analysis.summary.get("channels", []) if isinstance(c, Mapping)]
    return [str(c["name"]) for c in entries], [str(c["unit"]) for c in entries]


def _meta_df(analysis: Analysis) -> float | None:
    grid = analysis.summary.get("grid", {})
    return float(grid["df_hz"]) if isinstance(grid, Mapping) and grid.get("df_hz") else None


def _df(analysis: Analysis, result: ResultData) -> float:
    grid = analysis.summary.get("grid", {})
    if grid.get("df_hz"):
        return float(grid["df_hz"])
    freq = np.asarray(result.axes["freq_hz"].values, dtype=np.float64)
    return float(freq[1] - freq[0])


def _spectrum_kind(requested: str, envelope: AxisEnvelope) -> str:
    if requested == "auto":
        return (
            envelope.quantity.kind
            if envelope.quantity.kind in ("psd", "narrowband_rms")
            else "narrowband_rms"
        )
    if requested == "amplitude":
        return "amplitude_0p"
    return requested


def measured_spectrum(
    analysis: Analysis, result: ResultData, ch: MeasuredChannel, axis: str, kind: str
) -> EvaluatedSpectrum:
    """One channel of a spectrum result in ``kind`` (psd, narrowband_rms or amplitude_0p; Δf = the
    estimate's bin width)."""
    freq = np.asarray(result.axes["freq_hz"].values, dtype=np.float64)
    table = result.table("spectrum")
    i = result.channel_index(ch.channel)
    df = _df(analysis, result)
    if kind == "psd":
        q = SpectralQuantity("psd", ch.unit)
        values = table.array("psd").data[i]
    elif kind == "narrowband_rms":
        q = SpectralQuantity("narrowband_rms", ch.unit, delta_f_hz=df)
        values = table.array("narrowband_rms").data[i]
    else:
        q = SpectralQuantity("amplitude_0p", ch.unit, delta_f_hz=df)
        values = table.array("amplitude").data[i]
    return EvaluatedSpectrum(
        axis=axis,
        quantity=q,
        freq_hz=freq,
        value=np.asarray(values, dtype=np.float64),
        resolution_hz=df,
        source_kind="spectrum analysis",
    )


def background_of(
    analysis: Analysis, result: ResultData, ch: MeasuredChannel, measured: EvaluatedSpectrum
) -> tuple[np.ndarray | None, EvaluatedSpectrum | None]:
    """The analysis's assessable mask and its background in the measured quantity (None when the
    analysis was computed without background runs)."""
    table = result.table("spectrum")
    names = [a.name for a in table.arrays]
    if "assessable" not in names:
        return None, None
    i = result.channel_index(ch.channel)
    mask = np.asarray(table.array("assessable").data[i], dtype=np.bool_)
    bg = EvaluatedSpectrum(
        axis=measured.axis,
        quantity=SpectralQuantity("psd", ch.unit),
        freq_hz=measured.freq_hz,
        value=np.asarray(table.array("background_psd").data[i], dtype=np.float64),
        resolution_hz=measured.resolution_hz,
        source_kind="background",
    )
    if measured.quantity.kind != "psd":
        bg = convert_spectrum(bg, measured.quantity.kind)  # type: ignore[arg-type]
    return mask, bg


def lines_have_background(result: ResultData) -> bool:
    """Whether the lines analysis was computed against background runs (its table has ``assessable``)."""
    return "assessable" in [a.name for a in result.table("lines").arrays]


def measured_lines(
    result: ResultData, ch: MeasuredChannel, axis: str
) -> tuple[EvaluatedLines, np.ndarray | None]:
    """One channel's lines of a lines result, and which of them are above the background by the analysis's
    S/N threshold (None when the analysis was computed without background runs)."""
    table = result.table("lines")
    rows = table.array("channel").data.astype(str) == ch.channel
    labels = tuple(str(v) for v in table.array("label").data[rows])
    lines = EvaluatedLines(
        axis=axis,
        quantity=SpectralQuantity("line_rms", ch.unit),
        freq_hz=np.asarray(table.array("frequency_hz").data, dtype=np.float64)[rows],
        amplitude=np.asarray(table.array("rms").data, dtype=np.float64)[rows],
        amplitude_meaning="rms over the record (band power of an averaged PSD)",
        labels=labels if any(labels) else (),
        source_kind="lines analysis",
    )
    mask = None
    if lines_have_background(result):
        mask = np.asarray(table.array("assessable").data, dtype=np.bool_)[rows]
    return lines, mask


def _representations(version: ModelVersion) -> dict[str, Representation]:
    return {str(d["axis"]): representation_from_dict(d) for d in version.representations}


# --- checking (prepare) and computing (run) --------------------------------------------------------------


def _refused(loc: list[str | int], exc: ValueError) -> ProblemError:
    return problem_at(loc, f"{exc} — refused: compare like with like")


def _model_grid(envelope: AxisEnvelope, p: ComplianceParams) -> np.ndarray | None:
    if envelope.quantity.kind == "psd":
        lo, hi = envelope.f_min_hz, envelope.f_max_hz
        k0, k1 = math.ceil(lo / p.delta_f_hz - 1e-9), math.floor(hi / p.delta_f_hz + 1e-9)
        return np.arange(k0, k1 + 1, dtype=np.float64) * p.delta_f_hz
    return None


def _judge_model(
    rep: Representation,
    envelope: AxisEnvelope,
    line: str,
    r: Resolved,
    p: ComplianceParams,
    speed_rad_s: float | None = None,
) -> AxisCompliance:
    speed = r.speed_rad_s if speed_rad_s is None else speed_rad_s
    return check_representation(
        rep, envelope, freq_hz=_model_grid(envelope, p), speed_rad_s=speed, line_name=line
    )


def _needs_speed(rep: Representation) -> bool:
    """Whether the representation depends on speed (the harmonic model; dynamics models of a wheel):
    its evaluation without a speed asks for one."""
    if rep.kind == "harmonic_model":
        return True
    try:
        rep.to_spectrum(
            quantity="narrowband_rms", freq_hz=np.array([1.0, 2.0]), delta_f_hz=1.0, speed_rad_s=None
        )
    except ValueError as exc:
        return "speed" in str(exc)
    return False


def check(r: Resolved, p: ComplianceParams) -> None:
    """Refuse, before the job exists, what cannot be compared: quantities that do not match (the science
    says which and why), a speed-dependent model without a speed, no axis in common."""
    common = 0
    if r.subject.kind == "analysis":
        analysis = r.subject.analysis
        assert analysis is not None
        channels = _channel_map(*channels_of(analysis), p)
        if analysis.kind == "lines" and p.measured_quantity not in ("auto", "line_rms"):
            raise problem_at(
                _at("measured_quantity"),
                f"a lines analysis holds line amplitudes (line_rms), not {p.measured_quantity}",
            )
        df = _meta_df(analysis) if analysis.kind == "spectrum" else None
        for line in r.lines:
            for env in line.axes:
                ch = channels.get(env.axis)
                if ch is None:
                    continue
                common += 1
                f0 = np.array([max(env.f_min_hz, 1e-9)])
                try:
                    if analysis.kind == "spectrum":
                        kind = _spectrum_kind(p.measured_quantity, env)
                        q = SpectralQuantity(kind, ch.unit, delta_f_hz=None if kind == "psd" else df)  # type: ignore[arg-type]
                        probe = EvaluatedSpectrum(env.axis, q, f0, np.zeros(1), resolution_hz=df)
                        check_spectrum(probe, env, convert=p.convert, line_name=line.name)
                    else:
                        probe_l = EvaluatedLines(
                            env.axis, SpectralQuantity("line_rms", ch.unit), f0, np.zeros(1)
                        )
                        check_lines(probe_l, env, convert=p.convert, line_name=line.name)
                except ValueError as exc:
                    where = "measured_quantity" if p.measured_quantity != "auto" else "analysis_id"
                    raise _refused(_at(where), exc) from None
    else:
        assert r.subject.version is not None
        reps = _representations(r.subject.version)
        for line in r.lines:
            for env in line.axes:
                rep = reps.get(env.axis)
                if rep is None:
                    continue
                common += 1
                if r.speed_range_rad_s is not None:
                    # the sweep's ends: a range outside the model's own is refused here, not in the job
                    for end in r.speed_range_rad_s:
                        try:
                            _judge_model(rep, env, line.name, r, p, speed_rad_s=end)
                        except ValueError as exc:
                            where = "speed_range_rpm" if "speed" in str(exc) else "model_version_id"
                            if where == "speed_range_rpm":
                                raise problem_at(_at(where), f"axis {env.axis} of the model: {exc}") from None
                            raise _refused(_at(where), exc) from None
                    continue
                if _needs_speed(rep) and r.speed_rad_s is None:
                    raise problem_at(
                        _at("speed_rpm"),
                        f"axis {env.axis} of the model is speed dependent ({rep.kind.replace('_', ' ')}) and "
                        "states no speed range: give speed_rpm (one speed) or speed_range_rpm (a range)",
                    )
                try:
                    _judge_model(rep, env, line.name, r, p)
                except ValueError as exc:
                    if "speed" in str(exc):
                        raise problem_at(_at("speed_rpm"), f"axis {env.axis} of the model: {exc}") from None
                    raise _refused(_at("model_version_id"), exc) from None
    if common == 0:
        have = (
            ", ".join(_channel_map(*channels_of(r.subject.analysis), p))
            if r.subject.analysis is not None
            else ", ".join(_representations(r.subject.version))  # type: ignore[arg-type]
        )
        wanted = ", ".join(dict.fromkeys(a.axis for line in r.lines for a in line.axes))
        raise problem_at(
            _at("channel_axes"),
            f"no axis in common: the requirement bounds {wanted}, the subject has {have} (map channels to axes with channel_axes)",
        )
    if r.compare is not None:
        assert r.compare.version is not None
        speed = r.speed_rad_s
        for rep in _representations(r.compare.version).values():
            if _needs_speed(rep) and speed is None:
                raise problem_at(
                    _at("speed_rpm"),
                    "the model to compare with is speed dependent and the analysed run has no speed: give speed_rpm",
                )


@dataclass
class Computed:
    reports: list[ComplianceReport]
    comparisons: list[ModelComparison]
    verdict: str
    background_used: bool
    notes: list[str]
    sweeps: list[SpeedRangeReport] = field(default_factory=list)


def _evaluate_model_like(
    rep: Representation, measured: EvaluatedSpectrum | EvaluatedLines, speed: float | None
) -> EvaluatedSpectrum | EvaluatedLines:
    if isinstance(measured, EvaluatedLines):
        return rep.to_lines(
            quantity="line_rms", speed_rad_s=speed, f_max_hz=float(measured.freq_hz.max(initial=0.0)) or None
        )
    kind = measured.quantity.kind
    if kind == "amplitude_0p":
        out = rep.to_spectrum(
            quantity="narrowband_rms",
            freq_hz=measured.freq_hz,
            delta_f_hz=measured.quantity.delta_f_hz,
            speed_rad_s=speed,
        )
        return convert_spectrum(out, "amplitude_0p")
    return rep.to_spectrum(
        quantity=kind,  # type: ignore[arg-type]
        freq_hz=measured.freq_hz,
        delta_f_hz=measured.quantity.delta_f_hz if kind == "narrowband_rms" else None,
        speed_rad_s=speed,
    )


def compute(blobs: BlobStore, r: Resolved, p: ComplianceParams) -> Computed:
    reports: list[ComplianceReport] = []
    comparisons: list[ModelComparison] = []
    notes = list(r.notes)
    background_used = False
    sweeps: list[SpeedRangeReport] = []
    if r.subject.kind == "analysis":
        analysis = r.subject.analysis
        assert analysis is not None
        result = result_data(blobs=blobs, analysis=analysis)
        channels = _channel_map(result.channels, result.channel_units, p)
        cache: dict[tuple[str, str], tuple[EvaluatedSpectrum | EvaluatedLines, Any, Any]] = {}

        def measured(axis: str, env: AxisEnvelope) -> tuple[EvaluatedSpectrum | EvaluatedLines, Any, Any]:
            nonlocal background_used
            ch = channels[axis]
            kind = "line_rms" if analysis.kind == "lines" else _spectrum_kind(p.measured_quantity, env)
            key = (axis, kind)
            if key not in cache:
                if analysis.kind == "lines":
                    lines, line_mask = measured_lines(result, ch, axis)
                    line_mask = line_mask if p.use_background else None
                    background_used = background_used or line_mask is not None
                    cache[key] = (lines, line_mask, None)
                else:
                    spec = measured_spectrum(analysis, result, ch, axis, kind)
                    mask, bg = background_of(analysis, result, ch, spec) if p.use_background else (None, None)
                    background_used = background_used or mask is not None
                    cache[key] = (spec, mask, bg)
            return cache[key]

        for line in r.lines:
            results: list[AxisCompliance] = []
            missing: list[str] = []
            for env in line.axes:
                if env.axis not in channels:
                    missing.append(env.axis)
                    continue
                data, mask, bg = measured(env.axis, env)
                if isinstance(data, EvaluatedLines):
                    results.append(
                        check_lines(data, env, assessable=mask, convert=p.convert, line_name=line.name)
                    )
                else:
                    results.append(
                        check_spectrum(
                            data, env, assessable=mask, background=bg, convert=p.convert, line_name=line.name
                        )
                    )
            reports.append(_report(line.name, results, missing))
        if analysis.kind == "spectrum" and not background_used:
            notes.append(
                "the spectrum analysis has no background comparison (or use_background is false): every bin is "
                "counted as assessable"
            )
        if analysis.kind == "lines" and not background_used:
            if lines_have_background(result):
                notes.append("use_background is false: every line is counted as assessable")
            else:
                notes.append(
                    "a line table carries no background comparison: every line is counted as assessable "
                    "(compute the lines analysis with background runs to mark the lines below the background)"
                )
        if r.compare is not None:
            assert r.compare.version is not None
            reps = _representations(r.compare.version)
            for axis in channels:
                rep = reps.get(axis)
                if rep is None:
                    continue
                found = next((a for line in r.lines for a in line.axes if a.axis == axis), None)
                if found is None:
                    continue
                data, mask, _ = measured(axis, found)
                model_eval = _evaluate_model_like(rep, data, r.speed_rad_s)
                comparisons.append(
                    compare_with_model(
                        data,
                        model_eval,
                        assessable=mask,
                        tolerance_hz=p.match_tolerance_hz,
                        tolerance_rel=p.match_tolerance_rel,
                    )
                )
    elif r.speed_range_rad_s is not None:
        assert r.subject.version is not None
        reps = _representations(r.subject.version)
        for line in r.lines:
            sweep = judge_line_over_speed(
                reps,
                line,
                r.speed_range_rad_s,
                n_uniform=p.speed_points,
                freq_hz={env.axis: _model_grid(env, p) for env in line.axes},
            )
            sweeps.append(sweep)
            results = []
            for axis_sweep in sweep.axes:
                if axis_sweep.at_worst is not None:
                    results.append(axis_sweep.at_worst)
                else:  # nothing of the model in band at any speed: the report at the range's top
                    env = line.axis(axis_sweep.axis)
                    results.append(
                        _judge_model(reps[env.axis], env, line.name, r, p, speed_rad_s=r.speed_range_rad_s[1])
                    )
            reports.append(_report(line.name, results, list(sweep.missing_axes)))
        notes.append("a model has no background: every point is assessable")
        lo, hi = r.speed_range_rad_s
        notes.append(
            f"judged at every speed of {lo / RAD_S_PER_RPM:.6g} … {hi / RAD_S_PER_RPM:.6g} rpm "
            f"({r.speed_range_source}): {sweeps[0].grid.describe() if sweeps else ''}; each axis's report is "
            "the one at its worst speed"
        )
    else:
        assert r.subject.version is not None
        reps = _representations(r.subject.version)
        for line in r.lines:
            results = []
            missing = []
            for env in line.axes:
                rep = reps.get(env.axis)
                if rep is None:
                    missing.append(env.axis)
                    continue
                results.append(_judge_model(rep, env, line.name, r, p))
            reports.append(_report(line.name, results, missing))
        notes.append("a model has no background: every point is assessable")
    verdicts = [rep.verdict for rep in reports]
    verdict = (
        "fail"
        if "fail" in verdicts
        else ("pass" if verdicts and all(v == "pass" for v in verdicts) else "not_assessable")
    )
    return Computed(reports, comparisons, verdict, background_used, notes, sweeps)


def _report(name: str, results: Sequence[AxisCompliance], missing: Sequence[str]) -> ComplianceReport:
    verdicts = [a.verdict for a in results]
    if "fail" in verdicts:
        verdict = "fail"
    elif not missing and verdicts and all(v == "pass" for v in verdicts):
        verdict = "pass"
    else:
        verdict = "not_assessable"
    return ComplianceReport(line_name=name, axes=tuple(results), missing_axes=tuple(missing), verdict=verdict)  # type: ignore[arg-type]


def comparison_summary(c: ModelComparison) -> dict[str, Any]:
    def f(v: float | None) -> float | None:
        return None if v is None or not math.isfinite(v) else float(v)

    return {
        "axis": c.axis,
        "basis": c.basis,
        "quantity": c.quantity.to_dict(),
        "n_points": int(c.freq_hz.size),
        "n_assessable": int(np.count_nonzero(c.assessable)),
        "n_flagged": c.n_flagged,
        "worst_margin_db": f(c.worst_margin_db),
        "worst_freq_hz": c.worst_freq_hz,
        "flagged_ranges": [e.to_dict() for e in c.flagged_ranges],
        "unmodelled_hz": list(c.unmodelled_hz),
        "model_only_hz": list(c.model_only_hz),
    }


def summary(r: Resolved, c: Computed, p: ComplianceParams) -> dict[str, Any]:
    def subject_dict(s: Subject) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": s.kind, "id": str(s.id), "sha256": s.sha256}
        if s.analysis is not None:
            out.update(analysis_kind=s.analysis.kind, run=s.analysis.summary.get("run"))
        if s.version is not None and s.model is not None:
            out.update(model_id=str(s.model.id), model_name=s.model.name, version_number=s.version.number)
        return out

    return {
        "verdict": c.verdict,
        "requirement": {
            "requirement_set_id": str(r.requirement_set.id),
            "name": r.requirement.name,
            "item": r.requirement.item,
            "sha256": requirement_hash(r.requirement),
            "lines": [line.name for line in r.lines],
        },
        "subject": subject_dict(r.subject),
        "speed_rpm": None
        if r.speed_rad_s is None or r.speed_range_rad_s is not None
        else r.speed_rad_s / RAD_S_PER_RPM,
        "speed_range_rpm": None
        if r.speed_range_rad_s is None
        else [v / RAD_S_PER_RPM for v in r.speed_range_rad_s],
        "speed_sweep": None
        if r.speed_range_rad_s is None
        else {"source": r.speed_range_source, "lines": [s.summary() for s in c.sweeps]},
        "background_used": c.background_used,
        "lines": [report.summary() for report in c.reports],
        "model_comparison": None
        if r.compare is None
        else {"model": subject_dict(r.compare), "axes": [comparison_summary(x) for x in c.comparisons]},
        "notes": c.notes,
    }


# --- reading results -------------------------------------------------------------------------------------


#: ``visible_result(session, compliance_id, access)``: the compliance result when the caller may see it,
#: else None; the visibility check of ``{compliance_id}``.
visible_result = visible_rows("compliance_id", ComplianceResult)


def list_results(
    *,
    session: Session,
    project_id: uuid.UUID,
    organisation_id: uuid.UUID | None,
    equipment_id: uuid.UUID | None = None,
    subject_id: uuid.UUID | None = None,
    requirement_set_id: uuid.UUID | None = None,
    limit: int = 100,
    offset: int = 0,
) -> tuple[Sequence[ComplianceResult], int]:
    """The project's compliance results, newest first (``organisation_id``: a supplier's view)."""
    return list_rows(
        session,
        ComplianceResult,
        project_id=project_id,
        organisation_id=organisation_id,
        limit=limit,
        offset=offset,
        equipment_id=equipment_id,
        subject_id=subject_id,
        requirement_set_id=requirement_set_id,
    )


def table_rows(row: ComplianceResult) -> list[dict[str, Any]]:
    """One row per envelope line and axis: verdict, worst margin and where, counts, exceedances."""
    comparison = {a["axis"]: a for a in (row.summary.get("model_comparison") or {}).get("axes", [])}
    out = []
    for line in row.summary.get("lines", []):
        for a in line["axes"]:
            q = SpectralQuantity.from_dict(a["quantity"])
            ranges = "; ".join(
                f"{e['f_start_hz']:g}–{e['f_end_hz']:g} Hz ({e['worst_margin_db']:.2f} dB)"
                if e["worst_margin_db"] is not None
                else f"{e['f_start_hz']:g}–{e['f_end_hz']:g} Hz"
                for e in a["exceedances"]
            )
            cmp = comparison.get(a["axis"])
            out.append(
                {
                    "line": line["line_name"],
                    "axis": a["axis"],
                    "quantity": q.describe(),
                    "verdict": a["verdict"],
                    "worst_margin_db": a["worst_margin_db"],
                    "worst_freq_hz": a["worst_freq_hz"],
                    "n_pass": a["counts"]["pass"],
                    "n_fail": a["counts"]["fail"],
                    "n_not_assessable": a["counts"]["not_assessable"],
                    "exceedances": ranges,
                    "model_flagged": None if cmp is None else cmp["n_flagged"],
                    "model_worst_margin_db": None if cmp is None else cmp["worst_margin_db"],
                }
            )
        for axis in line.get("missing_axes", []):
            out.append(
                {
                    "line": line["line_name"],
                    "axis": axis,
                    "quantity": "",
                    "verdict": "not_assessable",
                    "worst_margin_db": None,
                    "worst_freq_hz": None,
                    "n_pass": 0,
                    "n_fail": 0,
                    "n_not_assessable": 0,
                    "exceedances": "not measured",
                    "model_flagged": None,
                    "model_worst_margin_db": None,
                }
            )
    return out
