from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.transfer_function_read import TransferFunctionRead
from ...types import Response


def _get_kwargs(
    project_id: UUID,
    transfer_function_id: UUID,
) -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/budget/transfer-functions/{transfer_function_id}".format(
            project_id=quote(str(project_id), safe=""),
            transfer_function_id=quote(str(transfer_function_id), safe=""),
        ),
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | TransferFunctionRead | None:
    if response.status_code == 200:
        response_200 = TransferFunctionRead.from_dict(response.json())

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
) -> Response[Problem | TransferFunctionRead]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    transfer_function_id: UUID,
    *,
    client: AuthenticatedClient,
) -> Response[Problem | TransferFunctionRead]:
    """One transfer function: its grid, outputs, inputs, units and content hash

     One transfer function: its grid, outputs, inputs, units and content hash.

    Args:
        project_id (UUID):
        transfer_function_id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TransferFunctionRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        transfer_function_id=transfer_function_id,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    transfer_function_id: UUID,
    *,
    client: AuthenticatedClient,
) -> Problem | TransferFunctionRead | None:
    """One transfer function: its grid, outputs, inputs, units and content hash

     One transfer function: its grid, outputs, inputs, units and content hash.

    Args:
        project_id (UUID):
        transfer_function_id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TransferFunctionRead
    """

    return sync_detailed(
        project_id=project_id,
        transfer_function_id=transfer_function_id,
        client=client,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    transfer_function_id: UUID,
    *,
    client: AuthenticatedClient,
) -> Response[Problem | TransferFunctionRead]:
    """One transfer function: its grid, outputs, inputs, units and content hash

     One transfer function: its grid, outputs, inputs, units and content hash.

    Args:
        project_id (UUID):
        transfer_function_id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TransferFunctionRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        transfer_function_id=transfer_function_id,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    transfer_function_id: UUID,
    *,
    client: AuthenticatedClient,
) -> Problem | TransferFunctionRead | None:
    """One transfer function: its grid, outputs, inputs, units and content hash

     One transfer function: its grid, outputs, inputs, units and content hash.

    Args:
        project_id (UUID):
        transfer_function_id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TransferFunctionRead
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            transfer_function_id=transfer_function_id,
            client=client,
        )
    ).parsed
