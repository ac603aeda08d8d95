"""Building a model version from analysis results (§6.3, §6.3.5):

* ``lines`` analyses → a line spectrum per axis (band-power rms of each line); several analyses (units or
  runs) are combined line by line (:func:`dmhub.science.variation.combine_lines`);
* ``spectrum`` analyses → a continuous spectrum per axis (PSD or narrowband RMS); several are combined bin
  by bin — the envelope is the worst case (:func:`~dmhub.science.variation.combine_spectra`);
* one ``statistics`` analysis → a statistics model per axis (table 6.3.4-1);
* ``waterfall`` analyses → a speed-dependent model per axis, by ``mode``: ``per_order`` (one analysis of
  constant-speed runs) a harmonic model (:func:`dmhub.science.dynamics.wheel.fit_harmonic_model`);
  ``per_speed`` a speed spectrum (:class:`~dmhub.science.representations.SpeedSpectrum`) — the
  waterfall's narrowband RMS or PSD row of each measured speed, as it is; several waterfalls (units of one
  design at the same speeds, within ``speed_tolerance_rpm``) are combined per speed and bin
  (:func:`~dmhub.science.variation.combine_spectra`). The conditions of use default to the measured speed
  range; the provenance lists each row's speed and run.

The analyses must belong to the model's organisation (a supplier's other units of the same design are
fine; they are recorded). Every version records its sources with their content hashes, the parameters and
what the combination did.
"""

from __future__ import annotations

import math
import uuid
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.analyses.dependencies import visible_analysis
from dmhub.analyses.models import Analysis
from dmhub.analyses.results import ResultData
from dmhub.analyses.service import result_data
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobStore
from dmhub.disturbance_models import schemas
from dmhub.disturbance_models.models import DisturbanceModel
from dmhub.disturbance_models.service import NewVersion, analysis_sources, problem_at
from dmhub.measurements.models import Run
from dmhub.projects.access import ProjectAccess
from dmhub.science.cross_spectra import CrossSpectralMatrix, mean_matrix, rescale_to_auto_spectra
from dmhub.science.dynamics.wheel import fit_harmonic_model
from dmhub.science.lines import circular_mean
from dmhub.science.representations import (
    ContinuousSpectrum,
    EvaluatedLines,
    EvaluatedSpectrum,
    HarmonicModel,
    LineSpectrum,
    Representation,
    SpectralQuantity,
    SpeedSpectrum,
    StatisticsModel,
    spectrum_from_psd,
)
from dmhub.science.units import RPM_PER_RAD_S
from dmhub.science.variation import combine_lines, combine_spectra

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Source:
    analysis: Analysis
    result: ResultData


@dataclass(frozen=True)
class _Psd:
    """The PSD of one result in the shape :func:`spectrum_from_psd` reads."""

    freq_hz: FloatArray
    psd: FloatArray
    df_hz: float
    unit: str


def _load(
    session: Session,
    access: ProjectAccess,
    blobs: BlobStore,
    model: DisturbanceModel,
    body: schemas.LinesBuild | schemas.SpectrumBuild | schemas.StatisticsBuild | schemas.WaterfallBuild,
) -> list[Source]:
    sources = []
    for i, analysis_id in enumerate(body.analysis_ids):
        loc: list[str | int] = ["body", "analysis_ids", i]
        analysis = visible_analysis(session, analysis_id, access)
        if analysis is None:
            raise problem_at(loc, f"there is no analysis {analysis_id} in this project")
        if analysis.kind != body.source:
            raise problem_at(
                loc,
                f"analysis {analysis_id} is a {analysis.kind} result; source={body.source!r} needs {body.source} results",
            )
        if analysis.organisation_id != model.organisation_id:
            raise problem_at(loc, f"analysis {analysis_id} belongs to another organisation than the model")
        sources.append(Source(analysis, result_data(blobs=blobs, analysis=analysis)))
    if len({s.analysis.id for s in sources}) != len(sources):
        raise problem_at(["body", "analysis_ids"], "an analysis is given twice")
    return sources


def _channels(body: Any, sources: Sequence[Source]) -> list[str]:
    """The channels to model: those asked for (present in every source) or the first source's."""
    first = sources[0].result.channels
    wanted = list(body.channels) if body.channels else list(first)
    for i, src in enumerate(sources):
        missing = [c for c in wanted if c not in src.result.channels]
        if missing:
            raise problem_at(
                ["body", "channels"] if body.channels else ["body", "analysis_ids", i],
                f"analysis {src.analysis.id} has no channel(s) {', '.join(missing)} "
                f"(it has {', '.join(src.result.channels)})",
            )
    unknown = [c for c in body.axis_names if c not in wanted]
    if unknown:
        raise problem_at(
            ["body", "axis_names"], f"axis_names names channel(s) not modelled: {', '.join(unknown)}"
        )
    axes = [body.axis_names.get(c, c) for c in wanted]
    if len(set(axes)) != len(axes):
        raise problem_at(["body", "axis_names"], f"two channels map to the same axis: {axes}")
    return wanted


