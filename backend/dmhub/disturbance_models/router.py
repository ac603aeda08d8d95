"""HTTP routes of disturbance models: models per equipment, their versions (by hand, built from analyses,
imported), evaluation to spectra and time series, export, and the variation calculator."""

from __future__ import annotations

import re
import uuid
from typing import Annotated, Literal

from fastapi import APIRouter, Body, Query, Request
from fastapi.responses import Response

from dmhub.audit import service as audit
from dmhub.core.bounds import MAX_FREQUENCY_HZ, MAX_SPEED_RPM
from dmhub.core.deps import BlobStoreDep, SessionDep
from dmhub.core.errors import ProblemError
from dmhub.core.http import content_disposition, etag
from dmhub.core.i18n import LangQuery, language_of
from dmhub.core.paging import PageDep
from dmhub.disturbance_models import building, document, figures, nastran, service, variation
from dmhub.disturbance_models.dependencies import (
    EditableModel,
    FMaxQuery,
    FMinQuery,
    ModelReader,
    ModelWriter,
    ReadableModel,
    ReadableVersion,
    SpeedQuery,
    requirement_lines,
)
from dmhub.disturbance_models.lifecycle import allowed_actions
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.disturbance_models.schema_router import schema_url
from dmhub.disturbance_models.schemas import (
    BuildRequest,
    ModelCreate,
    ModelFilters,
    ModelPage,
    ModelRead,
    ModelUpdate,
    SpectrumEvaluation,
    TimeSeriesEvaluation,
    VariationRead,
    VariationRequest,
    VersionCreate,
    VersionRead,
    VersionSummaryPage,
)
from dmhub.equipment.dependencies import EditableEquipment
from dmhub.equipment.models import Equipment
from dmhub.figures.localize import localize_figure
from dmhub.science.representations import SpeedSpectrum
from dmhub.science.units import RAD_S_PER_RPM

router = APIRouter(prefix="/projects/{project_id}", tags=["models"])


def _read(session: SessionDep, model: DisturbanceModel) -> ModelRead:
    counts = service.version_counts(session, [model.id])
    states = service.version_states(session, [model.id])
    return service.model_read(model, counts.get(model.id, (0, None)), states.get(model.id, (None, None)))


def _actions(access: ModelReader, version: ModelVersion) -> list[str]:
    return allowed_actions(version.state, access.permissions)


@router.get("/models")
def models_list(
    access: ModelReader, session: SessionDep, filters: Annotated[ModelFilters, Query()]
) -> ModelPage:
    """The project's disturbance models, oldest first, filtered (a supplier sees only its organisation's):
    ``?state=approved`` the models a pipeline may fetch, ``&updated_since=…`` those changed since its last
    run."""
    items, total = service.list_models(
        session=session,
        project_id=access.project.id,
        organisation_id=access.organisation_scope,
        filters=filters,
    )
    counts = service.version_counts(session, [m.id for m in items])
    states = service.version_states(session, [m.id for m in items])
    return ModelPage.of(
        [service.model_read(m, counts.get(m.id, (0, None)), states.get(m.id, (None, None))) for m in items],
        total=total,
        limit=filters.limit,
        offset=filters.offset,
    )


@router.post("/equipment/{equipment_id}/models", status_code=201)
def models_create(
    body: ModelCreate, equipment: EditableEquipment, access: ModelWriter, session: SessionDep
) -> ModelRead:
    """A disturbance model of this equipment for one requirement item; it has no version yet."""
    model = service.create_model(
        session=session, equipment=equipment, data=body, actor_id=access.principal.user.id
    )
    audit.record(
        session,
        access.principal,
        "model.created",
        model,
        details={"model_id": str(model.id), "name": model.name, "item": model.item},
    )
    return service.model_read(model)


@router.get("/models/{model_id}")
def models_get(model: ReadableModel, session: SessionDep) -> ModelRead:
    """One disturbance model with its version counts and states."""
    return _read(session, model)


@router.patch("/models/{model_id}")
def models_update(
    body: ModelUpdate, model: EditableModel, access: ModelWriter, session: SessionDep
) -> ModelRead:
    """Rename or describe a model (its versions do not change)."""
    model = service.update_model(session=session, model=model, data=body)
    audit.record(
        session,
        access.principal,
        "model.updated",
        model,
        details={"model_id": str(model.id), "fields": sorted(body.model_fields_set)},
    )
    return _read(session, model)


