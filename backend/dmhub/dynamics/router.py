"""HTTP routes of the dynamics models.

Instant evaluations (no job, nothing stored): bearing frequencies and the static mass matrix of an
equipment, whirl frequencies, the Campbell diagram with its crossing speeds and figure, the isolator
transmissibility (with lines carried through it and the vector sum of several gyros), the cryocooler residual
force, the stepper waveform and lines, and the evaluation of any representation dict (§6.3 kinds and the
dynamics models), and the dynamic mass from modal data (eq. II.1-35). The fits, maps and long evaluations are
jobs (``POST …/jobs`` with ``kind`` ``wheel_fit``, ``gyro_validity`` or ``dynamics_evaluate``); their results
are read here.
"""

from __future__ import annotations

import uuid
from typing import Annotated, Literal

from fastapi import APIRouter, Depends, Query, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import Response

from dmhub.analyses.download import DATA_RESPONSES, DataFormat, DataTable, data_response
from dmhub.core.bounds import MAX_SPEED_RPM
from dmhub.core.deps import BlobStoreDep, SessionDep, SettingsDep
from dmhub.core.errors import NotFound, ProblemError
from dmhub.core.i18n import LangQuery, language_of
from dmhub.core.openapi import problem_responses
from dmhub.core.paging import PageDep
from dmhub.core.storage import staged_body
from dmhub.equipment.dependencies import ReadableEquipment
from dmhub.equipment.models import Equipment
from dmhub.figures.localize import localize_figure
from dmhub.jobs.results import rows_page
from dmhub.measurements.dependencies import visible_recording, visible_run
from dmhub.measurements.models import Recording

from . import mass, recordings, schemas, service
from .dependencies import DynamicsReader, ReadableResult
from .models import DynamicsResult

router = APIRouter(prefix="/projects/{project_id}", tags=["dynamics"])


# --- equipment ----------------------------------------------------------------------------------------------


@router.get("/equipment/{equipment_id}/dynamics/bearing-frequencies")
def dynamics_bearing_frequencies(
    equipment: ReadableEquipment,
    _access: DynamicsReader,
    speed_rpm: Annotated[
        float,
        Query(
            ge=-MAX_SPEED_RPM,
            le=MAX_SPEED_RPM,
            description="shaft speed [rpm]; the sign is the sense of rotation",
        ),
    ],
    rotating_ring: Annotated[
        Literal["inner", "outer"] | None, Query(description="default: the bearing's own setting")
    ] = None,
) -> schemas.BearingFrequenciesRead:
    """Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed
    (eqs. 10.1.2-1 … -4), with each line's order h (its multiple of the shaft speed)."""
    return service.bearing_frequencies(equipment, speed_rpm=speed_rpm, rotating_ring=rotating_ring)


@router.get("/equipment/{equipment_id}/dynamics/static-mass-matrix")
def dynamics_static_mass_matrix(
    equipment: ReadableEquipment, _access: DynamicsReader
) -> schemas.StaticMassRead:
    """The 6×6 static mass matrix about the interface reference point from the equipment's mass, centre of
    mass and inertia tensor (eq. II.1-38)."""
    return service.static_mass(equipment)


# --- instant evaluations ------------------------------------------------------------------------------------


@router.post("/dynamics/whirl")
def dynamics_whirl(body: schemas.WhirlRequest, _access: DynamicsReader) -> schemas.WhirlRead:
    """Forward and backward rocking whirl frequencies against speed (eq. V-9), with the identities
    ω_f·ω_b = k_θ/I_rr and ω_f − ω_b = Ω·I_zz/I_rr."""
    return service.whirl(body)


@router.post("/dynamics/campbell")
def dynamics_campbell(
    request: Request, body: schemas.CampbellRequest, access: DynamicsReader, session: SessionDep
) -> schemas.CampbellRead:
    """The Campbell diagram (whirl branches, radial mode and harmonic rays against speed) with the speeds
    where each ray crosses a branch — closed forms of eqs. V-2/V-21 and the numerical roots on the grid —
    and its plotly figure; with ``wheel_fit_id`` the structural modes that wheel fit found drawn over it
    (a result the caller may not see is refused like one that does not exist, 422 at the field)."""
    out = service.campbell(body, session=session, access=access)
    if out.figure is not None:  # in the language of Accept-Language
        out.figure = localize_figure(out.figure, language_of(request.headers))
    return out