def _unit(src: Source, channel: str) -> str:
    return src.result.channel_units[src.result.channel_index(channel)]


def _same_units(sources: Sequence[Source], channel: str) -> str:
    units = {_unit(s, channel) for s in sources}
    if len(units) != 1:
        raise problem_at(
            ["body", "analysis_ids"],
            f"channel {channel!r} has different units in the analyses: {sorted(units)}",
        )
    return units.pop()


def _variation_kwargs(spec: schemas.VariationSpec) -> dict[str, Any]:
    return {
        "method": spec.method,
        "k_sigma": spec.k_sigma,
        "factor": spec.factor,
        "percent": spec.percent,
        "nominal": spec.nominal,
    }


def _need_variation(body: Any, sources: Sequence[Source]) -> None:
    if len(sources) > 1 and body.variation is None:
        raise problem_at(
            ["body", "variation"],
            f"{len(sources)} analyses are combined: say how (variation.method worst-case, margin, "
            "mean+k-sigma or rms, table 6.3.5-1)",
        )


def _band(freq: FloatArray, f_min: float | None, f_max: float | None) -> NDArray[np.bool_]:
    keep = np.ones(freq.size, dtype=np.bool_)
    if f_min is not None:
        keep &= freq >= f_min
    if f_max is not None:
        keep &= freq <= f_max
    return keep


def _science(loc: Sequence[str | int], fn: Any) -> Any:
    try:
        return fn()
    except ValueError as exc:
        raise problem_at(loc, str(exc)) from None


def _checked_channels(body: Any, sources: Sequence[Source]) -> list[str]:
    """The channels to build from, after the checks every banded build shares (variation sources, the
    frequency band)."""
    _need_variation(body, sources)
    if body.f_min_hz is not None and body.f_max_hz is not None and body.f_min_hz >= body.f_max_hz:
        raise problem_at(["body", "f_min_hz"], "f_min_hz must be below f_max_hz")
    return _channels(body, sources)


# --- per source kind -------------------------------------------------------------------------------------


def _from_lines(
    body: schemas.LinesBuild, sources: Sequence[Source]
) -> tuple[list[Representation], dict[str, Any]]:
    channels = _checked_channels(body, sources)
    reps: list[Representation] = []
    details: dict[str, Any] = {}
    for channel in channels:
        axis = body.axis_names.get(channel, channel)
        unit = _same_units(sources, channel)
        sets = []
        phases: list[FloatArray] = []
        for src in sources:
            table = src.result.table("lines")
            rows = table.array("channel").data.astype(str) == channel
            freq = np.asarray(table.array("frequency_hz").data, dtype=np.float64)[rows]
            rms = np.asarray(table.array("rms").data, dtype=np.float64)[rows]
            labels = tuple(str(v) for v in table.array("label").data[rows])
            keep = _band(freq, body.f_min_hz, body.f_max_hz)
            try:
                phase = np.asarray(table.array("phase_rad").data, dtype=np.float64)[rows][keep]
            except KeyError:  # a line table from before the phases
                phase = np.full(int(np.count_nonzero(keep)), np.nan)
            phases.append(phase)
            sets.append(
                EvaluatedLines(
                    axis=axis,
                    quantity=SpectralQuantity("line_rms", unit),
                    freq_hz=freq[keep],
                    amplitude=rms[keep],
                    amplitude_meaning="rms",
                    labels=tuple(label for label, k in zip(labels, keep, strict=True) if k),
                    source_kind="line_table",
                )
            )
        if body.variation is None:
            lines = sets[0]
            # the least-squares phases (method lsq) of one record: every line's phase at t = 0 of that
            # record, so the set is a waveform; all-or-none like the representation's phases
            known = phases[0].size > 0 and bool(np.all(np.isfinite(phases[0])))
            rep: Representation = LineSpectrum(
                axis=axis,
                unit=unit,
                freq_hz=tuple(float(f) for f in lines.freq_hz),
                amplitude=tuple(float(a) for a in lines.amplitude),
                amplitude_meaning="rms",
                phase_rad=tuple(float(v) for v in phases[0]) if known else None,
                labels=lines.labels if any(lines.labels) else (),
            )
            details[axis] = {
                "n_lines": int(lines.freq_hz.size),
                "phases": "the lines' least-squares phases at the record start (t = 0)"
                if known
                else "none: the line table has no phase for every line (lines method 'lsq' gives them)",
            }
        else:
            spec = body.variation
            combined = _science(
                ["body", "variation"],
                lambda sets=sets, spec=spec: combine_lines(
                    sets,
                    tolerance_hz=body.tolerance_hz,
                    tolerance_rel=body.tolerance_rel,
                    missing=body.missing,
                    **_variation_kwargs(spec),
                ),
            )
            rep = _science(
                ["body", "variation"], lambda c=combined: c.to_line_spectrum(amplitude_meaning="rms")
            )
            details[axis] = {
                "phases": "none: phases of different records have no common time origin",
                "n_lines": int(combined.freq_hz.size),
                "unmatched": [
                    {"freq_hz": u.freq_hz, "present_in": list(u.present_in)} for u in combined.unmatched
                ],
                "freq_spread_hz_max": float(np.max(combined.freq_spread_hz))
                if combined.freq_spread_hz.size
                else 0.0,
            }
        reps.append(rep)
    return reps, details