@router.get("/models/{model_id}/versions")
def models_versions_list(
    model: ReadableModel, access: ModelReader, session: SessionDep, page: PageDep
) -> VersionSummaryPage:
    """The model's versions, oldest first, with the review actions the caller may apply to each."""
    return VersionSummaryPage.from_list(
        [
            service.version_summary(v, _actions(access, v))
            for v in service.list_versions(session=session, model=model)
        ],
        page,
    )


def _created(
    session: SessionDep, access: ModelWriter, model: DisturbanceModel, new: service.NewVersion
) -> VersionRead:
    version = service.create_version(session=session, model=model, new=new, actor_id=access.principal.user.id)
    audit.record(
        session,
        access.principal,
        "model_version.created",
        version,
        project_id=model.project_id,  # a version has no project_id: without it the project log misses it
        details={
            "model_id": str(model.id),
            "number": version.number,
            "method": new.provenance.get("method"),
            "content_sha256": version.content_sha256,
        },
    )
    return service.version_read(version, _actions(access, version))


@router.post("/models/{model_id}/versions", status_code=201)
def models_versions_create(
    body: VersionCreate, model: EditableModel, access: ModelWriter, session: SessionDep
) -> VersionRead:
    """A new draft version with one representation per axis. Each representation is checked by the
    science (a bad one answers 422 naming ``["body", "representations", i, field]``) and stored in its
    normalised form, so what is read back is exactly what the evaluation uses."""
    reps = service.parse_representations(body.representations)
    new = service.NewVersion(
        representations=service.stored(reps),
        conditions=body.conditions.model_dump(mode="json"),
        variation=service.parse_variation(body.variation, ["body", "variation"]),
        provenance={
            "method": "manual",
            "sources": service.analysis_sources(
                session, access, body.source_analysis_ids, ["body", "source_analysis_ids"]
            ),
        },
        notes=body.notes,
    )
    return _created(session, access, model, new)


@router.post("/models/{model_id}/build-version", status_code=201)
def models_versions_build(
    body: Annotated[BuildRequest, Body()],
    model: EditableModel,
    access: ModelWriter,
    session: SessionDep,
    blobs: BlobStoreDep,
) -> VersionRead:
    """A new draft version built from analysis results: ``source`` ``lines`` (line spectrum), ``spectrum``
    (PSD / narrowband envelope of several runs or units, ``variation`` says how they are combined),
    ``statistics`` (table 6.3.4-1) or ``waterfall`` (speed dependent: ``mode`` ``per_order`` a harmonic
    model, ``per_speed`` a spectrum per measured speed). The sources, their content hashes and the
    parameters are recorded in the version's provenance."""
    new = building.build(session=session, access=access, blobs=blobs, model=model, body=body)
    return _created(session, access, model, new)


@router.post("/models/{model_id}/import-version", status_code=201)
def models_versions_import(
    body: document.DisturbanceModelDocument, model: EditableModel, access: ModelWriter, session: SessionDep
) -> VersionRead:
    """A new draft version from an exported ``dmhub.disturbance-model/1`` document (``…/export?format=json``).
    When the document has ``content_sha256`` it must match its content; the document's model, version
    and provenance are recorded in the new version's provenance."""
    new = document.imported(body, model)
    return _created(session, access, model, new)


@router.get("/models/{model_id}/versions/{version_id}")
def models_versions_get(version: ReadableVersion, access: ModelReader) -> VersionRead:
    """One version of a model: representations, conditions of use, provenance, review actions."""
    return service.version_read(version, _actions(access, version))


@router.get("/models/{model_id}/versions/{version_id}/spectrum")
def models_versions_spectrum(
    version: ReadableVersion,
    quantity: Annotated[
        Literal["psd", "narrowband_rms", "line_0p", "line_rms"],
        Query(description="what to evaluate: a binned spectrum (psd, narrowband_rms) or lines"),
    ] = "narrowband_rms",
    f_min_hz: FMinQuery = 0.0,
    f_max_hz: FMaxQuery = 1000.0,
    delta_f_hz: Annotated[
        float,
        Query(
            gt=0,
            le=MAX_FREQUENCY_HZ,
            description="bin width Δf [Hz]: the grid k·Δf and the narrowband RMS bins",
        ),
    ] = 1.0,
    speed_rpm: SpeedQuery = None,
    axis: Annotated[list[str] | None, Query(description="only these axes (repeat the parameter)")] = None,
) -> SpectrumEvaluation:
    """The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz, f_max_hz], or the lines (0-p or rms). Lines have no
    PSD and continuous spectra no lines: those requests answer 422 naming both."""
    return service.evaluate_spectrum(
        version,
        quantity=quantity,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        delta_f_hz=delta_f_hz,
        speed_rpm=speed_rpm,
        axes=axis,
    )


