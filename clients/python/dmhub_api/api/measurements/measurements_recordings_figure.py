from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.measurements_recordings_figure_response_measurements_recordings_figure import (
    MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    recording_id: UUID,
    *,
    channel: list[str] | None | Unset = UNSET,
    t_start_s: float | None | Unset = UNSET,
    t_end_s: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_channel: list[str] | None | Unset
    if isinstance(channel, Unset):
        json_channel = UNSET
    elif isinstance(channel, list):
        json_channel = channel

    else:
        json_channel = channel
    params["channel"] = json_channel

    json_t_start_s: float | None | Unset
    if isinstance(t_start_s, Unset):
        json_t_start_s = UNSET
    else:
        json_t_start_s = t_start_s
    params["t_start_s"] = json_t_start_s

    json_t_end_s: float | None | Unset
    if isinstance(t_end_s, Unset):
        json_t_end_s = UNSET
    else:
        json_t_end_s = t_end_s
    params["t_end_s"] = json_t_end_s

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
        "url": "/api/v1/projects/{project_id}/recordings/{recording_id}/figure".format(
            project_id=quote(str(project_id), safe=""),
            recording_id=quote(str(recording_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem | None:
    if response.status_code == 200:
        response_200 = (
            MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure.from_dict(
                response.json()
            )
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
    MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem
]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    recording_id: UUID,
    *,
    client: AuthenticatedClient,
    channel: list[str] | None | Unset = UNSET,
    t_start_s: float | None | Unset = UNSET,
    t_end_s: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> Response[
    MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem
]:
    """The standard time-series figure of a window

     The standard time-series figure of a window (``{"data": [...], "layout": {...}}`` for
    ``Plotly.react``): min/max envelopes decimated on the server so no peak is lost, one row per unit,
    time [s] and the channels' SI units on the axes. A viewer zooms by asking again for the new window.

    Args:
        project_id (UUID):
        recording_id (UUID):
        channel (list[str] | None | Unset): only these channels (repeat the parameter; default
            all)
        t_start_s (float | None | Unset): window start [s] (default the first sample)
        t_end_s (float | None | Unset): window end [s] (default the last sample)
        max_points (int | Unset): at most this many points per channel Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        recording_id=recording_id,
        channel=channel,
        t_start_s=t_start_s,
        t_end_s=t_end_s,
        max_points=max_points,
        lang=lang,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    recording_id: UUID,
    *,
    client: AuthenticatedClient,
    channel: list[str] | None | Unset = UNSET,
    t_start_s: float | None | Unset = UNSET,
    t_end_s: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem | None:
    """The standard time-series figure of a window

     The standard time-series figure of a window (``{"data": [...], "layout": {...}}`` for
    ``Plotly.react``): min/max envelopes decimated on the server so no peak is lost, one row per unit,
    time [s] and the channels' SI units on the axes. A viewer zooms by asking again for the new window.

    Args:
        project_id (UUID):
        recording_id (UUID):
        channel (list[str] | None | Unset): only these channels (repeat the parameter; default
            all)
        t_start_s (float | None | Unset): window start [s] (default the first sample)
        t_end_s (float | None | Unset): window end [s] (default the last sample)
        max_points (int | Unset): at most this many points per channel Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem
    """

    return sync_detailed(
        project_id=project_id,
        recording_id=recording_id,
        client=client,
        channel=channel,
        t_start_s=t_start_s,
        t_end_s=t_end_s,
        max_points=max_points,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    recording_id: UUID,
    *,
    client: AuthenticatedClient,
    channel: list[str] | None | Unset = UNSET,
    t_start_s: float | None | Unset = UNSET,
    t_end_s: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> Response[
    MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem
]:
    """The standard time-series figure of a window

     The standard time-series figure of a window (``{"data": [...], "layout": {...}}`` for
    ``Plotly.react``): min/max envelopes decimated on the server so no peak is lost, one row per unit,
    time [s] and the channels' SI units on the axes. A viewer zooms by asking again for the new window.

    Args:
        project_id (UUID):
        recording_id (UUID):
        channel (list[str] | None | Unset): only these channels (repeat the parameter; default
            all)
        t_start_s (float | None | Unset): window start [s] (default the first sample)
        t_end_s (float | None | Unset): window end [s] (default the last sample)
        max_points (int | Unset): at most this many points per channel Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        recording_id=recording_id,
        channel=channel,
        t_start_s=t_start_s,
        t_end_s=t_end_s,
        max_points=max_points,
        lang=lang,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    recording_id: UUID,
    *,
    client: AuthenticatedClient,
    channel: list[str] | None | Unset = UNSET,
    t_start_s: float | None | Unset = UNSET,
    t_end_s: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem | None:
    """The standard time-series figure of a window

     The standard time-series figure of a window (``{"data": [...], "layout": {...}}`` for
    ``Plotly.react``): min/max envelopes decimated on the server so no peak is lost, one row per unit,
    time [s] and the channels' SI units on the axes. A viewer zooms by asking again for the new window.

    Args:
        project_id (UUID):
        recording_id (UUID):
        channel (list[str] | None | Unset): only these channels (repeat the parameter; default
            all)
        t_start_s (float | None | Unset): window start [s] (default the first sample)
        t_end_s (float | None | Unset): window end [s] (default the last sample)
        max_points (int | Unset): at most this many points per channel Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        MeasurementsRecordingsFigureResponseMeasurementsRecordingsFigure | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            recording_id=recording_id,
            client=client,
            channel=channel,
            t_start_s=t_start_s,
            t_end_s=t_end_s,
            max_points=max_points,
            lang=lang,
        )
    ).parsed