def _psd_of(src: Source, channel: str, table_name: str = "spectrum") -> _Psd:
    freq = np.asarray(src.result.axes["freq_hz"].values, dtype=np.float64)
    psd = np.asarray(src.result.table(table_name).array("psd").data, dtype=np.float64)
    steps = np.diff(freq)
    df = float(src.analysis.summary.get("grid", {}).get("df_hz") or (steps[0] if steps.size else 0.0))
    return _Psd(freq, psd[src.result.channel_index(channel)], df, _unit(src, channel))


def _from_spectrum(
    body: schemas.SpectrumBuild, sources: Sequence[Source]
) -> tuple[list[Representation], dict[str, Any]]:
    channels = _checked_channels(body, sources)
    reps: list[Representation] = []
    details: dict[str, Any] = {}
    for channel in channels:
        axis = body.axis_names.get(channel, channel)
        _same_units(sources, channel)
        spectra: list[EvaluatedSpectrum] = []
        for src in sources:
            psd = _psd_of(src, channel)
            full = spectrum_from_psd(psd, axis=axis, quantity=body.quantity)
            keep = _band(full.freq_hz, body.f_min_hz, body.f_max_hz)
            if not np.any(keep):
                raise problem_at(["body", "f_min_hz"], "no bin of the spectra lies in [f_min_hz, f_max_hz]")
            spectra.append(replace(full, freq_hz=full.freq_hz[keep], value=full.value[keep]))
        if body.variation is None:
            s = spectra[0]
            rep: Representation = ContinuousSpectrum(
                axis=axis,
                unit=s.quantity.unit,
                form=body.quantity,
                freq_hz=tuple(float(f) for f in s.freq_hz),
                values=tuple(float(v) for v in s.value),
                delta_f_hz=s.quantity.delta_f_hz,
            )
            details[axis] = {"n_bins": int(s.freq_hz.size), "delta_f_hz": s.resolution_hz}
        else:
            spec = body.variation
            combined = _science(
                ["body", "analysis_ids"],
                lambda spectra=spectra, spec=spec: combine_spectra(spectra, **_variation_kwargs(spec)),
            )
            rep = _science(["body", "variation"], combined.to_continuous_spectrum)
            details[axis] = {"n_bins": int(combined.freq_hz.size), "delta_f_hz": spectra[0].resolution_hz}
        reps.append(rep)
    return reps, details


