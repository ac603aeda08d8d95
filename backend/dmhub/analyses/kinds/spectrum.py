"""The ``spectrum`` job kind: PSD, narrowband RMS, amplitude and phase per channel, with background S/N, a
jig correction, or a measured PSD read as it is."""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.jobs.registry import InputRef, JobContext, JobFailed, JobOutcome, JobScope
from dmhub.jobs.results import check_inputs, science
from dmhub.measurements.jig import interpolate_q, read_q
from dmhub.projects.access import ProjectAccess
from dmhub.science import cross_spectra as sci_cross
from dmhub.science import jig as sci_jig
from dmhub.science import spectra as sci_spectra
from dmhub.science.background import BackgroundComparison

from ..defaults import Plan, ResolvedSpectral
from ..inputs import (
    FieldErrors,
    JigCorrectionInfo,
    Resolved,
    check_channels,
    resolve_jig_correction,
    resolve_recording,
)
from ..results import Array, Axis, ResultData, Table, quantity
from ..schemas import SpectrumParams
from ..streamed import source_phase, source_psd, spectrum_source
from .background import _background_runs, background_comparison, background_resolved
from .common import (
    INTERFACE_CHANNELS,
    FloatArray,
    base_metadata,
    channels_and_plan,
    check_jig_input,
    finish,
    freq_axis,
    frequency_or_error,
    grid_summary,
    inputs_in_job,
    jig_ref,
    prepare_from,
    psd_unit,
    recording_resolved,
    scope_of,
    unique_refs,
)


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
    channels, plan = channels_and_plan(errors, main, p, max_memory_bytes=max_memory_bytes)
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


def layout_measured_psd(
    freq_hz: FloatArray,
    psd: FloatArray,
    narrowband_rms: FloatArray,
    amplitude: FloatArray,
    units: Sequence[str],
    source: str,
) -> tuple[dict[str, Axis], dict[str, Table]]:
    """The axis and table of a spectrum result from a measured PSD: the same arrays as from a Welch
    estimate (``psd``, ``narrowband_rms``, ``amplitude``) on the file's lines."""
    base_units = tuple(units)
    psd_units = tuple(psd_unit(u) for u in base_units)
    arrays = [
        Array("psd", psd, ("channel", "freq_hz"), psd_units, f"one-sided PSD: {source}, in SI"),
        Array(
            "narrowband_rms",
            narrowband_rms,
            ("channel", "freq_hz"),
            base_units,
            "sqrt(PSD·Δf) per bin [rms]",
        ),
        Array(
            "amplitude",
            amplitude,
            ("channel", "freq_hz"),
            base_units,
            "one-sided 0-p amplitude sqrt(c·PSD·Δf) of a bin-centred line (rectangular-window equivalent)",
        ),
    ]
    axes = {"freq_hz": Axis("freq_hz", freq_hz, "Hz", f"the lines of the {source}")}
    return axes, {"spectrum": Table("spectrum", tuple(arrays))}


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
    axes, tables = layout_measured_psd(
        freq, measured, narrow.rms[:, keep], amplitude.amplitude[:, keep], base_units, source
    )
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
        axes,
        tables,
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


def _spectrum_scope(inputs: SpectrumInputs) -> tuple[JobScope, tuple[InputRef, ...]]:
    refs = unique_refs([inputs.main.recording, *(b.recording for b in inputs.backgrounds)])
    if inputs.jig is not None:
        refs = (*refs, jig_ref(inputs.jig))
    return scope_of(inputs.main), refs


prepare_spectrum = prepare_from(_spectrum_inputs, _spectrum_scope)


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
        W = Q·F₁ (:func:`dmhub.science.jig.apply_jig_to_psd`) at the bins within Q's range; the other bins and channels keep
        their values. A matrix-corrected PSD that rounding leaves below zero is clipped to zero."""
        rows = list(self.rows)
        before = psd.psd[rows]
        _, after = science(
            "jig correction",
            lambda: sci_jig.apply_jig_to_psd(
                np.asarray(x)[rows], self.fs_hz, self.kwargs, self.q, self.mode, psd=replace(psd, psd=before)
            ),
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


def layout_spectrum(
    psd: sci_spectra.PsdResult,
    narrow: sci_spectra.NarrowbandResult,
    amplitude: sci_spectra.AmplitudeSpectrumResult,
    units: Sequence[str],
    *,
    phase: sci_spectra.PhaseSpectrumResult | None,
    comparison: BackgroundComparison | None,
    sj: SpectrumJig | None,
    uncorrected: sci_spectra.PsdResult | None,
    matrix: sci_cross.CrossSpectralMatrix | None,
) -> tuple[dict[str, Axis], dict[str, Table]]:
    """The axis and tables of a spectrum result from a record: the PSD, narrowband RMS and 0-p amplitude
    per channel × frequency, with the phase, the background comparison, the uncorrected PSD of a jig
    correction and the cross-spectral matrix when asked for."""
    units = tuple(units)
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
                sj.flags(psd.psd.shape[0]),
                ("channel", "freq_hz"),
                "",
                "the bin is corrected with Q (an interface channel, within Q's frequency range)",
            ),
        ]
    tables = {"spectrum": Table("spectrum", tuple(arrays))}
    if matrix is not None:
        tables[CROSS_SPECTRA_TABLE] = cross_spectra_table(matrix)
    return {"freq_hz": freq_axis(psd.freq_hz)}, tables


def run_spectrum(ctx: JobContext) -> JobOutcome:
    p = SpectrumParams.model_validate(ctx.params)
    inputs: SpectrumInputs = inputs_in_job(ctx, _spectrum_inputs, p)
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
    axes, tables = layout_spectrum(
        psd,
        narrow,
        amplitude,
        units,
        phase=phase,
        comparison=comparison,
        sj=sj,
        uncorrected=uncorrected,
        matrix=matrix,
    )
    resolved = {
        **recording_resolved(main, channels, plan),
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
    if matrix is not None:
        resolved["cross_spectra"] = {
            "convention": "S_ij = one-sided <X_i* X_j> / (fs Σw²), unit_i·unit_j/Hz (eq. VI.1.3-10)",
            "grid": "the PSD's segment grid; diagonal = psd",
        }
    result = ResultData(
        "spectrum",
        channels,
        units,
        axes,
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
