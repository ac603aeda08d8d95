from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.upload_create import UploadCreate
from ...models.upload_read import UploadRead
from ...types import Response


def _get_kwargs(
    project_id: UUID,
    run_id: UUID,
    *,
    body: UploadCreate,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/runs/{run_id}/uploads".format(
            project_id=quote(str(project_id), safe=""),
            run_id=quote(str(run_id), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | UploadRead | None:
    if response.status_code == 201:
        response_201 = UploadRead.from_dict(response.json())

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

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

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
) -> Response[Problem | UploadRead]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    run_id: UUID,
    *,
    client: AuthenticatedClient,
    body: UploadCreate,
) -> Response[Problem | UploadRead]:
    """Start a (resumable) upload: send the bytes with `PUT …/uploads/{id}/content`, then ingest

     Start a (resumable) upload: send the bytes with ``PUT …/uploads/{id}/content``, then ingest.

    Args:
        project_id (UUID):
        run_id (UUID):
        body (UploadCreate):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | UploadRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        run_id=run_id,
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    run_id: UUID,
    *,
    client: AuthenticatedClient,
    body: UploadCreate,
) -> Problem | UploadRead | None:
    """Start a (resumable) upload: send the bytes with `PUT …/uploads/{id}/content`, then ingest

     Start a (resumable) upload: send the bytes with ``PUT …/uploads/{id}/content``, then ingest.

    Args:
        project_id (UUID):
        run_id (UUID):
        body (UploadCreate):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | UploadRead
    """

    return sync_detailed(
        project_id=project_id,
        run_id=run_id,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    run_id: UUID,
    *,
    client: AuthenticatedClient,
    body: UploadCreate,
) -> Response[Problem | UploadRead]:
    """Start a (resumable) upload: send the bytes with `PUT …/uploads/{id}/content`, then ingest

     Start a (resumable) upload: send the bytes with ``PUT …/uploads/{id}/content``, then ingest.

    Args:
        project_id (UUID):
        run_id (UUID):
        body (UploadCreate):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | UploadRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        run_id=run_id,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    run_id: UUID,
    *,
    client: AuthenticatedClient,
    body: UploadCreate,
) -> Problem | UploadRead | None:
    """Start a (resumable) upload: send the bytes with `PUT …/uploads/{id}/content`, then ingest

     Start a (resumable) upload: send the bytes with ``PUT …/uploads/{id}/content``, then ingest.

    Args:
        project_id (UUID):
        run_id (UUID):
        body (UploadCreate):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | UploadRead
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            run_id=run_id,
            client=client,
            body=body,
        )
    ).parsed