def _spectrum_cross_spectra(
    body: schemas.SpectrumBuild, sources: Sequence[Source], reps: Sequence[Representation]
) -> CrossSpectralMatrix | None:
    """The cross-spectral matrix of the modelled axes: the mean over the analyses (§6.3.5: the worst-case
    rules do not apply to complex off-diagonal terms), put on the model's own auto spectra — its
    variation-rule diagonals, a narrowband RMS as rms²/Δf — by D·S̄·D, D = diag(sqrt(E_i/S̄_ii))
    (:func:`~dmhub.science.cross_spectra.rescale_to_auto_spectra`: coherence and phases of the mean,
    positive semi-definite, the diagonal the model's PSD)."""
    from dmhub.analyses.kinds import cross_spectra_of

    if body.cross_spectra is False:
        return None
    matrices = [cross_spectra_of(src.result) for src in sources]
    missing = [i for i, m in enumerate(matrices) if m is None]
    if missing:
        if body.cross_spectra:
            raise problem_at(
                ["body", "analysis_ids", missing[0]],
                f"analysis {sources[missing[0]].analysis.id} has no cross-spectral matrix: run the spectrum "
                "analysis with cross_spectra true (or build without cross_spectra)",
            )
        return None
    channels = _channels(body, sources)
    if len(channels) < 2:
        if body.cross_spectra:
            raise problem_at(["body", "channels"], "a cross-spectral matrix needs at least two channels")
        return None
    parts = []
    for m in matrices:
        assert m is not None
        idx = [m.channels.index(c) for c in channels]
        keep = _band(m.freq_hz, body.f_min_hz, body.f_max_hz)
        parts.append(
            replace(
                m,
                freq_hz=m.freq_hz[keep],
                csd=np.ascontiguousarray(m.csd[keep][:, idx][:, :, idx]),
                channels=tuple(body.axis_names.get(c, c) for c in channels),
                units=tuple(m.units[k] for k in idx),
                n_averaged=1,
            )
        )
    mean = _science(["body", "analysis_ids"], lambda: mean_matrix(parts))
    by_axis = {r.axis: r for r in reps}
    target = []
    for axis in mean.channels:
        rep = by_axis[axis]
        assert isinstance(rep, ContinuousSpectrum)
        values = np.asarray(rep.values, dtype=np.float64)
        if not np.array_equal(np.asarray(rep.freq_hz), mean.freq_hz):
            raise problem_at(["body", "analysis_ids"], "the cross spectra are on another grid than the PSDs")
        target.append(values if rep.form == "psd" else values**2 / float(rep.delta_f_hz or 1.0))
    scaled = rescale_to_auto_spectra(mean, np.stack(target))
    rule = (
        "one analysis (Welch)"
        if len(parts) == 1
        else f"mean over {len(parts)} analyses, rescaled to the model's auto spectra (D·S̄·D)"
    )
    return replace(scaled, rule=rule, n_averaged=len(parts))


def _from_statistics(
    body: schemas.StatisticsBuild, sources: Sequence[Source]
) -> tuple[list[Representation], dict[str, Any]]:
    (src,) = sources
    channels = _channels(body, sources)
    whole = src.result.table("whole")
    summary = src.analysis.summary
    params = src.analysis.params
    sigma_form = str(summary.get("sigma_form", params.get("sigma_form", "time-series")))
    spike_method = str(params.get("spike_method", "none"))
    spikes = (
        "none"
        if spike_method == "none"
        else f"{spike_method} (threshold {params.get('spike_threshold_sigma')} σ, scope {params.get('spike_scope')})"
    )
    reps: list[Representation] = []
    for channel in channels:
        i = src.result.channel_index(channel)

        def value(name: str, i: int = i) -> float:
            return float(np.asarray(whole.array(name).data)[i])

        sigma = value("sigma_time" if sigma_form == "time-series" else "sigma_set")
        reps.append(
            _science(
                ["body", "analysis_ids", 0],
                lambda channel=channel, sigma=sigma, value=value, i=i: StatisticsModel(
                    axis=str(body.axis_names.get(channel, channel)),
                    unit=_unit(src, channel),
                    mean=value("mean"),
                    sigma=sigma,
                    three_sigma=value("three_sigma"),
                    rms=value("rms"),
                    time_rate_value=value("time_rate_value"),
                    zero_to_peak=value("zero_to_peak"),
                    peak_to_peak=value("peak_to_peak"),
                    sigma_form=sigma_form,  # type: ignore[arg-type]
                    time_rate_fraction=float(summary.get("time_rate_fraction", 0.997)),
                    n_samples=int(np.asarray(whole.array("n_samples").data)[i]),
                    spike_exclusion=spikes,
                ),
            )
        )
    return reps, {"sigma_form": sigma_form, "spike_exclusion": spikes}


def _check_mode_fields(body: schemas.WaterfallBuild) -> None:
    """Refuse the options of the other mode (they would be silently ignored)."""
    other = (
        schemas.WATERFALL_PER_SPEED_FIELDS if body.mode == "per_order" else schemas.WATERFALL_PER_ORDER_FIELDS
    )
    for name in other:
        if name in body.model_fields_set:
            raise problem_at(
                ["body", name],
                f"{name} applies to mode={'per_speed' if body.mode == 'per_order' else 'per_order'!r}, "
                f"not to mode={body.mode!r}",
            )