# the query of a time-series evaluation, shared by the series and its figure
FsQuery = Annotated[float, Query(gt=0, le=1_000_000, description="sampling rate [Hz]")]
DurationQuery = Annotated[float, Query(gt=0, le=100_000, description="record length [s]")]
PhaseSeedQuery = Annotated[
    int | None,
    Query(
        ge=0,
        le=2**62,
        description="draw the phases at random from this seed (axis i uses seed + i); default the model's own phases",
    ),
]
AxesQuery = Annotated[list[str] | None, Query(description="only these axes")]


@router.get("/models/{model_id}/versions/{version_id}/time-series")
def models_versions_time_series(
    version: ReadableVersion,
    fs_hz: FsQuery,
    duration_s: DurationQuery,
    phase_seed: PhaseSeedQuery = None,
    speed_rpm: SpeedQuery = None,
    axis: AxesQuery = None,
) -> TimeSeriesEvaluation:
    """The version as a time series at ``fs_hz`` for ``duration_s``, with the phases as given or random
    from a recorded seed (each axis reports the phases and seed it used)."""
    return service.evaluate_time_series(
        version, fs_hz=fs_hz, duration_s=duration_s, phase_seed=phase_seed, speed_rpm=speed_rpm, axes=axis
    )


@router.get("/models/{model_id}/versions/{version_id}/time-series/figure")
def models_versions_time_series_figure(
    request: Request,
    version: ReadableVersion,
    session: SessionDep,
    fs_hz: FsQuery,
    duration_s: DurationQuery,
    phase_seed: PhaseSeedQuery = None,
    speed_rpm: SpeedQuery = None,
    axis: AxesQuery = None,
    max_points: Annotated[
        int, Query(ge=2, le=20000, description="at most this many points per axis (min/max envelope)")
    ] = 4000,
    lang: LangQuery = None,
) -> dict[str, object]:
    """The version evaluated like ``…/time-series`` as the standard time-series figure
    (:func:`dmhub.figures.timeseries_figure`): one row per unit (forces in N together, torques in N m
    together), time [s] below, each axis decimated on the server to a min/max envelope of at most
    ``max_points`` points so no peak is lost. ``layout.meta.axes`` carries what ``…/time-series`` reports
    per axis (samples, phase source and seed)."""
    model = service.get_model(session=session, model_id=version.model_id)
    assert model is not None
    evaluation = service.evaluate_time_series(
        version, fs_hz=fs_hz, duration_s=duration_s, phase_seed=phase_seed, speed_rpm=speed_rpm, axes=axis
    )
    phases = "the model's phases" if phase_seed is None else f"random phases, seed {phase_seed}"
    figure = figures.time_series_figure(
        evaluation,
        title=f"{model.name} v{version.number} — time series at {fs_hz:g} Hz, {phases}",
        max_points=max_points,
        extra_meta={"version_id": str(version.id), "phase_seed": phase_seed, "speed_rpm": speed_rpm},
    )
    return localize_figure(figure, language_of(request.headers, lang))


