"""HTTP routes of analysis results (the analyses themselves are started as jobs: ``POST …/jobs`` with
``kind`` one of spectrum, statistics, waterfall, spectrogram, lines, transfer) and the instant
processing-design calculator."""

from __future__ import annotations

import uuid
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request
from fastapi.responses import Response

from dmhub import __version__
from dmhub.core.bounds import MAX_FREQUENCY_HZ
from dmhub.core.deps import BlobStoreDep, SessionDep
from dmhub.core.errors import ProblemError
from dmhub.core.http_cache import (
    REVALIDATE,
    cached_json,
    etag_matches,
    not_modified,
    strong_etag,
)
from dmhub.core.i18n import LangQuery, language_of
from dmhub.core.paging import PageDep
from dmhub.equipment.schemas import EquipmentKind
from dmhub.figures.localize import localize_figure
from dmhub.jobs.results import rows_page
from dmhub.measurements.schemas import Method

from . import service
from .dependencies import AnalysisReader, ReadableAnalysis
from .download import DATA_RESPONSES, DataFormat, DataTable, data_response
from .models import Analysis
from .schemas import (
    AnalysisDefaultsRead,
    AnalysisKind,
    AnalysisListItem,
    AnalysisPage,
    AnalysisRead,
    DesignRead,
    DesignRequest,
)

router = APIRouter(prefix="/projects/{project_id}", tags=["analyses"])


@router.get("/analyses")
def analyses_list(
    access: AnalysisReader,
    session: SessionDep,
    page: PageDep,
    equipment_id: Annotated[uuid.UUID | None, Query(description="only this equipment's")] = None,
    kind: Annotated[AnalysisKind | None, Query(description="only this kind")] = None,
) -> AnalysisPage:
    """The project's analysis results, newest first (a supplier sees only its organisation's)."""
    return rows_page(
        session,
        Analysis,
        AnalysisPage,
        AnalysisListItem,
        access=access,
        page=page,
        equipment_id=equipment_id,
        kind=kind,
    )


@router.get(
    "/analyses/{analysis_id}",
    responses={304: {"description": "the result the If-None-Match ETag names has not changed"}},
)
def analyses_get(
    analysis: ReadableAnalysis, blobs: BlobStoreDep, request: Request, response: Response
) -> AnalysisRead:
    """One result: parameters as requested and as used, inputs with their hashes, software version and the
    summary (values with their units); the arrays are in ``…/data``. A result never changes: send its
    ``ETag`` back in ``If-None-Match`` for a 304."""
    tag = strong_etag("analysis", __version__, str(analysis.id), analysis.result_sha256)
    if etag_matches(request.headers.get("if-none-match"), tag):
        return not_modified(tag, REVALIDATE)  # type: ignore[return-value]
    response.headers["ETag"] = tag
    response.headers["Cache-Control"] = REVALIDATE
    return service.analysis_read(analysis, service.result_listing(blobs=blobs, analysis=analysis))


@router.get(
    "/analyses/{analysis_id}/data",
    response_class=Response,
    responses=DATA_RESPONSES,
)
def analyses_data(
    analysis: ReadableAnalysis,
    blobs: BlobStoreDep,
    format: DataFormat = "h5",
    channel: Annotated[
        list[str] | None, Query(description="only these channels (repeat the parameter)")
    ] = None,
    table: DataTable = None,
) -> Response:
    """The result arrays: the stored HDF5 blob as it is (``format=h5``), a smaller HDF5 with only some
    channels (``channel=…``), or one table as CSV with units in the header (``format=csv``)."""
    return data_response(
        blobs,
        analysis,
        stem=f"{analysis.kind}-{analysis.id}",
        what="analysis",
        format=format,
        table=table,
        channel=channel,
    )