def _from_waterfall(
    body: schemas.WaterfallBuild, sources: Sequence[Source]
) -> tuple[list[Representation], dict[str, Any]]:
    if len(sources) != 1:
        raise problem_at(
            ["body", "analysis_ids"],
            f"mode='per_order' fits a harmonic model to one waterfall analysis, not {len(sources)}; "
            "mode='per_speed' combines several",
        )
    (src,) = sources
    channels = _channels(body, sources)
    speed = np.asarray(src.result.axes["speed_rad_s"].values, dtype=np.float64)
    freq = np.asarray(src.result.axes["freq_hz"].values, dtype=np.float64)
    psd_all = np.asarray(src.result.table("waterfall").array("psd").data, dtype=np.float64)
    grid = src.analysis.summary.get("grid", {})
    df = float(grid.get("df_hz") or (freq[1] - freq[0]))
    if body.min_runs > speed.size:
        raise problem_at(
            ["body", "min_runs"], f"min_runs={body.min_runs} exceeds the {speed.size} speeds of the waterfall"
        )
    reps: list[Representation] = []
    details: dict[str, Any] = {"skipped_axes": {}, "harmonics": {}}
    for channel in channels:
        axis = body.axis_names.get(channel, channel)
        unit = _unit(src, channel)
        fit = _science(
            ["body", "analysis_ids", 0],
            lambda channel=channel, axis=axis, unit=unit: fit_harmonic_model(
                speed,
                freq,
                psd_all[src.result.channel_index(channel)],
                df_hz=df,
                component=axis,
                unit=unit,
                mode_freq_hz=tuple(body.mode_freq_hz),
                mode_tolerance=body.mode_tolerance,
                detection_snr=body.detection_snr,
                line_half_width_bins=body.line_half_width_bins,
                cluster_tolerance=body.cluster_tolerance,
                min_runs=body.min_runs,
                h_max=body.h_max,
            ),
        )
        if not fit.harmonics:
            details["skipped_axes"][axis] = "no harmonic ridge through the origin was found"
            continue
        phase, phase_details = _harmonic_model_phases(body, src, channel, fit.harmonics)
        table = replace(fit.table, labels=tuple(f"{h:.4g}N" for h in fit.table.h), phase_rad=phase)
        details.setdefault("phases", {})[axis] = phase_details
        reps.append(
            HarmonicModel.from_table(
                table, speed_min_rad_s=float(speed.min()), speed_max_rad_s=float(speed.max())
            )
        )
        details["harmonics"][axis] = [
            {
                "h": item.h,
                "h_standard_error": item.h_standard_error,
                "coefficient": item.coefficient,
                "coefficient_standard_error": item.coefficient_standard_error,
                "relative_residual": item.relative_residual
                if math.isfinite(item.relative_residual)
                else None,
                "fit_speeds_rpm": [float(s) * RPM_PER_RAD_S for s in item.fit_speed_rad_s],
                "excluded_speeds_rpm": [float(s) * RPM_PER_RAD_S for s in item.excluded_speed_rad_s],
            }
            for item in fit.harmonics
        ]
    if not reps:
        raise problem_at(
            ["body", "analysis_ids", 0],
            "no axis has a harmonic ridge through the origin seen at min_runs speeds; lower detection_snr or "
            "min_runs, or check the waterfall",
        )
    return reps, details


#: A fitted harmonic number is an integer order (phase-locked to the rotation) within this relative distance.
INTEGER_ORDER_RTOL = 0.01


