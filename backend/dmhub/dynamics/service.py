"""Dynamics models: the instant evaluations and the stored results of the dynamics jobs.

The science does the numbers (:mod:`dmhub.science.dynamics`, :mod:`dmhub.science.mass`,
:mod:`dmhub.science.dynamics.representations`); this module converts at the edge (rpm ↔ rad/s, deg ↔ rad),
turns a science ``ValueError`` into a 422 naming the offending field, and shapes the answers.
"""

from __future__ import annotations

import math
import re
import uuid
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from sqlalchemy.orm import Session

from dmhub.analyses.overlays import FittedModes, FittedModesRefused, register_fitted_mode_loader
from dmhub.analyses.results import ResultData, jsonable, read_listing
from dmhub.analyses.service import row_blob_path, row_data
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobStore
from dmhub.equipment.models import Equipment
from dmhub.figures import campbell_figure, decimate_series, to_json_dict
from dmhub.jobs.results import row_read
from dmhub.projects.access import ProjectAccess
from dmhub.science import mass as sci_mass
from dmhub.science.dynamics import isolator as sci_isolator
from dmhub.science.dynamics import wheel as sci_wheel
from dmhub.science.dynamics.representations import CryocoolerPairModel, StepperDriveModel
from dmhub.science.representations import (
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    HarmonicModel,
    representation_from_dict,
)
from dmhub.science.units import RAD_S_PER_RPM, rad_s_to_rpm, rpm_to_hz, rpm_to_rad_s

from . import schemas
from .models import DynamicsResult

TWO_PI = 2.0 * math.pi
#: Largest time series (samples) an instant evaluation may compute.
MAX_SERIES_SAMPLES = schemas.INSTANT_SERIES_SAMPLES
#: Largest stepper simulation (samples) of an instant evaluation: it is integrated sample by sample.
MAX_STEPPER_SERIES_SAMPLES = schemas.INSTANT_STEPPER_SAMPLES
#: Most spectrum bins of an instant evaluation.
MAX_SPECTRUM_BINS = schemas.INSTANT_SPECTRUM_BINS

_LEADING_NAME = re.compile(r"^([a-z_][a-z0-9_]*)")


# --- errors ----------------------------------------------------------------------------------------------


def problem_at(loc: Sequence[str | int], msg: str, *, status: int = 422) -> ProblemError:
    where = ".".join(str(p) for p in loc)
    return ProblemError(status, f"{where}: {msg}", errors=[{"loc": list(loc), "msg": msg}])


def science_problem(exc: ValueError, prefix: Sequence[str | int], known: Sequence[str]) -> ProblemError:
    """A science ``ValueError`` as a 422: its message starts with the field's name
    (``"damping_ratio=1.2 must be below 1"``); the loc names it when it is one of ``known``."""
    message = str(exc)
    match = _LEADING_NAME.match(message)
    name = match.group(1) if match else None
    loc = [*prefix, name] if name is not None and name in known else list(prefix)
    return problem_at(loc, message)


def _list(values: Any) -> list[float]:
    return [float(v) for v in np.asarray(values, dtype=np.float64).ravel()]


# --- equipment-based evaluations -------------------------------------------------------------------------

BEARING_EQUATIONS = [
    "γ = D_w cos α / D_pw (eq. 10.1.2-1)",
    "inner ring rotating: FTF = (1 − γ)/2·n; outer ring rotating: FTF = (1 + γ)/2·n",
    "BSF = D_pw/(2 D_w)·(1 − γ²)·n; ball defect 2·BSF (eq. 10.1.2-2)",
    "BPFO = Z·|f_o − f_c|, BPFI = Z·|f_i − f_c| (standard forms; eqs. 10.1.2-3/-4 are OCR-garbled)",
]