@router.get(
    "/analyses/{analysis_id}/figure",
    responses={304: {"description": "the figure the If-None-Match ETag names has not changed"}},
)
def analyses_figure(
    request: Request,
    analysis: ReadableAnalysis,
    access: AnalysisReader,
    session: SessionDep,
    blobs: BlobStoreDep,
    quantity: Annotated[
        str | None, Query(max_length=128, description="psd, narrowband_rms or amplitude (default per kind)")
    ] = None,
    channel: Annotated[
        str | None,
        Query(
            max_length=128,
            description="waterfall / spectrogram / statistics: the channel (default the first)",
        ),
    ] = None,
    max_points: Annotated[
        int, Query(ge=16, le=20000, description="points per trace / frequency columns")
    ] = 2000,
    f_min_hz: Annotated[float | None, Query(ge=0, le=MAX_FREQUENCY_HZ)] = None,
    f_max_hz: Annotated[float | None, Query(gt=0, le=MAX_FREQUENCY_HZ)] = None,
    speed_index: Annotated[
        int | None,
        Query(ge=0, le=10**6, description="waterfall: the spectrum at this speed row (0 = slowest)"),
    ] = None,
    speed_rpm: Annotated[
        float | None,
        Query(allow_inf_nan=False, description="waterfall: the spectrum at the speed row nearest this [rpm]"),
    ] = None,
    view: Annotated[
        Literal["series", "moving"] | None,
        Query(
            description="statistics: the analysed series with its mean, ±σ, ±3σ bands (series, default) "
            "or the moving-window statistics (moving)"
        ),
    ] = None,
    wheel_fit_id: Annotated[
        uuid.UUID | None,
        Query(
            description="waterfall: draw the structural modes this wheel_fit result (GET …/dynamics/results) "
            "found as dotted red lines (a fixed f_n, or a whirl branch of eq. V-9); a result the caller may "
            "not see is refused like one that does not exist"
        ),
    ] = None,
    wheel_fit_component: Annotated[
        str | None,
        Query(
            min_length=1,
            max_length=128,
            description="which fitted component's modes (default the waterfall's channel, else the first "
            "with a fitted mode)",
        ),
    ] = None,
    order: Annotated[
        str | None,
        Query(
            min_length=1,
            max_length=128,
            description="waterfall: the order cut — the RMS of this order line (its label, e.g. 1N or BPFO) "
            "against speed, summed over the window's main lobe around h·Ω/(2π)",
        ),
    ] = None,
    lang: LangQuery = None,
) -> dict[str, object]:
    """The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result
    (``{"data": [...], "layout": {...}}``, decimated on the server), for ``Plotly.react``. With
    ``speed_index`` or ``speed_rpm`` a waterfall gives the spectrum at that one speed, order frequencies
    marked; with ``wheel_fit_id`` a waterfall shows the structural modes of that wheel fit; with ``order``
    a waterfall gives that order's RMS against speed (an order cut)."""
    from .figures import FigureQueryError, figure_for, statistics_series
    from .overlays import FittedModesRefused, load_fitted_modes

    fitted = None
    if wheel_fit_id is not None:
        result = service.result_data(blobs=blobs, analysis=analysis)
        if channel is not None:
            service.select_channels(result, [channel])
        try:
            fitted = load_fitted_modes(
                session,
                access,
                wheel_fit_id,
                component=wheel_fit_component,
                channel=channel or (result.channels[0] if result.channels else None),
            )
        except FittedModesRefused as exc:
            raise ProblemError(
                422, str(exc), errors=[{"loc": ["query", exc.parameter], "msg": str(exc)}]
            ) from None
    elif wheel_fit_component is not None:
        msg = "wheel_fit_component needs wheel_fit_id"
        raise ProblemError(422, msg, errors=[{"loc": ["query", "wheel_fit_component"], "msg": msg}])
    samples = None
    if analysis.kind == "statistics" and view in (None, "series"):
        samples = statistics_series(session=session, blobs=blobs, analysis=analysis, access=access)

    language = language_of(request.headers, lang)

    def build() -> dict[str, object]:
        result = service.result_data(blobs=blobs, analysis=analysis)
        if channel is not None:
            service.select_channels(result, [channel])
        span = None
        if f_min_hz is not None or f_max_hz is not None:
            freq = result.axes["freq_hz"].values if "freq_hz" in result.axes else None
            lo = (
                f_min_hz
                if f_min_hz is not None
                else (float(freq[1]) if freq is not None and freq.size > 1 else 0.0)
            )
            hi = f_max_hz if f_max_hz is not None else (float(freq[-1]) if freq is not None else lo)
            if not lo < hi:
                raise ProblemError(
                    422,
                    f"f_min_hz={lo:g} must be below f_max_hz={hi:g}",
                    errors=[{"loc": ["query", "f_min_hz"], "msg": "must be below f_max_hz"}],
                )
            span = (lo, hi)
        try:
            figure = figure_for(
                result,
                analysis_id=str(analysis.id),
                quantity=quantity,
                channel=channel,
                max_points=max_points,
                freq_range_hz=span,
                speed_index=speed_index,
                speed_rpm=speed_rpm,
                view=view,
                samples=samples,
                fitted_modes=fitted,
                order=order,
            )
            return localize_figure(figure, language)
        except FigureQueryError as exc:
            loc = ["query", exc.parameter] if exc.parameter != "kind" else ["path", "analysis_id"]
            raise ProblemError(422, str(exc), errors=[{"loc": loc, "msg": str(exc)}]) from None
        except ValueError as exc:
            raise ProblemError(
                422, str(exc), errors=[{"loc": ["query", "quantity"], "msg": str(exc)}]
            ) from None

    # The figure is a function of the immutable result blob, these parameters, the reader's language and
    # the software that draws it: that is its cache key and, hashed, its ETag.
    key = "\x1f".join(
        [
            "analysis-figure",
            __version__,
            str(analysis.id),
            analysis.result_sha256,
            language,
            *(
                f"{name}={value!r}"
                for name, value in (
                    ("quantity", quantity),
                    ("channel", channel),
                    ("max_points", max_points),
                    ("f_min_hz", f_min_hz),
                    ("f_max_hz", f_max_hz),
                    ("speed_index", speed_index),
                    ("speed_rpm", speed_rpm),
                    ("view", view),
                    ("wheel_fit_id", wheel_fit_id),
                    ("wheel_fit_component", wheel_fit_component),
                    ("order", order),
                )
            ),
        ]
    )
    return cached_json(request, request.app.state.figure_cache, key, build)  # type: ignore[return-value]


@router.get("/analysis-defaults")
def analyses_defaults(
    _access: AnalysisReader,
    equipment_kind: Annotated[EquipmentKind, Query(description="the equipment's kind")],
    method: Annotated[Method | None, Query(description="the campaign's measurement method")] = None,
) -> AnalysisDefaultsRead:
    """The processing defaults the server applies for this equipment kind and measurement method (window,
    resolution or segment, overlap, preprocessing, band), with the windows, averages and parameter fields
    of the analysis forms: what a parameter left out (``null``) becomes."""
    return service.analysis_defaults(equipment_kind=equipment_kind, method=method)


@router.post("/design")
def analyses_design(body: DesignRequest, _access: AnalysisReader) -> DesignRead:
    """The processing-design calculator of §8.2 [1]: sampling interval, record length, number of samples,
    zero padding and smoothing for a required accuracy σ/m and effective bandwidth (instant, no job)."""
    return service.design(body)
