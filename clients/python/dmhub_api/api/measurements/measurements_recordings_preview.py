from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.preview_read import PreviewRead
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    recording_id: UUID,
    *,
    t_start: float | None | Unset = UNSET,
    t_end: float | None | Unset = UNSET,
    channels: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 2000,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_t_start: float | None | Unset
    if isinstance(t_start, Unset):
        json_t_start = UNSET
    else:
        json_t_start = t_start
    params["t_start"] = json_t_start

    json_t_end: float | None | Unset
    if isinstance(t_end, Unset):
        json_t_end = UNSET
    else:
        json_t_end = t_end
    params["t_end"] = json_t_end

    json_channels: list[str] | None | Unset
    if isinstance(channels, Unset):
        json_channels = UNSET
    elif isinstance(channels, list):
        json_channels = channels

    else:
        json_channels = channels
    params["channels"] = json_channels

    params["max_points"] = max_points

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/recordings/{recording_id}/preview".format(
            project_id=quote(str(project_id), safe=""),
            recording_id=quote(str(recording_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> PreviewRead | Problem | None:
    if response.status_code == 200:
        response_200 = PreviewRead.from_dict(response.json())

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
) -> Response[PreviewRead | Problem]:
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
    t_start: float | None | Unset = UNSET,
    t_end: float | None | Unset = UNSET,
    channels: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 2000,
) -> Response[PreviewRead | Problem]:
    """A time window decimated on the server to min/max envelopes (at most `max_points` per channel)

     A time window decimated on the server to min/max envelopes (at most ``max_points`` per channel).

    Args:
        project_id (UUID):
        recording_id (UUID):
        t_start (float | None | Unset): window start [s]
        t_end (float | None | Unset): window end [s]
        channels (list[str] | None | Unset): channel names (default: all)
        max_points (int | Unset): at most this many points per channel Default: 2000.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[PreviewRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        recording_id=recording_id,
        t_start=t_start,
        t_end=t_end,
        channels=channels,
        max_points=max_points,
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
    t_start: float | None | Unset = UNSET,
    t_end: float | None | Unset = UNSET,
    channels: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 2000,
) -> PreviewRead | Problem | None:
    """A time window decimated on the server to min/max envelopes (at most `max_points` per channel)

     A time window decimated on the server to min/max envelopes (at most ``max_points`` per channel).

    Args:
        project_id (UUID):
        recording_id (UUID):
        t_start (float | None | Unset): window start [s]
        t_end (float | None | Unset): window end [s]
        channels (list[str] | None | Unset): channel names (default: all)
        max_points (int | Unset): at most this many points per channel Default: 2000.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        PreviewRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        recording_id=recording_id,
        client=client,
        t_start=t_start,
        t_end=t_end,
        channels=channels,
        max_points=max_points,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    recording_id: UUID,
    *,
    client: AuthenticatedClient,
    t_start: float | None | Unset = UNSET,
    t_end: float | None | Unset = UNSET,
    channels: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 2000,
) -> Response[PreviewRead | Problem]:
    """A time window decimated on the server to min/max envelopes (at most `max_points` per channel)

     A time window decimated on the server to min/max envelopes (at most ``max_points`` per channel).

    Args:
        project_id (UUID):
        recording_id (UUID):
        t_start (float | None | Unset): window start [s]
        t_end (float | None | Unset): window end [s]
        channels (list[str] | None | Unset): channel names (default: all)
        max_points (int | Unset): at most this many points per channel Default: 2000.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[PreviewRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        recording_id=recording_id,
        t_start=t_start,
        t_end=t_end,
        channels=channels,
        max_points=max_points,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    recording_id: UUID,
    *,
    client: AuthenticatedClient,
    t_start: float | None | Unset = UNSET,
    t_end: float | None | Unset = UNSET,
    channels: list[str] | None | Unset = UNSET,
    max_points: int | Unset = 2000,
) -> PreviewRead | Problem | None:
    """A time window decimated on the server to min/max envelopes (at most `max_points` per channel)

     A time window decimated on the server to min/max envelopes (at most ``max_points`` per channel).

    Args:
        project_id (UUID):
        recording_id (UUID):
        t_start (float | None | Unset): window start [s]
        t_end (float | None | Unset): window end [s]
        channels (list[str] | None | Unset): channel names (default: all)
        max_points (int | Unset): at most this many points per channel Default: 2000.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        PreviewRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            recording_id=recording_id,
            client=client,
            t_start=t_start,
            t_end=t_end,
            channels=channels,
            max_points=max_points,
        )
    ).parsed