def bearing_frequencies(
    equipment: Equipment, *, speed_rpm: float, rotating_ring: str | None
) -> schemas.BearingFrequenciesRead:
    """Bearing defect frequencies of the equipment's bearing at a speed (the sign of the speed is the
    sense of rotation; the frequencies depend on its magnitude)."""
    props = equipment.properties_si or {}
    bearing = props.get("bearing") if props.get("kind") == "wheel" else None
    if not isinstance(bearing, dict):
        raise problem_at(
            ["path", "equipment_id"],
            f"equipment {equipment.name!r} has no bearing geometry: set properties.bearing (ball and pitch "
            "diameters, contact angle, ball count) on the wheel first",
        )
    if speed_rpm == 0.0 or not math.isfinite(speed_rpm):
        raise problem_at(["query", "speed_rpm"], f"speed_rpm={speed_rpm!r} must be a non-zero speed [rpm]")
    ring = rotating_ring or str(bearing.get("rotating_ring", "inner"))
    geometry = sci_wheel.BearingGeometry(
        ball_diameter_m=float(bearing["ball_diameter_m"]),
        pitch_diameter_m=float(bearing["pitch_diameter_m"]),
        contact_angle_rad=float(bearing["contact_angle_rad"]),
        n_balls=int(bearing["ball_count"]),
    )
    shaft_hz = rpm_to_hz(abs(speed_rpm))
    freqs = sci_wheel.bearing_frequencies(shaft_hz, geometry, rotating_ring=ring)  # type: ignore[arg-type]
    orders = freqs.orders()
    values = {
        "cage": freqs.cage_hz,
        "ball_spin": freqs.ball_spin_hz,
        "ball_defect": freqs.ball_defect_hz,
        "outer_race": freqs.outer_race_hz,
        "inner_race": freqs.inner_race_hz,
    }
    return schemas.BearingFrequenciesRead(
        equipment_id=equipment.id,
        speed_rpm=speed_rpm,
        shaft_hz=shaft_hz,
        rotating_ring=ring,  # type: ignore[arg-type]
        gamma=freqs.gamma,
        ball_diameter_m=geometry.ball_diameter_m,
        pitch_diameter_m=geometry.pitch_diameter_m,
        contact_angle_deg=math.degrees(geometry.contact_angle_rad),
        ball_count=geometry.n_balls,
        lines=[schemas.BearingLineRead(name=k, freq_hz=v, order=orders[k]) for k, v in values.items()],
        equations=BEARING_EQUATIONS,
    )


def static_mass(equipment: Equipment) -> schemas.StaticMassRead:
    """M_S of eq. II.1-38 about the interface reference point from the equipment's mass properties."""
    mp = equipment.mass_properties
    if not mp:
        raise problem_at(
            ["path", "equipment_id"],
            f"equipment {equipment.name!r} has no mass properties: set mass_properties (mass_kg, cg_m, "
            "inertia_kgm2, inertia_about) first",
        )
    about = "centre_of_mass" if mp.get("inertia_about", "cg") == "cg" else "reference_point"
    try:
        result = sci_mass.static_mass_matrix(
            float(mp["mass_kg"]),
            mp["cg_m"],
            mp["inertia_kgm2"],
            inertia_about=about,  # type: ignore[arg-type]
        )
    except ValueError as exc:
        raise problem_at(["path", "equipment_id"], f"the mass properties are not usable: {exc}") from None
    return schemas.StaticMassRead(
        equipment_id=equipment.id,
        matrix=[_list(row) for row in result.matrix],
        row_units=["N", "N", "N", "N m", "N m", "N m"],
        column_units=["m/s^2", "m/s^2", "m/s^2", "rad/s^2", "rad/s^2", "rad/s^2"],
        mass_kg=result.mass_kg,
        centre_of_mass_m=_list(result.centre_of_mass_m),
        inertia_about_reference_kg_m2=[_list(r) for r in result.inertia_about_reference_kg_m2],
        inertia_about_centre_of_mass_kg_m2=[_list(r) for r in result.inertia_about_centre_of_mass_kg_m2],
        equation="M_S = [[m E₃, −m r̃_C], [m r̃_C, I_P]] (eqs. II.1-31, II.1-38)",
    )


# --- wheel structure -------------------------------------------------------------------------------------


def structure_of(body: schemas.WheelStructureBody) -> sci_wheel.WheelStructure:
    return sci_wheel.WheelStructure(**body.model_dump())


WHIRL_EQUATION = "ω_f,b = ±Ω·I_zz/(2 I_rr) + sqrt((Ω·I_zz/(2 I_rr))² + k_θ/I_rr) (eq. V-9)"