@router.get("/models/{model_id}/versions/{version_id}/figure")
def models_versions_figure(
    request: Request,
    version: ReadableVersion,
    session: SessionDep,
    access: ModelReader,
    quantity: Annotated[
        Literal["psd", "narrowband_rms", "line_0p", "line_rms"], Query(description="what to plot")
    ] = "narrowband_rms",
    f_min_hz: Annotated[float, Query(ge=0, le=MAX_FREQUENCY_HZ)] = 0.0,
    f_max_hz: Annotated[float, Query(gt=0, le=MAX_FREQUENCY_HZ)] = 1000.0,
    delta_f_hz: Annotated[float, Query(gt=0, le=MAX_FREQUENCY_HZ)] = 1.0,
    speed_rpm: Annotated[float | None, Query(ge=-MAX_SPEED_RPM, le=MAX_SPEED_RPM)] = None,
    axis: Annotated[list[str] | None, Query()] = None,
    requirement_set_id: Annotated[
        uuid.UUID | None, Query(description="draw this requirement set's envelopes (same quantity) too")
    ] = None,
    max_points: Annotated[int, Query(ge=16, le=20000)] = 2000,
    lang: LangQuery = None,
) -> dict[str, object]:
    """The version evaluated like ``…/spectrum`` as the standard plotly figure: a spectrum per axis (one
    row each) or a stem plot of the lines, optionally with a requirement set's envelope lines."""
    model = service.get_model(session=session, model_id=version.model_id)
    assert model is not None
    evaluation = service.evaluate_spectrum(
        version,
        quantity=quantity,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        delta_f_hz=delta_f_hz,
        speed_rpm=speed_rpm,
        axes=axis,
    )
    envelopes = []
    if requirement_set_id is not None:
        lines = requirement_lines(session, requirement_set_id, access)
        if lines is None:
            raise ProblemError(
                422,
                f"there is no requirement set {requirement_set_id} in this project",
                errors=[{"loc": ["query", "requirement_set_id"], "msg": "not found"}],
            )
        envelopes = figures.envelopes_of(lines, [a.axis for a in evaluation.axes], quantity)
    title = f"{model.name} v{version.number}"
    figure = figures.version_figure(evaluation, title=title, envelopes=envelopes, max_points=max_points)
    return localize_figure(figure, language_of(request.headers, lang))


@router.get("/models/{model_id}/versions/{version_id}/speed-figure")
def models_versions_speed_figure(
    request: Request,
    version: ReadableVersion,
    session: SessionDep,
    axis: Annotated[
        str | None, Query(max_length=128, description="the speed-spectrum axis (default the version's first)")
    ] = None,
    colour_scale: Annotated[
        Literal["db", "linear"], Query(description="colour as dB (10·log10 PSD, 20·log10 rms) or linear")
    ] = "db",
    max_bins: Annotated[int, Query(ge=16, le=8192, description="frequency columns at most")] = 1024,
    lang: LangQuery = None,
) -> dict[str, object]:
    """The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap
    (frequency [Hz] across, speed [rpm] up, colour the model's PSD or narrowband RMS): the measurements
    themselves, without interpolation. ``…/figure?speed_rpm=`` draws the spectrum at one speed
    (interpolated in power between the measured ones)."""
    model = service.get_model(session=session, model_id=version.model_id)
    assert model is not None
    reps = service.representations_of(version)
    language = language_of(request.headers, lang)
    if axis is None and not any(isinstance(r, SpeedSpectrum) for r in reps):
        return localize_figure(
            figures.no_speed_spectrum_figure(
                title=f"{model.name} v{version.number}",
                axes=[f"{r.axis} ({r.kind})" for r in reps],
                extra_meta={"version_id": str(version.id)},
            ),
            language,
        )
    rep = service.speed_spectrum_of(version, axis)
    figure = figures.speed_spectrum_figure(
        rep,
        title=f"{model.name} v{version.number} — {rep.axis} per speed",
        colour_scale=colour_scale,
        max_bins=max_bins,
        extra_meta={"version_id": str(version.id)},
    )
    return localize_figure(figure, language)


def _filename(model: str, number: int, suffix: str) -> str:
    stem = re.sub(r"[^A-Za-z0-9._-]+", "_", model).strip("_") or "model"
    return f"{stem}-v{number}.{suffix}"