@router.post("/dynamics/isolator")
def dynamics_isolator(body: schemas.IsolatorRequest, _access: DynamicsReader) -> schemas.IsolatorRead:
    """Transmissibility of a spring–mass–damper isolator (eq. 10.2.2.2-5), its true peak and the manual's
    ω_n·sqrt(1 − 2ζ²); lines (a gyro's spin-rate line) carried through it; the vector-sum bound of several
    gyros' imbalance forces."""
    return service.isolator(body)


@router.post("/dynamics/cryocooler")
def dynamics_cryocooler(body: schemas.CryocoolerRequest, _access: DynamicsReader) -> schemas.CryocoolerRead:
    """Residual axial force of two opposed drive mechanisms with asymmetries (fig. 10.3.1.2-2): the linear
    closed form and the lines at n·f_drive (harmonics from a quadratic / cubic spring)."""
    return service.cryocooler(body)


@router.post("/dynamics/stepper")
def dynamics_stepper(body: schemas.StepperRequest, _access: DynamicsReader) -> schemas.StepperRead:
    """A stepping-motor drive's interface torque from rest (decimated to ``max_points``) and its
    steady-state lines at multiples of the pulse rate (§10.4)."""
    return service.stepper(body)


@router.post("/dynamics/evaluate")
def dynamics_evaluate(body: schemas.EvaluateRequest, _access: DynamicsReader) -> schemas.EvaluateRead:
    """Evaluate a representation dict — any kind of §6.3 or a dynamics model (wheel_analytical_model,
    isolated_gyro_lines, cryocooler_opposed_pair, stepper_drive) — to lines, a binned spectrum or a time
    series, without storing anything."""
    return service.evaluate(body)


# --- results ------------------------------------------------------------------------------------------------


@router.get("/dynamics/results")
def dynamics_results_list(
    access: DynamicsReader,
    session: SessionDep,
    page: PageDep,
    equipment_id: Annotated[uuid.UUID | None, Query(description="only this equipment's")] = None,
    kind: Annotated[schemas.DynamicsKind | None, Query(description="only this kind")] = None,
) -> schemas.DynamicsResultPage:
    """The project's dynamics results, newest first (a supplier sees only its organisation's)."""
    return rows_page(
        session,
        DynamicsResult,
        schemas.DynamicsResultPage,
        schemas.DynamicsResultListItem,
        access=access,
        page=page,
        equipment_id=equipment_id,
        kind=kind,
    )


@router.get("/dynamics/results/{dynamics_result_id}")
def dynamics_results_get(result: ReadableResult, blobs: BlobStoreDep) -> schemas.DynamicsResultRead:
    """One result: parameters as requested and as used, inputs with their hashes, software version and the
    summary (values with their units: harmonic tables with C in kg m / kg m² and per Hz², imbalance in
    kg m / kg m² and g·cm / g·cm², or the E_s map)."""
    return service.result_read(blobs=blobs, result=result)


@router.get(
    "/dynamics/results/{dynamics_result_id}/data",
    response_class=Response,
    responses=DATA_RESPONSES,
)
def dynamics_results_data(
    result: ReadableResult,
    blobs: BlobStoreDep,
    format: DataFormat = "h5",
    table: DataTable = None,
) -> Response:
    """The result arrays: the stored HDF5 blob, or one table as CSV with units in the header."""
    return data_response(
        blobs, result, stem=f"{result.kind}-{result.id}", what="dynamics result", format=format, table=table
    )