def whirl(body: schemas.WhirlRequest) -> schemas.WhirlRead:
    structure = structure_of(body.structure)
    speed = np.asarray(body.speeds_rpm, dtype=np.float64) * RAD_S_PER_RPM
    w = sci_wheel.whirl_frequencies(structure, speed)
    return schemas.WhirlRead(
        speeds_rpm=list(body.speeds_rpm),
        forward_hz=_list(w.forward_hz),
        backward_hz=_list(w.backward_hz),
        rocking_freq_at_rest_hz=structure.rocking_freq_rad_s / TWO_PI,
        radial_freq_hz=structure.radial_freq_rad_s / TWO_PI,
        inertia_ratio=structure.inertia_ratio,
        product_rad2_s2=_list(w.forward_rad_s * w.backward_rad_s),
        difference_rad_s=_list(w.forward_rad_s - w.backward_rad_s),
        equation=WHIRL_EQUATION,
    )


CLOSED_FORMS = {
    "backward": "Ω = ω₀/sqrt(h(h + I_zz/I_rr)), ω₀ = sqrt(k_θ/I_rr) (eq. V-21)",
    "forward": "Ω = ω₀/sqrt(h(h − I_zz/I_rr)), only for h > I_zz/I_rr (eq. V-21)",
    "radial": "Ω = ω_r/h, ω_r = sqrt(k/M_t) (eq. V-2)",
}


def campbell(
    body: schemas.CampbellRequest, *, session: Session | None = None, access: ProjectAccess | None = None
) -> schemas.CampbellRead:
    """The diagram; with ``body.wheel_fit_id`` (needs ``session`` and ``access``) the structural modes that
    wheel fit found are drawn over it (:func:`fitted_modes_of`; refused at ``["body", …]``)."""
    fitted = None
    if body.wheel_fit_id is not None:
        if session is None or access is None:
            raise ValueError("campbell: wheel_fit_id needs the session and the caller's access")
        try:
            fitted = fitted_modes_of(session, access, body.wheel_fit_id, body.wheel_fit_component, None)
        except FittedModesRefused as exc:
            raise problem_at(["body", exc.parameter], str(exc)) from None
    elif body.wheel_fit_component is not None:
        raise problem_at(["body", "wheel_fit_component"], "wheel_fit_component needs wheel_fit_id")
    structure = structure_of(body.structure)
    speed = np.linspace(body.speed_min_rpm, body.speed_max_rpm, body.n_speeds) * RAD_S_PER_RPM
    try:
        diagram = sci_wheel.campbell_diagram(structure, speed, body.harmonics)
    except ValueError as exc:
        raise science_problem(exc, ["body"], ["structure", "harmonics"]) from None
    lo, hi = float(speed[0]), float(speed[-1])
    crossings = [
        schemas.CampbellCrossingRead(
            h=c.h,
            branch=c.branch,  # type: ignore[arg-type]
            speed_rpm=rad_s_to_rpm(c.speed_closed_form_rad_s),
            speed_rad_s=c.speed_closed_form_rad_s,
            speed_numerical_rpm=None
            if not math.isfinite(c.speed_numerical_rad_s)
            else rad_s_to_rpm(c.speed_numerical_rad_s),
            freq_hz=c.freq_hz,
            in_range=lo <= c.speed_closed_form_rad_s <= hi,
            closed_form=CLOSED_FORMS[c.branch],
        )
        for c in diagram.crossings
    ]
    figure = None
    if body.figure:
        modes = fitted.modes if fitted is not None else ()
        branch_top = max(float(np.max(diagram.forward_hz)), diagram.radial_hz)
        # a fitted mode above the branches would fall off the default axis (1.15 × the top branch)
        top = max([1.15 * branch_top, *(1.1 * float(np.max(m.natural_freq_hz(speed))) for m in modes)])
        extra = None
        if fitted is not None:
            extra = {"fitted_modes_source": {"wheel_fit_id": fitted.source_id, "component": fitted.component}}
        figure = to_json_dict(
            campbell_figure(
                diagram,
                speed_unit=body.speed_unit,
                fitted_modes=modes,
                freq_max_hz=top if modes else None,
                extra_meta=extra,
            )
        )
    return schemas.CampbellRead(
        speeds_rpm=_list(speed / RAD_S_PER_RPM),
        forward_hz=_list(diagram.forward_hz),
        backward_hz=_list(diagram.backward_hz),
        radial_hz=diagram.radial_hz,
        harmonics=_list(diagram.h),
        rays_hz=[_list(row) for row in diagram.rays_hz],
        crossings=crossings,
        figure=figure,
    )


# --- isolator, cryocooler, stepper -----------------------------------------------------------------------

