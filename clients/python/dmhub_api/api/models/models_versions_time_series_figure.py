from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.models_versions_time_series_figure_response_models_versions_time_series_figure import (
    ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    fs_hz: float,
    duration_s: float,
    phase_seed: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["fs_hz"] = fs_hz

    params["duration_s"] = duration_s

    json_phase_seed: int | None | Unset
    if isinstance(phase_seed, Unset):
        json_phase_seed = UNSET
    else:
        json_phase_seed = phase_seed
    params["phase_seed"] = json_phase_seed

    json_speed_rpm: float | None | Unset
    if isinstance(speed_rpm, Unset):
        json_speed_rpm = UNSET
    else:
        json_speed_rpm = speed_rpm
    params["speed_rpm"] = json_speed_rpm

    json_axis: list[str] | None | Unset
    if isinstance(axis, Unset):
        json_axis = UNSET
    elif isinstance(axis, list):
        json_axis = axis

    else:
        json_axis = axis
    params["axis"] = json_axis

    params["max_points"] = max_points

    json_lang: None | str | Unset
    if isinstance(lang, Unset):
        json_lang = UNSET
    else:
        json_lang = lang
    params["lang"] = json_lang

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/time-series/figure".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> (
    ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure
    | Problem
    | None
):
    if response.status_code == 200:
        response_200 = ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure.from_dict(
            response.json()
        )

        return response_200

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
) -> Response[
    ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure | Problem
]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    fs_hz: float,
    duration_s: float,
    phase_seed: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> Response[
    ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure | Problem
]:
    """The version evaluated like `…/time-series` as the standard time-series figure

     The version evaluated like ``…/time-series`` as the standard time-series figure
    (:func:`dmhub.figures.timeseries_figure`): one row per unit (forces in N together, torques in N m
    together), time [s] below, each axis decimated on the server to a min/max envelope of at most
    ``max_points`` points so no peak is lost. ``layout.meta.axes`` carries what ``…/time-series``
    reports
    per axis (samples, phase source and seed).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        fs_hz (float): sampling rate [Hz]
        duration_s (float): record length [s]
        phase_seed (int | None | Unset): draw the phases at random from this seed (axis i uses
            seed + i); default the model's own phases
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        axis (list[str] | None | Unset): only these axes
        max_points (int | Unset): at most this many points per axis (min/max envelope) Default:
            4000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        fs_hz=fs_hz,
        duration_s=duration_s,
        phase_seed=phase_seed,
        speed_rpm=speed_rpm,
        axis=axis,
        max_points=max_points,
        lang=lang,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    fs_hz: float,
    duration_s: float,
    phase_seed: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> (
    ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure
    | Problem
    | None
):
    """The version evaluated like `…/time-series` as the standard time-series figure

     The version evaluated like ``…/time-series`` as the standard time-series figure
    (:func:`dmhub.figures.timeseries_figure`): one row per unit (forces in N together, torques in N m
    together), time [s] below, each axis decimated on the server to a min/max envelope of at most
    ``max_points`` points so no peak is lost. ``layout.meta.axes`` carries what ``…/time-series``
    reports
    per axis (samples, phase source and seed).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        fs_hz (float): sampling rate [Hz]
        duration_s (float): record length [s]
        phase_seed (int | None | Unset): draw the phases at random from this seed (axis i uses
            seed + i); default the model's own phases
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        axis (list[str] | None | Unset): only these axes
        max_points (int | Unset): at most this many points per axis (min/max envelope) Default:
            4000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure | Problem
    """

    return sync_detailed(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        client=client,
        fs_hz=fs_hz,
        duration_s=duration_s,
        phase_seed=phase_seed,
        speed_rpm=speed_rpm,
        axis=axis,
        max_points=max_points,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    fs_hz: float,
    duration_s: float,
    phase_seed: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> Response[
    ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure | Problem
]:
    """The version evaluated like `…/time-series` as the standard time-series figure

     The version evaluated like ``…/time-series`` as the standard time-series figure
    (:func:`dmhub.figures.timeseries_figure`): one row per unit (forces in N together, torques in N m
    together), time [s] below, each axis decimated on the server to a min/max envelope of at most
    ``max_points`` points so no peak is lost. ``layout.meta.axes`` carries what ``…/time-series``
    reports
    per axis (samples, phase source and seed).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        fs_hz (float): sampling rate [Hz]
        duration_s (float): record length [s]
        phase_seed (int | None | Unset): draw the phases at random from this seed (axis i uses
            seed + i); default the model's own phases
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        axis (list[str] | None | Unset): only these axes
        max_points (int | Unset): at most this many points per axis (min/max envelope) Default:
            4000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        fs_hz=fs_hz,
        duration_s=duration_s,
        phase_seed=phase_seed,
        speed_rpm=speed_rpm,
        axis=axis,
        max_points=max_points,
        lang=lang,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    fs_hz: float,
    duration_s: float,
    phase_seed: int | None | Unset = UNSET,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> (
    ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure
    | Problem
    | None
):
    """The version evaluated like `…/time-series` as the standard time-series figure

     The version evaluated like ``…/time-series`` as the standard time-series figure
    (:func:`dmhub.figures.timeseries_figure`): one row per unit (forces in N together, torques in N m
    together), time [s] below, each axis decimated on the server to a min/max envelope of at most
    ``max_points`` points so no peak is lost. ``layout.meta.axes`` carries what ``…/time-series``
    reports
    per axis (samples, phase source and seed).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        fs_hz (float): sampling rate [Hz]
        duration_s (float): record length [s]
        phase_seed (int | None | Unset): draw the phases at random from this seed (axis i uses
            seed + i); default the model's own phases
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        axis (list[str] | None | Unset): only these axes
        max_points (int | Unset): at most this many points per axis (min/max envelope) Default:
            4000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ModelsVersionsTimeSeriesFigureResponseModelsVersionsTimeSeriesFigure | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            model_id=model_id,
            version_id=version_id,
            client=client,
            fs_hz=fs_hz,
            duration_s=duration_s,
            phase_seed=phase_seed,
            speed_rpm=speed_rpm,
            axis=axis,
            max_points=max_points,
            lang=lang,
        )
    ).parsed
