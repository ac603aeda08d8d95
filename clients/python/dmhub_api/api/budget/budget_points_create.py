from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.evaluation_point_create import EvaluationPointCreate
from ...models.evaluation_point_read import EvaluationPointRead
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    project_id: UUID,
    *,
    body: EvaluationPointCreate,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/budget/points".format(
            project_id=quote(str(project_id), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> EvaluationPointRead | Problem | None:
    if response.status_code == 201:
        response_201 = EvaluationPointRead.from_dict(response.json())

        return response_201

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
) -> Response[EvaluationPointRead | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: EvaluationPointCreate,
) -> Response[EvaluationPointRead | Problem]:
    """An evaluation point: outputs

     An evaluation point: outputs (line-of-sight angles in rad, accelerations in m/s²), each with its
    pointing-stability requirements (metric, window, limit).

    Args:
        project_id (UUID):
        body (EvaluationPointCreate):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[EvaluationPointRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: EvaluationPointCreate,
) -> EvaluationPointRead | Problem | None:
    """An evaluation point: outputs

     An evaluation point: outputs (line-of-sight angles in rad, accelerations in m/s²), each with its
    pointing-stability requirements (metric, window, limit).

    Args:
        project_id (UUID):
        body (EvaluationPointCreate):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        EvaluationPointRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: EvaluationPointCreate,
) -> Response[EvaluationPointRead | Problem]:
    """An evaluation point: outputs

     An evaluation point: outputs (line-of-sight angles in rad, accelerations in m/s²), each with its
    pointing-stability requirements (metric, window, limit).

    Args:
        project_id (UUID):
        body (EvaluationPointCreate):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[EvaluationPointRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: EvaluationPointCreate,
) -> EvaluationPointRead | Problem | None:
    """An evaluation point: outputs

     An evaluation point: outputs (line-of-sight angles in rad, accelerations in m/s²), each with its
    pointing-stability requirements (metric, window, limit).

    Args:
        project_id (UUID):
        body (EvaluationPointCreate):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        EvaluationPointRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            body=body,
        )
    ).parsed