ISOLATOR_EQUATION = (
    "|T| = sqrt((1 + (2ζr)²)/((1 − r²)² + (2ζr)²)), r = f/f_n (eq. 10.2.2.2-5, the numerator's 2ζ restored); "
    "f_n = sqrt(k/m)/2π, ζ = c/(2 sqrt(km)) (eqs. 10.2.2.2-6/-8)"
)


def isolator(body: schemas.IsolatorRequest) -> schemas.IsolatorRead:
    if body.natural_freq_hz is not None and body.damping_ratio is not None:
        fn, zeta = body.natural_freq_hz, body.damping_ratio
        m = k = c = None
        rp = sci_isolator.transmissibility_peak_ratio(zeta)
        peak_t = (
            float(sci_isolator.transmissibility(rp * fn, natural_freq_hz=fn, damping_ratio=zeta))
            if zeta > 0
            else math.inf
        )
        peak_f = rp * fn
        disp = fn * math.sqrt(1.0 - 2.0 * zeta**2) if 2.0 * zeta**2 < 1.0 else math.nan
    else:
        assert body.mass_kg is not None and body.stiffness_n_m is not None and body.damping_n_s_m is not None
        params = sci_isolator.isolator_parameters(
            mass_kg=body.mass_kg, stiffness_n_m=body.stiffness_n_m, damping_n_s_m=body.damping_n_s_m
        )
        if params.damping_ratio >= 1.0:
            raise problem_at(
                ["body", "damping_n_s_m"],
                f"damping_n_s_m={body.damping_n_s_m!r} gives ζ = {params.damping_ratio:.4g} >= 1 (no resonance)",
            )
        fn, zeta = params.natural_freq_hz, params.damping_ratio
        m, k, c = params.mass_kg, params.stiffness_n_m, params.damping_n_s_m
        peak_f, peak_t, disp = (
            params.peak_freq_hz,
            params.peak_transmissibility,
            params.displacement_peak_freq_hz,
        )
    if body.spacing == "log":
        freq = np.geomspace(body.f_min_hz, body.f_max_hz, body.n_points)
    else:
        freq = np.linspace(body.f_min_hz, body.f_max_hz, body.n_points)
    t_complex = sci_isolator.transmissibility_complex(freq, natural_freq_hz=fn, damping_ratio=zeta)
    lines = []
    for line in body.lines:
        out = sci_isolator.isolated_line(
            line.freq_hz, line.amplitude_n, natural_freq_hz=fn, damping_ratio=zeta
        )
        lines.append(
            {
                "freq_hz": out.freq_hz,
                "input_amplitude_n": out.input_amplitude,
                "output_amplitude_n": out.output_amplitude,
                "gain": out.gain,
                "phase_shift_rad": out.phase_shift_rad,
            }
        )
    gyro_sum = None
    if body.gyro_sum is not None:
        amplitudes = np.asarray(body.gyro_sum.amplitudes_n, dtype=np.float64)
        bound, direction, per_axis = sci_isolator.vector_sum_bound(amplitudes, body.gyro_sum.spin_axes)
        single = float(np.max(amplitudes))
        gyro_sum = {
            "bound_n": bound,
            "bound_direction": _list(direction),
            "axis_bound_n": _list(per_axis),
            "single_max_n": single,
            "ratio_to_single": bound / single if single > 0 else None,
            "axis_ratio_to_single": _list(per_axis / single) if single > 0 else None,
            "note": "supremum over phases of |Σ F_i| (the beat envelope approaches it) and of each axis",
        }
    return schemas.IsolatorRead(
        natural_freq_hz=fn,
        damping_ratio=zeta,
        peak_freq_hz=peak_f,
        peak_transmissibility=peak_t,
        displacement_peak_freq_hz=None if not math.isfinite(disp) else disp,
        mass_kg=m,
        stiffness_n_m=k,
        damping_n_s_m=c,
        freq_hz=_list(freq),
        transmissibility=_list(np.abs(t_complex)),
        phase_deg=_list(np.degrees(np.angle(t_complex))),
        lines=lines,
        gyro_sum=gyro_sum,
        equation=ISOLATOR_EQUATION,
    )


def _representation(cls: type[Any], fields: dict[str, Any], prefix: Sequence[str]) -> Any:
    try:
        return cls(**fields)
    except ValueError as exc:
        raise science_problem(exc, prefix, list(fields)) from None