@router.get(
    "/models/{model_id}/versions/{version_id}/export",
    response_class=Response,
    responses={
        200: {
            "model": document.ExportedDocument,
            "content": {
                "application/json": {},
                "text/csv": {},
                "application/x-matlab-data": {},
                "application/x-hdf5": {},
                "text/plain": {},
            },
            "description": "the version in the chosen format (dmhub.disturbance-model/1)",
        }
    },
)
def models_versions_export(
    request: Request,
    version: ReadableVersion,
    session: SessionDep,
    format: Annotated[
        Literal["json", "csv", "mat", "h5", "bdf"],
        Query(description="json, csv (every axis, or one with axis), mat, h5 or bdf (NASTRAN bulk data)"),
    ] = "json",
    axis: Annotated[
        str | None,
        Query(
            max_length=128,
            description="csv: one axis in the per-axis layout (without: one CSV of every axis)",
        ),
    ] = None,
    grid_id: Annotated[
        int,
        Query(ge=1, le=99_999_999, description="bdf: the GRID the interface DOFs (Fx … Mz = 1 … 6) act at"),
    ] = 1,
    first_id: Annotated[
        int,
        Query(
            ge=1, le=99_999_000, description="bdf: the first id of the DLOAD/RLOAD2/DAREA/TABLED1/RANDPS sets"
        ),
    ] = 1000,
    speed_rpm: Annotated[
        float | None,
        Query(
            ge=-MAX_SPEED_RPM,
            le=MAX_SPEED_RPM,
            description="bdf: the speed [rpm] to evaluate a harmonic model or speed spectrum at",
        ),
    ] = None,
    table: Annotated[
        Literal["representation", "cross_spectra"],
        Query(
            description="csv: an axis's representation (default) or the cross-spectral matrix (long: frequency, "
            "axis_i, axis_j, re, im, unit, phase_rad, coherence)"
        ),
    ] = "representation",
) -> Response:
    """The version for system analyses: the versioned JSON document ``dmhub.disturbance-model/1`` (re-imports
    exactly), CSV per axis (or the cross-spectral matrix), MATLAB .mat or HDF5 (layouts in
    :mod:`dmhub.disturbance_models.document`)."""
    model = service.get_model(session=session, model_id=version.model_id)
    assert model is not None
    equipment = session.get(Equipment, model.equipment_id)
    assert equipment is not None
    doc = document.document(version, model, equipment, schema_url=schema_url(request))
    axes = document.axes_of(doc)
    if table == "cross_spectra":
        if format != "csv":
            raise ProblemError(
                422,
                "table applies to format=csv; json, mat and h5 hold the cross-spectral matrix already",
                errors=[{"loc": ["query", "table"], "msg": "only with format=csv"}],
            )
        if version.cross_spectra is None:
            raise ProblemError(
                422,
                "this version has no cross-spectral matrix (build it from spectrum analyses with cross_spectra)",
                errors=[{"loc": ["query", "table"], "msg": "the version has no cross_spectra"}],
            )
        content, media, suffix = document.export_bytes(doc, format, None, table)
        return Response(
            content,
            media_type=media,
            headers={
                "Content-Disposition": f'attachment; filename="{_filename(model.name, version.number, suffix)}"',
                "ETag": f'"{version.content_sha256}-csv-cross_spectra"',
            },
        )
    if format == "csv" and axis is not None and axis not in axes:
        raise ProblemError(
            422,
            f"axis must be one of {', '.join(axes)} (or left out: one CSV of every axis)",
            errors=[{"loc": ["query", "axis"], "msg": f"one of {', '.join(axes)}"}],
        )
    if format == "bdf":
        speed = None if speed_rpm is None else speed_rpm * RAD_S_PER_RPM
        try:
            text = nastran.bdf_text(doc, grid_id=grid_id, first_id=first_id, speed_rad_s=speed)
        except ValueError as exc:  # NastranError, or the science refusing the speed
            loc = "speed_rpm" if "speed" in str(exc) else "format"
            raise ProblemError(422, str(exc), errors=[{"loc": ["query", loc], "msg": str(exc)}]) from None
        return Response(
            text.encode("ascii", "replace"),
            media_type="text/plain; charset=us-ascii",
            headers={
                "Content-Disposition": content_disposition(_filename(model.name, version.number, "bdf")),
                "ETag": etag(version.content_sha256, format, str(grid_id), str(first_id), repr(speed_rpm)),
            },
        )
    content, media, suffix = document.export_bytes(doc, format, axis)
    headers = {
        "Content-Disposition": content_disposition(_filename(model.name, version.number, suffix)),
        "ETag": etag(version.content_sha256, format, axis or ""),
    }
    if format == "csv" and axis is None:  # the one CSV: its metadata is the JSON document
        sidecar = request.url.remove_query_params(["axis", "format"]).include_query_params(format="json")
        headers["Link"] = f'<{sidecar}>; rel="describedby"; type="application/json"'
    return Response(content, media_type=media, headers=headers)


@router.post("/variation")
def models_variation(body: VariationRequest, _access: ModelReader) -> VariationRead:
    """Combine several units or runs of one axis (table 6.3.5-1): worst-case, margin (nominal × factor or
    + percent %) or statistical (mean + kσ, RMS), per bin on one grid or per line matched by frequency.
    Instant; nothing is stored."""
    return variation.calculate(body)