def _harmonic_model_phases(
    body: schemas.WaterfallBuild, src: Source, channel: str, harmonics: Sequence[Any]
) -> tuple[FloatArray | None, dict[str, Any]]:
    """Each fitted harmonic's phase from the waterfall's per-run fits (table ``harmonic_phases``).

    Rule: for a harmonic h within 1 % of an integer order k, the weighted circular mean of φ_k − k·φ_1 over
    the speeds the coefficient was fitted at (``fit_speeds``) that have a phase, weights 1/σ²; kept when
    the circular standard deviation over those speeds is ≤ ``phase_max_spread_rad`` (and, with several
    fit speeds, at least two have a phase). 1N is 0 by definition (the reference). The table stores phases
    only when every harmonic has one (the representation's phases are all-or-none); the per-harmonic
    results are in the details either way."""
    try:
        table = src.result.table("harmonic_phases")
        orders = np.asarray(src.result.axes["harmonic"].values, dtype=np.float64)
    except KeyError:
        return None, {"stored": False, "reason": "the waterfall has no phase fits (recompute it)"}
    speeds = np.asarray(src.result.axes["speed_rad_s"].values, dtype=np.float64)
    i = src.result.channel_index(channel)
    rel = np.asarray(table.array("relative_phase_rad").data, dtype=np.float64)[i]
    std = np.asarray(table.array("relative_phase_std_rad").data, dtype=np.float64)[i]
    per: list[dict[str, Any]] = []
    values: list[float] = []
    for item in harmonics:
        h = float(item.h)
        k = round(h)
        entry: dict[str, Any] = {"h": h, "phase_rad": None}
        per.append(entry)
        if k < 1 or abs(h - k) > INTEGER_ORDER_RTOL * k:
            entry["reason"] = "not an integer order: not phase-locked to the rotation"
            continue
        where = np.flatnonzero(np.isclose(orders, k))
        if where.size == 0:
            entry["reason"] = f"order {k} is above the waterfall's n_harmonics"
            continue
        fit_speeds = np.asarray(item.fit_speed_rad_s, dtype=np.float64)
        rows = [int(np.argmin(np.abs(speeds - v))) for v in fit_speeds]
        phi = rel[rows, int(where[0])]
        sigma = std[rows, int(where[0])]
        known = np.isfinite(phi)
        entry["n_speeds"] = int(np.count_nonzero(known))
        entry["n_fit_speeds"] = len(rows)
        needed = min(2, len(rows))
        if entry["n_speeds"] < max(needed, 1):
            entry["reason"] = (
                f"a phase at {entry['n_speeds']} of the {len(rows)} fit speeds: the 1N line or this order "
                "is not above the floor there (or no tach)"
            )
            continue
        if k == 1:
            entry.update(phase_rad=0.0, spread_rad=0.0, reason="")
            values.append(0.0)
            continue
        weights = 1.0 / np.maximum(sigma[known], 1e-9) ** 2
        mean = circular_mean(phi[known], weights)
        entry["spread_rad"] = mean.circular_std_rad
        entry["resultant_length"] = mean.resultant_length
        if not mean.circular_std_rad <= body.phase_max_spread_rad:
            entry["reason"] = (
                f"inconsistent over the speeds: circular σ {mean.circular_std_rad:.3g} rad > "
                f"phase_max_spread_rad={body.phase_max_spread_rad:g}"
            )
            continue
        entry.update(phase_rad=mean.mean_rad, reason="")
        values.append(mean.mean_rad)
    stored = len(values) == len(per) and bool(per)
    out = {
        "stored": stored,
        "reference": "phase of the 1N line (φ_1 = 0): φ_h − h·φ_1, circular mean over the fit speeds",
        "harmonics": per,
    }
    if not stored:
        out["reason"] = "not every harmonic of the table has a consistent phase (phases are all-or-none)"
    return (np.asarray(values, dtype=np.float64) if stored else None), out


def _row_sources(src: Source) -> list[str]:
    """The run id (constant-speed runs) or speed bin of each row of a waterfall result."""
    try:
        raw = src.result.table("rows").array("source").data
    except KeyError:
        return []
    return [str(v) for v in np.asarray(raw).ravel()]


def _waterfall_speeds(sources: Sequence[Source], tolerance_rpm: float) -> FloatArray:
    """The measured speeds [rad/s] of the first waterfall, checked: one row per speed, and the same speeds
    (within ``tolerance_rpm``) in every other waterfall."""
    first = np.asarray(sources[0].result.axes["speed_rad_s"].values, dtype=np.float64)
    if first.size == 0:
        raise problem_at(["body", "analysis_ids", 0], "the waterfall has no speed rows")
    same = np.flatnonzero(np.diff(first) <= 0.0)
    if same.size:
        j = int(same[0])
        rows = _row_sources(sources[0])
        names = f" ({rows[j]}, {rows[j + 1]})" if len(rows) == first.size else ""
        raise problem_at(
            ["body", "analysis_ids", 0],
            f"rows {j} and {j + 1}{names} of the waterfall are both at {first[j] * RPM_PER_RAD_S:.6g} rpm: a "
            "per-speed model holds one spectrum per speed (analyse one run per speed, or combine the units' "
            "waterfalls with a variation)",
        )
    for i, src in enumerate(sources[1:], start=1):
        speeds = np.asarray(src.result.axes["speed_rad_s"].values, dtype=np.float64)
        if speeds.shape != first.shape or np.any(
            np.abs(speeds - first) * RPM_PER_RAD_S > tolerance_rpm + 1e-9 * np.maximum(speeds, first)
        ):
            raise problem_at(
                ["body", "analysis_ids", i],
                f"analysis {src.analysis.id} was measured at "
                f"{', '.join(f'{v * RPM_PER_RAD_S:.6g}' for v in speeds)} rpm, analysis "
                f"{sources[0].analysis.id} at {', '.join(f'{v * RPM_PER_RAD_S:.6g}' for v in first)} rpm: "
                f"combining waterfalls per speed needs the same speeds (within speed_tolerance_rpm="
                f"{tolerance_rpm:g})",
            )
    return first