def cryocooler(body: schemas.CryocoolerRequest) -> schemas.CryocoolerRead:
    fields = body.model_dump()
    model: CryocoolerPairModel = _representation(CryocoolerPairModel, {**fields, "unit": "N"}, ["body"])
    try:
        closed = model.closed_form()
        lines = model.to_lines()
    except ValueError as exc:
        raise science_problem(exc, ["body"], list(fields)) from None
    return schemas.CryocoolerRead(
        closed_form={
            "drive_freq_hz": closed.drive_freq_hz,
            "residual_amplitude_n": closed.residual_amplitude_n,
            "residual_phase_rad": closed.residual_phase_rad,
            "base_force_a_n": closed.base_force_a_n,
            "base_force_b_n": closed.base_force_b_n,
            "stroke_a_m": closed.stroke_a_m,
            "stroke_b_m": closed.stroke_b_m,
            # |F̂_res|/|F̂_a| is undefined (NaN) without a drive force: null, as the schema says
            "cancellation_ratio": (
                closed.cancellation_ratio if math.isfinite(closed.cancellation_ratio) else None
            ),
        },
        lines=lines_read(lines),
        representation=model.to_dict(),
    )


def stepper(body: schemas.StepperRequest) -> schemas.StepperRead:
    fields = body.representation_fields()
    model: StepperDriveModel = _representation(StepperDriveModel, {**fields, "unit": "N m"}, ["body"])
    n = round(body.fs_hz * body.duration_s)
    if n > MAX_STEPPER_SERIES_SAMPLES:
        raise problem_at(
            ["body", "duration_s"],
            f"duration_s={body.duration_s:g} at fs_hz={body.fs_hz:g} is {n} samples; "
            f"at most {MAX_STEPPER_SERIES_SAMPLES}",
        )
    known = [*fields, "fs_hz", "duration_s", "f_max_hz"]
    try:
        series = model.to_time_series(fs_hz=body.fs_hz, duration_s=body.duration_s)
        lines = model.to_lines(f_max_hz=body.f_max_hz)
    except ValueError as exc:
        raise science_problem(exc, ["body"], known) from None
    return schemas.StepperRead(
        waveform=series_read(series, body.max_points),
        lines=lines_read(lines),
        gear_torsion_freq_hz=model.gear().torsion_freq_hz(),
        representation=model.to_dict(),
    )


# --- representations -------------------------------------------------------------------------------------


def lines_read(lines: EvaluatedLines) -> schemas.LinesRead:
    phases = lines.phase_rad
    labels = lines.labels
    return schemas.LinesRead(
        axis=lines.axis,
        quantity=lines.quantity.kind,
        unit=lines.quantity.display_unit,
        speed_rpm=None if lines.speed_rad_s is None else rad_s_to_rpm(lines.speed_rad_s),
        dc_value=lines.dc_value,
        lines=[
            schemas.LineRead(
                freq_hz=float(f),
                amplitude=float(a),
                phase_rad=None if phases is None or not math.isfinite(phases[i]) else float(phases[i]),
                label=labels[i] if labels else None,
            )
            for i, (f, a) in enumerate(zip(lines.freq_hz, lines.amplitude, strict=True))
        ],
        source_kind=lines.source_kind,
    )


def series_read(series: EvaluatedTimeSeries, max_points: int) -> schemas.SeriesRead:
    dec = decimate_series(series.data, series.fs_hz, t0_s=series.t0_s, max_points=max_points)
    return schemas.SeriesRead(
        axis=series.axis,
        unit=series.unit,
        fs_hz=series.fs_hz,
        n_samples=int(series.data.size),
        time_s=_list(dec.time_s),
        value=_list(dec.value),
        decimated=dec.decimated,
        phase_source=series.phase_source,
        phase_seed=series.phase_seed,
        note=series.note,
    )


def spectrum_read(spectrum: EvaluatedSpectrum) -> schemas.SpectrumRead:
    value = np.asarray(spectrum.value, dtype=np.float64)
    return schemas.SpectrumRead(
        axis=spectrum.axis,
        quantity=spectrum.quantity.kind,
        unit=spectrum.quantity.display_unit,
        delta_f_hz=spectrum.quantity.delta_f_hz,
        freq_hz=_list(spectrum.freq_hz),
        value=[float(v) if math.isfinite(v) else None for v in value],
        speed_rpm=None if spectrum.speed_rad_s is None else rad_s_to_rpm(spectrum.speed_rad_s),
        source_kind=spectrum.source_kind,
    )