@router.get("/dynamics/results/{dynamics_result_id}/figure")
def dynamics_results_figure(
    request: Request,
    result: ReadableResult,
    blobs: BlobStoreDep,
    component: Annotated[
        str | None,
        Query(
            max_length=128,
            description="wheel_fit: the component (default the first); dynamics_evaluate: one axis (default all)",
        ),
    ] = None,
    view: Annotated[
        Literal["time_series", "spectrum", "lines", "amplitude", "amplification"] | None,
        Query(
            description="dynamics_evaluate: which output (default the first computed); wheel_fit: amplitude "
            "(default, amplitudes against speed with the fitted model) or amplification (A/(C·Ω²) against "
            "frequency with the fitted structural modes)"
        ),
    ] = None,
    max_points: Annotated[
        int, Query(ge=16, le=200000, description="dynamics_evaluate: points per trace at most")
    ] = 4000,
    lang: LangQuery = None,
) -> dict[str, object]:
    """The plotly figure: the E_s heatmap per β with the validity contour (gyro_validity), the fitted
    amplitudes against speed with the C·Ω² curves of one component (wheel_fit), or the evaluated time series
    (min/max envelope), spectrum (per-bucket maxima) or lines (dynamics_evaluate)."""
    try:
        figure = service.result_figure(
            blobs=blobs, result=result, component=component, view=view, max_points=max_points
        )
    except ValueError as exc:
        loc = "view" if str(exc).startswith("view") else "component"
        raise ProblemError(422, str(exc), errors=[{"loc": ["query", loc], "msg": str(exc)}]) from None
    return localize_figure(figure, language_of(request.headers, lang))


@router.get("/dynamics/results/{dynamics_result_id}/lines")
def dynamics_results_lines(
    result: ReadableResult,
    component: Annotated[
        str, Query(max_length=128, min_length=1, description="the fitted component (Fx … Mz)")
    ],
    speed_rpm: Annotated[
        float, Query(ge=-MAX_SPEED_RPM, le=MAX_SPEED_RPM, description="wheel speed [rpm] (measured or not)")
    ],
    quantity: Annotated[Literal["line_0p", "line_rms"], Query()] = "line_0p",
    extrapolate: Annotated[bool, Query(description="allow speeds outside the measured range")] = False,
) -> schemas.LinesRead:
    """The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω² (the model's phases are unknown)."""
    return service.fitted_lines(
        result, component=component, speed_rpm=speed_rpm, quantity=quantity, extrapolate=extrapolate
    )


# --- recordings: loss torque and zero crossing --------------------------------------------------------------
# ``{recording_id}``'s visibility check is the measurements' one (a supplier sees its own organisation's).


def _readable_recording(
    recording_id: uuid.UUID, access: DynamicsReader, session: SessionDep
) -> tuple[Recording, Equipment]:
    recording = visible_recording(session, recording_id, access)
    found = None if recording is None else visible_run(session, recording.run_id, access)
    if recording is None or found is None:
        raise NotFound("recording")
    from dmhub.measurements.spectra import require_time_series

    require_time_series(recording, "a dynamics evaluation")  # measured spectra hold no samples
    return recording, found[2]


DynamicsRecording = Annotated[tuple[Recording, Equipment], Depends(_readable_recording)]


@router.post("/recordings/{recording_id}/dynamics/loss-torque")
def dynamics_loss_torque(
    body: schemas.LossTorqueRequest, found: DynamicsRecording, blobs: BlobStoreDep
) -> schemas.LossTorqueRead:
    """Loss-torque variation from a tachometer channel (§10.1.3.3): per-revolution periods → speed →
    ΔT = I_zz·dω/dt, band-pass filtered; max − min, rms and the 0-p amplitude spectrum (decimated), in N m.
    I_zz defaults to the wheel's ``rotor_izz_kgm2``."""
    recording, equipment = found
    return recordings.loss_torque(blobs=blobs, recording=recording, equipment=equipment, body=body)


@router.post("/recordings/{recording_id}/dynamics/zero-crossing")
def dynamics_zero_crossing(
    body: schemas.ZeroCrossingRequest, found: DynamicsRecording, blobs: BlobStoreDep
) -> schemas.ZeroCrossingRead:
    """Zero-crossing friction step (mean after − before) and ripple max − min of a torque channel around the
    first sign change of a speed channel (§10.1.3.4, fig. 10.1.3.4-2)."""
    return recordings.zero_crossing(blobs=blobs, recording=found[0], body=body)


# --- isolator identification, coupled response --------------------------------------------------------------


