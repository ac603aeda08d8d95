from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.analyses_plot_response_analyses_plot import (
    AnalysesPlotResponseAnalysesPlot,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    analysis_id: UUID,
    *,
    max_points: int | Unset = 2000,
    channel: list[str] | None | Unset = UNSET,
    quantity: None | str | Unset = UNSET,
    f_min_hz: float | None | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["max_points"] = max_points

    json_channel: list[str] | None | Unset
    if isinstance(channel, Unset):
        json_channel = UNSET
    elif isinstance(channel, list):
        json_channel = channel

    else:
        json_channel = channel
    params["channel"] = json_channel

    json_quantity: None | str | Unset
    if isinstance(quantity, Unset):
        json_quantity = UNSET
    else:
        json_quantity = quantity
    params["quantity"] = json_quantity

    json_f_min_hz: float | None | Unset
    if isinstance(f_min_hz, Unset):
        json_f_min_hz = UNSET
    else:
        json_f_min_hz = f_min_hz
    params["f_min_hz"] = json_f_min_hz

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/analyses/{analysis_id}/plot".format(
            project_id=quote(str(project_id), safe=""),
            analysis_id=quote(str(analysis_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> AnalysesPlotResponseAnalysesPlot | Problem | None:
    if response.status_code == 200:
        response_200 = AnalysesPlotResponseAnalysesPlot.from_dict(response.json())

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

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[AnalysesPlotResponseAnalysesPlot | Problem]:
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
    max_points: int | Unset = 2000,
    channel: list[str] | None | Unset = UNSET,
    quantity: None | str | Unset = UNSET,
    f_min_hz: float | None | Unset = UNSET,
) -> Response[AnalysesPlotResponseAnalysesPlot | Problem]:
    """Analyses Plot

     A plotting payload decimated on the server: logarithmic frequency buckets that each keep their
    maximum (no peak is lost), at most ``max_points`` points per trace.

    Args:
        project_id (UUID):
        analysis_id (UUID):
        max_points (int | Unset): at most this many points per trace Default: 2000.
        channel (list[str] | None | Unset): only these channels
        quantity (None | str | Unset): what to plot (default per kind)
        f_min_hz (float | None | Unset): lowest frequency shown

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AnalysesPlotResponseAnalysesPlot | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        analysis_id=analysis_id,
        max_points=max_points,
        channel=channel,
        quantity=quantity,
        f_min_hz=f_min_hz,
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
    max_points: int | Unset = 2000,
    channel: list[str] | None | Unset = UNSET,
    quantity: None | str | Unset = UNSET,
    f_min_hz: float | None | Unset = UNSET,
) -> AnalysesPlotResponseAnalysesPlot | Problem | None:
    """Analyses Plot

     A plotting payload decimated on the server: logarithmic frequency buckets that each keep their
    maximum (no peak is lost), at most ``max_points`` points per trace.

    Args:
        project_id (UUID):
        analysis_id (UUID):
        max_points (int | Unset): at most this many points per trace Default: 2000.
        channel (list[str] | None | Unset): only these channels
        quantity (None | str | Unset): what to plot (default per kind)
        f_min_hz (float | None | Unset): lowest frequency shown

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AnalysesPlotResponseAnalysesPlot | Problem
    """

    return sync_detailed(
        project_id=project_id,
        analysis_id=analysis_id,
        client=client,
        max_points=max_points,
        channel=channel,
        quantity=quantity,
        f_min_hz=f_min_hz,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    analysis_id: UUID,
    *,
    client: AuthenticatedClient,
    max_points: int | Unset = 2000,
    channel: list[str] | None | Unset = UNSET,
    quantity: None | str | Unset = UNSET,
    f_min_hz: float | None | Unset = UNSET,
) -> Response[AnalysesPlotResponseAnalysesPlot | Problem]:
    """Analyses Plot

     A plotting payload decimated on the server: logarithmic frequency buckets that each keep their
    maximum (no peak is lost), at most ``max_points`` points per trace.

    Args:
        project_id (UUID):
        analysis_id (UUID):
        max_points (int | Unset): at most this many points per trace Default: 2000.
        channel (list[str] | None | Unset): only these channels
        quantity (None | str | Unset): what to plot (default per kind)
        f_min_hz (float | None | Unset): lowest frequency shown

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AnalysesPlotResponseAnalysesPlot | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        analysis_id=analysis_id,
        max_points=max_points,
        channel=channel,
        quantity=quantity,
        f_min_hz=f_min_hz,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    analysis_id: UUID,
    *,
    client: AuthenticatedClient,
    max_points: int | Unset = 2000,
    channel: list[str] | None | Unset = UNSET,
    quantity: None | str | Unset = UNSET,
    f_min_hz: float | None | Unset = UNSET,
) -> AnalysesPlotResponseAnalysesPlot | Problem | None:
    """Analyses Plot

     A plotting payload decimated on the server: logarithmic frequency buckets that each keep their
    maximum (no peak is lost), at most ``max_points`` points per trace.

    Args:
        project_id (UUID):
        analysis_id (UUID):
        max_points (int | Unset): at most this many points per trace Default: 2000.
        channel (list[str] | None | Unset): only these channels
        quantity (None | str | Unset): what to plot (default per kind)
        f_min_hz (float | None | Unset): lowest frequency shown

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AnalysesPlotResponseAnalysesPlot | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            analysis_id=analysis_id,
            client=client,
            max_points=max_points,
            channel=channel,
            quantity=quantity,
            f_min_hz=f_min_hz,
        )
    ).parsed