def _rebuild(data: Mapping[str, Any], prefix: Sequence[str | int]) -> Any:
    """A representation dict → the representation, or a 422 naming the field."""
    if not isinstance(data.get("kind"), str):
        raise problem_at([*prefix, "kind"], "a representation needs its kind")
    try:
        return representation_from_dict(data)
    except KeyError as exc:
        name = str(exc.args[0]) if exc.args else "?"
        raise problem_at([*prefix, name], f"{name} is required for a {data['kind']} representation") from None
    except (TypeError, ValueError) as exc:
        if str(exc).startswith("kind="):
            raise problem_at([*prefix, "kind"], str(exc)) from None
        raise science_problem(ValueError(str(exc)), prefix, list(data)) from None


EVALUATE_JOB = "dynamics_evaluate"


def too_large(loc: Sequence[str | int], what: str, limit: str, job_limit: str) -> ProblemError:
    """A 422 for an instant evaluation above its size limit, pointing to the ``dynamics_evaluate`` job."""
    return problem_at(
        loc,
        f"{what}: an instant evaluation computes at most {limit}; start a {EVALUATE_JOB} job "
        f'(POST …/jobs with kind "{EVALUATE_JOB}", the same representation and parameters; up to '
        f"{job_limit}) and read its result at …/dynamics/results/{{id}}",
    )


rebuild = _rebuild


def evaluate(body: schemas.EvaluateRequest) -> schemas.EvaluateRead:
    rep = _rebuild(body.representation, ["body", "representation"])
    speed = None if body.speed_rpm is None else rpm_to_rad_s(abs(body.speed_rpm))
    known = [
        "speed_rad_s",
        "f_max_hz",
        "freq_hz",
        "delta_f_hz",
        "fs_hz",
        "duration_s",
        "phase_seed",
        "quantity",
    ]
    aliases = {"speed_rad_s": "speed_rpm", "freq_hz": "f_min_hz"}

    def failed(exc: ValueError) -> ProblemError:
        message = str(exc)
        match = _LEADING_NAME.match(message)
        name = match.group(1) if match else None
        if name in body.representation:
            return problem_at(["body", "representation", name], message)  # type: ignore[list-item]
        if name in known:
            return problem_at(["body", aliases.get(name, name)], message)  # type: ignore[arg-type]
        for hint, field in (
            ("give speed_rad_s", "speed_rpm"),
            ("has no psd", "quantity"),
            ("f_max_hz", "f_max_hz"),
        ):
            if hint in message:  # e.g. "a harmonic model depends on speed: give speed_rad_s"
                return problem_at(["body", field], message)
        return problem_at(["body"], message)

    try:
        if body.output == "lines":
            q = body.quantity or "line_0p"
            if q not in ("line_0p", "line_rms"):
                raise problem_at(["body", "quantity"], f"quantity={q!r}: lines are line_0p or line_rms")
            lines = rep.to_lines(quantity=q, speed_rad_s=speed, f_max_hz=body.f_max_hz)
            return schemas.EvaluateRead(kind=rep.kind, lines=lines_read(lines))
        if body.output == "spectrum":
            q = body.quantity or "narrowband_rms"
            if q not in ("psd", "narrowband_rms"):
                raise problem_at(["body", "quantity"], f"quantity={q!r}: a spectrum is psd or narrowband_rms")
            if body.delta_f_hz is None:
                raise problem_at(
                    ["body", "delta_f_hz"], "delta_f_hz (the bin width) is required for a spectrum"
                )
            if body.n_bins > MAX_SPECTRUM_BINS:
                raise too_large(
                    ["body", "n_bins"],
                    f"n_bins={body.n_bins} bins",
                    f"{MAX_SPECTRUM_BINS} bins",
                    f"{schemas.JOB_SPECTRUM_BINS} bins",
                )
            grid = body.f_min_hz + body.delta_f_hz * np.arange(body.n_bins)
            spectrum = rep.to_spectrum(
                quantity=q, freq_hz=grid, delta_f_hz=body.delta_f_hz, speed_rad_s=speed
            )
            return schemas.EvaluateRead(kind=rep.kind, spectrum=spectrum_read(spectrum))
        if body.fs_hz is None or body.duration_s is None:
            missing = "fs_hz" if body.fs_hz is None else "duration_s"
            raise problem_at(["body", missing], f"{missing} is required for a time series")
        n = round(body.fs_hz * body.duration_s)
        stepper = rep.kind == "stepper_drive"
        limit = MAX_STEPPER_SERIES_SAMPLES if stepper else MAX_SERIES_SAMPLES
        if n > limit:
            job_limit = schemas.JOB_STEPPER_SAMPLES if stepper else schemas.JOB_SERIES_SAMPLES
            raise too_large(
                ["body", "duration_s"],
                f"duration_s={body.duration_s:g} at fs_hz={body.fs_hz:g} is {n} samples",
                f"{limit} samples{' for a stepper drive' if stepper else ''}",
                f"{job_limit} samples",
            )
        series = rep.to_time_series(
            fs_hz=body.fs_hz, duration_s=body.duration_s, phase_seed=body.phase_seed, speed_rad_s=speed
        )
        return schemas.EvaluateRead(kind=rep.kind, time_series=series_read(series, body.max_points))
    except ValueError as exc:
        raise failed(exc) from None


