from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.installation_read import InstallationRead
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    project_id: UUID,
    installation_id: UUID,
) -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/budget/installations/{installation_id}".format(
            project_id=quote(str(project_id), safe=""),
            installation_id=quote(str(installation_id), safe=""),
        ),
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> InstallationRead | Problem | None:
    if response.status_code == 200:
        response_200 = InstallationRead.from_dict(response.json())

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
) -> Response[InstallationRead | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    installation_id: UUID,
    *,
    client: AuthenticatedClient,
) -> Response[InstallationRead | Problem]:
    """One installation

     One installation.

    Args:
        project_id (UUID):
        installation_id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[InstallationRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        installation_id=installation_id,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    installation_id: UUID,
    *,
    client: AuthenticatedClient,
) -> InstallationRead | Problem | None:
    """One installation

     One installation.

    Args:
        project_id (UUID):
        installation_id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        InstallationRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        installation_id=installation_id,
        client=client,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    installation_id: UUID,
    *,
    client: AuthenticatedClient,
) -> Response[InstallationRead | Problem]:
    """One installation

     One installation.

    Args:
        project_id (UUID):
        installation_id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[InstallationRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        installation_id=installation_id,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    installation_id: UUID,
    *,
    client: AuthenticatedClient,
) -> InstallationRead | Problem | None:
    """One installation

     One installation.

    Args:
        project_id (UUID):
        installation_id (UUID):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        InstallationRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            installation_id=installation_id,
            client=client,
        )
    ).parsed