def _from_waterfall_per_speed(
    body: schemas.WaterfallBuild, sources: Sequence[Source]
) -> tuple[list[Representation], dict[str, Any]]:
    channels = _checked_channels(body, sources)
    speeds = _waterfall_speeds(sources, body.speed_tolerance_rpm)
    freq = np.asarray(sources[0].result.axes["freq_hz"].values, dtype=np.float64)
    keep = _band(freq, body.f_min_hz, body.f_max_hz)
    if not np.any(keep):
        raise problem_at(["body", "f_min_hz"], "no bin of the waterfall lies in [f_min_hz, f_max_hz]")
    steps = np.diff(freq)
    grid = sources[0].analysis.summary.get("grid", {})
    df = float(grid.get("df_hz") or (steps[0] if steps.size else 0.0))
    per_source_rows = [_row_sources(s) for s in sources]
    row_sources = [
        "; ".join(rows[j] for rows in per_source_rows if len(rows) == speeds.size) for j in range(speeds.size)
    ]
    reps: list[Representation] = []
    for channel in channels:
        axis = body.axis_names.get(channel, channel)
        unit = _same_units(sources, channel)
        quantity = SpectralQuantity(
            body.quantity, unit, delta_f_hz=df if body.quantity == "narrowband_rms" else None
        )
        tables = []
        for i, src in enumerate(sources):
            src_freq = np.asarray(src.result.axes["freq_hz"].values, dtype=np.float64)
            if src_freq.shape != freq.shape or not np.allclose(src_freq, freq, rtol=1e-9, atol=0.0):
                raise problem_at(
                    ["body", "analysis_ids", i],
                    f"analysis {src.analysis.id} has {src_freq.size} bins up to {src_freq[-1]:g} Hz, analysis "
                    f"{sources[0].analysis.id} {freq.size} up to {freq[-1]:g} Hz: compute the waterfalls on "
                    "one grid (same resolution and sampling rate)",
                )
            data = np.asarray(src.result.table("waterfall").array(body.quantity).data, dtype=np.float64)
            tables.append(data[src.result.channel_index(channel)][:, keep])
        record = None
        if body.variation is None:
            values = tables[0]
        else:
            spec = body.variation
            rows = []
            for j in range(speeds.size):
                spectra = [
                    EvaluatedSpectrum(axis=axis, quantity=quantity, freq_hz=freq[keep], value=t[j])
                    for t in tables
                ]
                combined = _science(
                    ["body", "variation"],
                    lambda spectra=spectra, spec=spec: combine_spectra(spectra, **_variation_kwargs(spec)),
                )
                if not np.all(np.isfinite(combined.value)):
                    raise problem_at(
                        ["body", "variation"],
                        f"the combination is undefined (NaN) at {speeds[j] * RPM_PER_RAD_S:.6g} rpm",
                    )
                rows.append(combined.value)
                record = combined.record
            values = np.stack(rows, axis=0)
        reps.append(
            _science(
                ["body", "analysis_ids", 0],
                lambda axis=axis, unit=unit, values=values, record=record: SpeedSpectrum(
                    axis=axis,
                    unit=unit,
                    form=body.quantity,
                    speeds_rad_s=tuple(speeds.tolist()),
                    freq_hz=tuple(freq[keep].tolist()),
                    values=values,
                    delta_f_hz=df if body.quantity == "narrowband_rms" else None,
                    sources=tuple(row_sources) if any(row_sources) else (),
                    variation=record,
                ),
            )
        )
    details = {
        "mode": "per_speed",
        "quantity": body.quantity,
        "delta_f_hz": df,
        "n_bins": int(np.count_nonzero(keep)),
        "rows": [
            {
                "speed_rad_s": float(v),
                "speed_rpm": float(v) * RPM_PER_RAD_S,
                "sources": [rows[j] for rows in per_source_rows if len(rows) == speeds.size],
            }
            for j, v in enumerate(speeds)
        ],
    }
    return reps, details


# --- conditions ------------------------------------------------------------------------------------------