# --- results ---------------------------------------------------------------------------------------------


def blob_path(blobs: BlobStore, result: DynamicsResult) -> str:
    return row_blob_path(blobs, result, "dynamics result")


def result_data(*, blobs: BlobStore, result: DynamicsResult) -> ResultData:
    return row_data(blobs, result, "dynamics result")


def result_read(*, blobs: BlobStore, result: DynamicsResult) -> schemas.DynamicsResultRead:
    return row_read(schemas.DynamicsResultRead, result, tables=read_listing(blob_path(blobs, result)))


def fitted_model(result: DynamicsResult, component: str) -> HarmonicModel:
    if result.kind != "wheel_fit":
        raise problem_at(["path", "dynamics_result_id"], f"a {result.kind} result has no harmonic model")
    names = [c["name"] for c in result.summary.get("components", [])]
    if component not in names:
        raise problem_at(
            ["query", "component"], f"component={component!r} is not one of the fitted {', '.join(names)}"
        )
    entry = next(c for c in result.summary["components"] if c["name"] == component)
    model = representation_from_dict(entry["representation"])
    assert isinstance(model, HarmonicModel)
    return model


def fitted_lines(
    result: DynamicsResult,
    *,
    component: str,
    speed_rpm: float,
    quantity: str,
    extrapolate: bool,
) -> schemas.LinesRead:
    """The fitted harmonic model of one component evaluated at a speed (measured or not)."""
    model = fitted_model(result, component)
    if extrapolate:
        model = HarmonicModel.from_table(model.table())
    try:
        lines = model.to_lines(quantity=quantity, speed_rad_s=rpm_to_rad_s(abs(speed_rpm)))  # type: ignore[arg-type]
    except ValueError as exc:
        raise problem_at(
            ["query", "speed_rpm"], f"{exc}; pass extrapolate=true to evaluate outside it"
        ) from None
    return lines_read(lines)


def result_figure(
    *,
    blobs: BlobStore,
    result: DynamicsResult,
    component: str | None,
    view: str | None = None,
    max_points: int = 4000,
) -> dict[str, Any]:
    from .figures import evaluate_figure, gyro_validity_figure, wheel_fit_figure

    data = result_data(blobs=blobs, result=result)
    if result.kind == "gyro_validity":
        return gyro_validity_figure(data, result_id=str(result.id))
    if result.kind == EVALUATE_JOB:
        return evaluate_figure(
            data,
            summary=result.summary,
            result_id=str(result.id),
            axis=component,
            view=view,
            max_points=max_points,
        )
    if view not in (None, "amplitude", "amplification"):
        raise ValueError(f"view={view!r}: a wheel_fit result has the views 'amplitude' and 'amplification'")
    return wheel_fit_figure(
        data, summary=result.summary, result_id=str(result.id), component=component, view=view or "amplitude"
    )


def summary_json(value: Any) -> Any:
    return jsonable(value)


# --- isolator identification -----------------------------------------------------------------------------


