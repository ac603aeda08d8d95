from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.analyses_figure_response_analyses_figure import (
    AnalysesFigureResponseAnalysesFigure,
)
from ...models.analyses_figure_view_type_0 import AnalysesFigureViewType0
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    analysis_id: UUID,
    *,
    quantity: None | str | Unset = UNSET,
    channel: None | str | Unset = UNSET,
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    speed_index: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    view: AnalysesFigureViewType0 | None | Unset = UNSET,
    wheel_fit_id: None | Unset | UUID = UNSET,
    wheel_fit_component: None | str | Unset = UNSET,
    order: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_quantity: None | str | Unset
    if isinstance(quantity, Unset):
        json_quantity = UNSET
    else:
        json_quantity = quantity
    params["quantity"] = json_quantity

    json_channel: None | str | Unset
    if isinstance(channel, Unset):
        json_channel = UNSET
    else:
        json_channel = channel
    params["channel"] = json_channel

    params["max_points"] = max_points

    json_f_min_hz: float | None | Unset
    if isinstance(f_min_hz, Unset):
        json_f_min_hz = UNSET
    else:
        json_f_min_hz = f_min_hz
    params["f_min_hz"] = json_f_min_hz

    json_f_max_hz: float | None | Unset
    if isinstance(f_max_hz, Unset):
        json_f_max_hz = UNSET
    else:
        json_f_max_hz = f_max_hz
    params["f_max_hz"] = json_f_max_hz

    json_speed_index: int | None | Unset
    if isinstance(speed_index, Unset):
        json_speed_index = UNSET
    else:
        json_speed_index = speed_index
    params["speed_index"] = json_speed_index

    json_speed_rpm: float | None | Unset
    if isinstance(speed_rpm, Unset):
        json_speed_rpm = UNSET
    else:
        json_speed_rpm = speed_rpm
    params["speed_rpm"] = json_speed_rpm

    json_view: None | str | Unset
    if isinstance(view, Unset):
        json_view = UNSET
    elif isinstance(view, AnalysesFigureViewType0):
        json_view = view.value
    else:
        json_view = view
    params["view"] = json_view

    json_wheel_fit_id: None | str | Unset
    if isinstance(wheel_fit_id, Unset):
        json_wheel_fit_id = UNSET
    elif isinstance(wheel_fit_id, UUID):
        json_wheel_fit_id = str(wheel_fit_id)
    else:
        json_wheel_fit_id = wheel_fit_id
    params["wheel_fit_id"] = json_wheel_fit_id

    json_wheel_fit_component: None | str | Unset
    if isinstance(wheel_fit_component, Unset):
        json_wheel_fit_component = UNSET
    else:
        json_wheel_fit_component = wheel_fit_component
    params["wheel_fit_component"] = json_wheel_fit_component

    json_order: None | str | Unset
    if isinstance(order, Unset):
        json_order = UNSET
    else:
        json_order = order
    params["order"] = json_order

    json_lang: None | str | Unset
    if isinstance(lang, Unset):
        json_lang = UNSET
    else:
        json_lang = lang
    params["lang"] = json_lang

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/analyses/{analysis_id}/figure".format(
            project_id=quote(str(project_id), safe=""),
            analysis_id=quote(str(analysis_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> AnalysesFigureResponseAnalysesFigure | Any | Problem | None:
    if response.status_code == 200:
        response_200 = AnalysesFigureResponseAnalysesFigure.from_dict(response.json())

        return response_200

    if response.status_code == 304:
        response_304 = cast(Any, None)
        return response_304

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 403:
        response_403 = Problem.from_dict(response.json())

        return response_403

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 500:
        response_500 = Problem.from_dict(response.json())

        return response_500

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[AnalysesFigureResponseAnalysesFigure | Any | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    analysis_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: None | str | Unset = UNSET,
    channel: None | str | Unset = UNSET,
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    speed_index: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    view: AnalysesFigureViewType0 | None | Unset = UNSET,
    wheel_fit_id: None | Unset | UUID = UNSET,
    wheel_fit_component: None | str | Unset = UNSET,
    order: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> Response[AnalysesFigureResponseAnalysesFigure | Any | Problem]:
    """The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result

     The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result
    (``{"data": [...], "layout": {...}}``, decimated on the server), for ``Plotly.react``. With
    ``speed_index`` or ``speed_rpm`` a waterfall gives the spectrum at that one speed, order frequencies
    marked; with ``wheel_fit_id`` a waterfall shows the structural modes of that wheel fit; with
    ``order``
    a waterfall gives that order's RMS against speed (an order cut).

    Args:
        project_id (UUID):
        analysis_id (UUID):
        quantity (None | str | Unset): psd, narrowband_rms or amplitude (default per kind)
        channel (None | str | Unset): waterfall / spectrogram / statistics: the channel (default
            the first)
        max_points (int | Unset): points per trace / frequency columns Default: 2000.
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        speed_index (int | None | Unset): waterfall: the spectrum at this speed row (0 = slowest)
        speed_rpm (float | None | Unset): waterfall: the spectrum at the speed row nearest this
            [rpm]
        view (AnalysesFigureViewType0 | None | Unset): statistics: the analysed series with its
            mean, ±σ, ±3σ bands (series, default) or the moving-window statistics (moving)
        wheel_fit_id (None | Unset | UUID): waterfall: draw the structural modes this wheel_fit
            result (GET …/dynamics/results) found as dotted red lines (a fixed f_n, or a whirl branch
            of eq. V-9); a result the caller may not see is refused like one that does not exist
        wheel_fit_component (None | str | Unset): which fitted component's modes (default the
            waterfall's channel, else the first with a fitted mode)
        order (None | str | Unset): waterfall: the order cut — the RMS of this order line (its
            label, e.g. 1N or BPFO) against speed, summed over the window's main lobe around h·Ω/(2π)
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AnalysesFigureResponseAnalysesFigure | Any | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        analysis_id=analysis_id,
        quantity=quantity,
        channel=channel,
        max_points=max_points,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        speed_index=speed_index,
        speed_rpm=speed_rpm,
        view=view,
        wheel_fit_id=wheel_fit_id,
        wheel_fit_component=wheel_fit_component,
        order=order,
        lang=lang,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    analysis_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: None | str | Unset = UNSET,
    channel: None | str | Unset = UNSET,
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    speed_index: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    view: AnalysesFigureViewType0 | None | Unset = UNSET,
    wheel_fit_id: None | Unset | UUID = UNSET,
    wheel_fit_component: None | str | Unset = UNSET,
    order: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> AnalysesFigureResponseAnalysesFigure | Any | Problem | None:
    """The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result

     The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result
    (``{"data": [...], "layout": {...}}``, decimated on the server), for ``Plotly.react``. With
    ``speed_index`` or ``speed_rpm`` a waterfall gives the spectrum at that one speed, order frequencies
    marked; with ``wheel_fit_id`` a waterfall shows the structural modes of that wheel fit; with
    ``order``
    a waterfall gives that order's RMS against speed (an order cut).

    Args:
        project_id (UUID):
        analysis_id (UUID):
        quantity (None | str | Unset): psd, narrowband_rms or amplitude (default per kind)
        channel (None | str | Unset): waterfall / spectrogram / statistics: the channel (default
            the first)
        max_points (int | Unset): points per trace / frequency columns Default: 2000.
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        speed_index (int | None | Unset): waterfall: the spectrum at this speed row (0 = slowest)
        speed_rpm (float | None | Unset): waterfall: the spectrum at the speed row nearest this
            [rpm]
        view (AnalysesFigureViewType0 | None | Unset): statistics: the analysed series with its
            mean, ±σ, ±3σ bands (series, default) or the moving-window statistics (moving)
        wheel_fit_id (None | Unset | UUID): waterfall: draw the structural modes this wheel_fit
            result (GET …/dynamics/results) found as dotted red lines (a fixed f_n, or a whirl branch
            of eq. V-9); a result the caller may not see is refused like one that does not exist
        wheel_fit_component (None | str | Unset): which fitted component's modes (default the
            waterfall's channel, else the first with a fitted mode)
        order (None | str | Unset): waterfall: the order cut — the RMS of this order line (its
            label, e.g. 1N or BPFO) against speed, summed over the window's main lobe around h·Ω/(2π)
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AnalysesFigureResponseAnalysesFigure | Any | Problem
    """

    return sync_detailed(
        project_id=project_id,
        analysis_id=analysis_id,
        client=client,
        quantity=quantity,
        channel=channel,
        max_points=max_points,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        speed_index=speed_index,
        speed_rpm=speed_rpm,
        view=view,
        wheel_fit_id=wheel_fit_id,
        wheel_fit_component=wheel_fit_component,
        order=order,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    analysis_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: None | str | Unset = UNSET,
    channel: None | str | Unset = UNSET,
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    speed_index: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    view: AnalysesFigureViewType0 | None | Unset = UNSET,
    wheel_fit_id: None | Unset | UUID = UNSET,
    wheel_fit_component: None | str | Unset = UNSET,
    order: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> Response[AnalysesFigureResponseAnalysesFigure | Any | Problem]:
    """The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result

     The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result
    (``{"data": [...], "layout": {...}}``, decimated on the server), for ``Plotly.react``. With
    ``speed_index`` or ``speed_rpm`` a waterfall gives the spectrum at that one speed, order frequencies
    marked; with ``wheel_fit_id`` a waterfall shows the structural modes of that wheel fit; with
    ``order``
    a waterfall gives that order's RMS against speed (an order cut).

    Args:
        project_id (UUID):
        analysis_id (UUID):
        quantity (None | str | Unset): psd, narrowband_rms or amplitude (default per kind)
        channel (None | str | Unset): waterfall / spectrogram / statistics: the channel (default
            the first)
        max_points (int | Unset): points per trace / frequency columns Default: 2000.
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        speed_index (int | None | Unset): waterfall: the spectrum at this speed row (0 = slowest)
        speed_rpm (float | None | Unset): waterfall: the spectrum at the speed row nearest this
            [rpm]
        view (AnalysesFigureViewType0 | None | Unset): statistics: the analysed series with its
            mean, ±σ, ±3σ bands (series, default) or the moving-window statistics (moving)
        wheel_fit_id (None | Unset | UUID): waterfall: draw the structural modes this wheel_fit
            result (GET …/dynamics/results) found as dotted red lines (a fixed f_n, or a whirl branch
            of eq. V-9); a result the caller may not see is refused like one that does not exist
        wheel_fit_component (None | str | Unset): which fitted component's modes (default the
            waterfall's channel, else the first with a fitted mode)
        order (None | str | Unset): waterfall: the order cut — the RMS of this order line (its
            label, e.g. 1N or BPFO) against speed, summed over the window's main lobe around h·Ω/(2π)
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AnalysesFigureResponseAnalysesFigure | Any | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        analysis_id=analysis_id,
        quantity=quantity,
        channel=channel,
        max_points=max_points,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        speed_index=speed_index,
        speed_rpm=speed_rpm,
        view=view,
        wheel_fit_id=wheel_fit_id,
        wheel_fit_component=wheel_fit_component,
        order=order,
        lang=lang,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    analysis_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: None | str | Unset = UNSET,
    channel: None | str | Unset = UNSET,
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    speed_index: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    view: AnalysesFigureViewType0 | None | Unset = UNSET,
    wheel_fit_id: None | Unset | UUID = UNSET,
    wheel_fit_component: None | str | Unset = UNSET,
    order: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> AnalysesFigureResponseAnalysesFigure | Any | Problem | None:
    """The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result

     The standard plotly figure of a spectrum, waterfall, line-table, spectrogram or statistics result
    (``{"data": [...], "layout": {...}}``, decimated on the server), for ``Plotly.react``. With
    ``speed_index`` or ``speed_rpm`` a waterfall gives the spectrum at that one speed, order frequencies
    marked; with ``wheel_fit_id`` a waterfall shows the structural modes of that wheel fit; with
    ``order``
    a waterfall gives that order's RMS against speed (an order cut).

    Args:
        project_id (UUID):
        analysis_id (UUID):
        quantity (None | str | Unset): psd, narrowband_rms or amplitude (default per kind)
        channel (None | str | Unset): waterfall / spectrogram / statistics: the channel (default
            the first)
        max_points (int | Unset): points per trace / frequency columns Default: 2000.
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        speed_index (int | None | Unset): waterfall: the spectrum at this speed row (0 = slowest)
        speed_rpm (float | None | Unset): waterfall: the spectrum at the speed row nearest this
            [rpm]
        view (AnalysesFigureViewType0 | None | Unset): statistics: the analysed series with its
            mean, ±σ, ±3σ bands (series, default) or the moving-window statistics (moving)
        wheel_fit_id (None | Unset | UUID): waterfall: draw the structural modes this wheel_fit
            result (GET …/dynamics/results) found as dotted red lines (a fixed f_n, or a whirl branch
            of eq. V-9); a result the caller may not see is refused like one that does not exist
        wheel_fit_component (None | str | Unset): which fitted component's modes (default the
            waterfall's channel, else the first with a fitted mode)
        order (None | str | Unset): waterfall: the order cut — the RMS of this order line (its
            label, e.g. 1N or BPFO) against speed, summed over the window's main lobe around h·Ω/(2π)
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AnalysesFigureResponseAnalysesFigure | Any | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            analysis_id=analysis_id,
            client=client,
            quantity=quantity,
            channel=channel,
            max_points=max_points,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            speed_index=speed_index,
            speed_rpm=speed_rpm,
            view=view,
            wheel_fit_id=wheel_fit_id,
            wheel_fit_component=wheel_fit_component,
            order=order,
            lang=lang,
        )
    ).parsed
