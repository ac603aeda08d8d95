from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.zero_crossing_read import ZeroCrossingRead
from ...models.zero_crossing_request import ZeroCrossingRequest
from ...types import Response


def _get_kwargs(
    project_id: UUID,
    recording_id: UUID,
    *,
    body: ZeroCrossingRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/recordings/{recording_id}/dynamics/zero-crossing".format(
            project_id=quote(str(project_id), safe=""),
            recording_id=quote(str(recording_id), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | ZeroCrossingRead | None:
    if response.status_code == 200:
        response_200 = ZeroCrossingRead.from_dict(response.json())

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

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())

        return response_409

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
) -> Response[Problem | ZeroCrossingRead]:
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
    body: ZeroCrossingRequest,
) -> Response[Problem | ZeroCrossingRead]:
    """Zero-crossing friction step

     Zero-crossing friction step (mean after − before) and ripple max − min of a torque channel around
    the
    first sign change of a speed channel (§10.1.3.4, fig. 10.1.3.4-2).

    Args:
        project_id (UUID):
        recording_id (UUID):
        body (ZeroCrossingRequest): Zero-crossing friction step and ripple from a torque channel
            and a speed channel (§10.1.3.4).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | ZeroCrossingRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        recording_id=recording_id,
        body=body,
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
    body: ZeroCrossingRequest,
) -> Problem | ZeroCrossingRead | None:
    """Zero-crossing friction step

     Zero-crossing friction step (mean after − before) and ripple max − min of a torque channel around
    the
    first sign change of a speed channel (§10.1.3.4, fig. 10.1.3.4-2).

    Args:
        project_id (UUID):
        recording_id (UUID):
        body (ZeroCrossingRequest): Zero-crossing friction step and ripple from a torque channel
            and a speed channel (§10.1.3.4).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | ZeroCrossingRead
    """

    return sync_detailed(
        project_id=project_id,
        recording_id=recording_id,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    recording_id: UUID,
    *,
    client: AuthenticatedClient,
    body: ZeroCrossingRequest,
) -> Response[Problem | ZeroCrossingRead]:
    """Zero-crossing friction step

     Zero-crossing friction step (mean after − before) and ripple max − min of a torque channel around
    the
    first sign change of a speed channel (§10.1.3.4, fig. 10.1.3.4-2).

    Args:
        project_id (UUID):
        recording_id (UUID):
        body (ZeroCrossingRequest): Zero-crossing friction step and ripple from a torque channel
            and a speed channel (§10.1.3.4).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | ZeroCrossingRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        recording_id=recording_id,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    recording_id: UUID,
    *,
    client: AuthenticatedClient,
    body: ZeroCrossingRequest,
) -> Problem | ZeroCrossingRead | None:
    """Zero-crossing friction step

     Zero-crossing friction step (mean after − before) and ripple max − min of a torque channel around
    the
    first sign change of a speed channel (§10.1.3.4, fig. 10.1.3.4-2).

    Args:
        project_id (UUID):
        recording_id (UUID):
        body (ZeroCrossingRequest): Zero-crossing friction step and ripple from a torque channel
            and a speed channel (§10.1.3.4).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | ZeroCrossingRead
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            recording_id=recording_id,
            client=client,
            body=body,
        )
    ).parsed