def isolator_identify(body: schemas.IsolatorIdentifyRequest) -> schemas.IsolatorIdentifyRead:
    n = len(body.freq_hz)
    complex_given = body.frf_re is not None or body.frf_im is not None
    if (body.transmissibility is not None) == complex_given:
        raise problem_at(["body", "transmissibility"], "give transmissibility (|T|), or frf_re and frf_im")
    for name in ("transmissibility", "frf_re", "frf_im"):
        values = getattr(body, name)
        if complex_given and name != "transmissibility" and values is None:
            raise problem_at(["body", name], f"{name} is required with the other part of the FRF")
        if values is not None and len(values) != n:
            raise problem_at(["body", name], f"{name} has {len(values)} values but freq_hz has {n}")
    freq = np.asarray(body.freq_hz, dtype=np.float64)
    if complex_given:
        response: Any = np.asarray(body.frf_re) + 1j * np.asarray(body.frf_im)
        kind, field = "complex", "frf_re"
    else:
        response, kind, field = (
            np.asarray(body.transmissibility, dtype=np.float64),
            "magnitude",
            "transmissibility",
        )
    try:
        fit = sci_isolator.identify_isolator(freq, response, kind=kind, method=body.method)  # type: ignore[arg-type]
    except ValueError as exc:
        name = "freq_hz" if str(exc).startswith("freq_hz") else field
        raise problem_at(["body", name], str(exc)) from None
    curve = sci_isolator.transmissibility_complex(
        freq, natural_freq_hz=fit.natural_freq_hz, damping_ratio=fit.damping_ratio
    )
    return schemas.IsolatorIdentifyRead(
        natural_freq_hz=fit.natural_freq_hz,
        damping_ratio=fit.damping_ratio,
        peak_freq_hz=fit.peak_freq_hz,
        peak_transmissibility=fit.peak_transmissibility,
        method=fit.method,  # type: ignore[arg-type]
        kind=fit.kind,  # type: ignore[arg-type]
        relative_rms_residual=fit.relative_rms_residual,
        half_power_natural_freq_hz=fit.half_power_natural_freq_hz,
        half_power_damping_ratio=fit.half_power_damping_ratio,
        n_points=fit.n_points,
        freq_hz=_list(freq),
        fitted_transmissibility=_list(np.abs(curve)),
        fitted_phase_deg=_list(np.degrees(np.angle(curve))),
        equation=ISOLATOR_EQUATION,
    )


# --- fitted modes over other figures (issue #20 item 1) ------------------------------------------------


def fitted_modes_of(
    session: Session,
    access: ProjectAccess,
    wheel_fit_id: uuid.UUID,
    component: str | None,
    channel: str | None,
) -> FittedModes:
    """The structural modes one component of a ``wheel_fit`` result found, for the waterfall and Campbell
    figures. The component: ``component`` if given; else ``channel`` (the waterfall's) when the fit has it;
    else the first component with a fitted mode (else the first). A result the caller may not see is refused
    exactly like one that does not exist (:class:`FittedModesRefused`, answered 422 at the parameter)."""
    from dmhub.figures.wheel_modes import fitted_modes_from_summary

    from .dependencies import visible_result

    result = visible_result(session, wheel_fit_id, access)
    if result is None:
        raise FittedModesRefused("wheel_fit_id", f"no wheel_fit result {wheel_fit_id} in this project")
    if result.kind != "wheel_fit":
        raise FittedModesRefused(
            "wheel_fit_id", f"dynamics result {wheel_fit_id} is a {result.kind} result, not a wheel_fit one"
        )
    entries = [c for c in result.summary.get("components", []) if isinstance(c, dict)]
    names = [str(c.get("name")) for c in entries]
    if component is not None:
        if component not in names:
            raise FittedModesRefused(
                "wheel_fit_component",
                f"wheel_fit_component={component!r} is not one of the fitted {', '.join(names) or 'none'}",
            )
        chosen = component
    elif channel is not None and channel in names:
        chosen = channel
    else:
        with_modes = [str(c["name"]) for c in entries if c.get("modes")]
        if not (with_modes or names):
            raise FittedModesRefused("wheel_fit_id", f"wheel_fit result {wheel_fit_id} fitted no component")
        chosen = (with_modes or names)[0]
    entry = entries[names.index(chosen)]
    return FittedModes(
        source_id=str(result.id),
        component=chosen,
        modes=fitted_modes_from_summary(entry.get("modes", [])),
    )


register_fitted_mode_loader("wheel_fit", fitted_modes_of)