@router.post("/dynamics/isolator/identify")
def dynamics_isolator_identify(
    body: schemas.IsolatorIdentifyRequest, _access: DynamicsReader
) -> schemas.IsolatorIdentifyRead:
    """ω_n and ζ of a spring–mass–damper isolator from a measured |T| or complex FRF (§10.2.2.2): the
    half-power estimate or a least-squares fit of eq. 10.2.2.2-5, with the fitted curve at ``freq_hz``."""
    return service.isolator_identify(body)


@router.post("/dynamics/coupled-response")
def dynamics_coupled_response(
    body: schemas.CoupledResponseRequest, _access: DynamicsReader
) -> schemas.CoupledResponseRead:
    """The coupled analysis of N sources on a structure (eqs. 6.4-1, I.4-1) per frequency: interface force
    F₂ = ˢM(ˢM + ᴰM)⁻¹ᴰW, interface acceleration A₂ and, when ˢG is given, A₁ = ˢG·A₂. Complex arrays are
    given as ``re`` / ``im``; for large inputs upload an HDF5 file to ``…/coupled-response/hdf5``."""
    return mass.coupled_response(body)


@router.post(
    "/dynamics/dynamic-mass",
    responses={
        200: {
            "content": {"application/x-hdf5": {"schema": {"type": "string", "format": "binary"}}},
            "description": "M(ω) as JSON, or with ?format=h5 as HDF5:\n\n" + mass.DYNAMIC_MASS_LAYOUT,
        }
    },
)
def dynamics_dynamic_mass(
    body: schemas.DynamicMassRequest,
    _access: DynamicsReader,
    format: Annotated[
        Literal["json", "h5"],
        Query(description="json, or h5: a file POST …/dynamics/coupled-response/hdf5 reads"),
    ] = "json",
) -> schemas.DynamicMassRead:
    """The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data (eq. II.1-35): natural frequencies,
    damping ratios and effective masses (or coupling vectors δ_i and modal masses μ_i, M_ei = δ_i·δ_iᵀ/μ_i),
    with the static mass M_S or the residual mass M_R = M_S − Σ M_ei. Complex values as re / im (and |M|,
    phase in degrees); units kg, kg m, kg m². ``format=h5`` answers the HDF5 file of the coupled-response
    input layout (``source_dynamic_mass`` or ``structure_dynamic_mass`` by ``role``). Nothing is stored."""
    if format == "h5":
        return Response(  # type: ignore[return-value]
            mass.dynamic_mass_hdf5(body),
            media_type="application/x-hdf5",
            headers={"Content-Disposition": f'attachment; filename="{body.role}-dynamic-mass.h5"'},
        )
    return mass.dynamic_mass(body)


@router.post(
    "/dynamics/coupled-response/hdf5",
    responses=problem_responses(413),
    openapi_extra={
        "requestBody": {
            "content": {"application/x-hdf5": {"schema": {"type": "string", "format": "binary"}}},
            "description": mass.COUPLED_LAYOUT,
        }
    },
)
async def dynamics_coupled_response_hdf5(
    request: Request,
    _access: DynamicsReader,
    blobs: BlobStoreDep,
    settings: SettingsDep,
    filename: Annotated[str, Query(min_length=1, max_length=1000, description="the file's name")],
    dof_per_source: Annotated[int, Query(ge=1, le=6, description="interface DOF of one source")] = 6,
) -> schemas.CoupledResponseRead:
    """The coupled analysis (eqs. 6.4-1, I.4-1) from an HDF5 file sent as the raw body: datasets
    ``freq_hz`` (n_freq,), ``structure_dynamic_mass`` (n_freq, n, n), ``source_dynamic_mass`` (n_freq, n, n)
    or per-source blocks (N, n_freq, d, d), ``blocked_force`` (n_freq, n), optional ``structure_transfer``
    (n_freq, M, n); complex datasets native complex or real. Nothing is stored."""
    async with staged_body(
        blobs, request.stream(), max_bytes=settings.max_upload_bytes, filename=filename
    ) as staging:
        return await run_in_threadpool(
            mass.coupled_response_hdf5, str(staging), filename=filename, dof_per_source=dof_per_source
        )