def _run_ids(sources: Sequence[Source]) -> list[uuid.UUID]:
    ids: list[uuid.UUID] = []
    for src in sources:
        resolved = src.analysis.resolved
        if resolved.get("run_id"):
            ids.append(uuid.UUID(str(resolved["run_id"])))
        for run in resolved.get("runs", []) or []:
            if run.get("run_id"):
                ids.append(uuid.UUID(str(run["run_id"])))
    return ids


def default_conditions(session: Session, sources: Sequence[Source]) -> schemas.Conditions:
    """The speed range, modes and temperatures of the runs the analyses read."""
    runs = [r for r in (session.get(Run, i) for i in _run_ids(sources)) if r is not None]
    speeds = [abs(float(r.speed_rad_s)) * RPM_PER_RAD_S for r in runs if r.speed_rad_s is not None]
    modes = sorted({str(r.condition.get("mode")) for r in runs if r.condition.get("mode")})
    temps = [
        float(r.condition["temperature_c"]) for r in runs if r.condition.get("temperature_c") is not None
    ]
    return schemas.Conditions(
        speed_min_rpm=round(min(speeds), 9) if speeds else None,
        speed_max_rpm=round(max(speeds), 9) if speeds else None,
        mode=", ".join(modes),
        temperature_min_c=min(temps) if temps else None,
        temperature_max_c=max(temps) if temps else None,
        notes=f"from the runs of the {len(sources)} analysed result(s)",
    )


# --- entry point -----------------------------------------------------------------------------------------


def build(
    *,
    session: Session,
    access: ProjectAccess,
    blobs: BlobStore,
    model: DisturbanceModel,
    body: schemas.LinesBuild | schemas.SpectrumBuild | schemas.StatisticsBuild | schemas.WaterfallBuild,
) -> NewVersion:
    """The content of a new version built from the analyses ``body`` names."""
    sources = _load(session, access, blobs, model, body)
    cross_spectra: dict[str, Any] | None = None
    try:
        if isinstance(body, schemas.LinesBuild):
            reps, details = _from_lines(body, sources)
        elif isinstance(body, schemas.SpectrumBuild):
            reps, details = _from_spectrum(body, sources)
            matrix = _spectrum_cross_spectra(body, sources, reps)
            if matrix is not None:
                cross_spectra = matrix.to_dict()
                details["cross_spectra"] = {"channels": list(matrix.channels), "rule": matrix.rule}
        elif isinstance(body, schemas.StatisticsBuild):
            reps, details = _from_statistics(body, sources)
        else:
            _check_mode_fields(body)
            if body.mode == "per_speed":
                reps, details = _from_waterfall_per_speed(body, sources)
            else:
                reps, details = _from_waterfall(body, sources)
    except KeyError as exc:  # a result without the table or array this source needs
        raise ProblemError(
            422, f"the analysis result lacks {exc.args[0] if exc.args else 'a table'}: recompute the analysis"
        ) from None
    variation = None
    spec = getattr(body, "variation", None)
    if spec is not None:
        record = next((r.to_dict().get("variation") for r in reps if r.to_dict().get("variation")), None)
        variation = {
            "record": record,
            "inputs": [
                {
                    "analysis_id": str(s.analysis.id),
                    "equipment_id": str(s.analysis.equipment_id),
                    "run": s.analysis.summary.get("run"),
                }
                for s in sources
            ],
        }
    conditions = body.conditions or default_conditions(session, sources)
    exclude = {"conditions", "notes"}
    if isinstance(body, schemas.WaterfallBuild):
        per_speed = body.mode == "per_speed"
        exclude |= set(
            schemas.WATERFALL_PER_ORDER_FIELDS if per_speed else schemas.WATERFALL_PER_SPEED_FIELDS
        )
        speeds = [s for r in reps if isinstance(r, SpeedSpectrum) for s in r.speeds_rad_s]
        if body.conditions is None and speeds:
            # the model is defined at the measured speeds only: those are its conditions of use
            conditions = conditions.model_copy(
                update={
                    "speed_min_rpm": round(min(speeds) * RPM_PER_RAD_S, 9),
                    "speed_max_rpm": round(max(speeds) * RPM_PER_RAD_S, 9),
                }
            )
    provenance = {
        "method": body.source,
        "sources": analysis_sources(session, access, body.analysis_ids, ["body", "analysis_ids"]),
        "parameters": body.model_dump(mode="json", exclude=exclude),
        "details": details,
    }
    return NewVersion(
        representations=[r.to_dict() for r in reps],
        conditions=conditions.model_dump(mode="json"),
        variation=variation,
        provenance=provenance,
        notes=body.notes,
        cross_spectra=cross_spectra,
    )
