from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.job_page import JobPage
from ...models.job_status import JobStatus
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    *,
    kind: None | str | Unset = UNSET,
    status: JobStatus | None | Unset = UNSET,
    equipment_id: None | Unset | UUID = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_kind: None | str | Unset
    if isinstance(kind, Unset):
        json_kind = UNSET
    else:
        json_kind = kind
    params["kind"] = json_kind

    json_status: None | str | Unset
    if isinstance(status, Unset):
        json_status = UNSET
    elif isinstance(status, JobStatus):
        json_status = status.value
    else:
        json_status = status
    params["status"] = json_status

    json_equipment_id: None | str | Unset
    if isinstance(equipment_id, Unset):
        json_equipment_id = UNSET
    elif isinstance(equipment_id, UUID):
        json_equipment_id = str(equipment_id)
    else:
        json_equipment_id = equipment_id
    params["equipment_id"] = json_equipment_id

    params["limit"] = limit

    params["offset"] = offset

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/jobs".format(
            project_id=quote(str(project_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> JobPage | Problem | None:
    if response.status_code == 200:
        response_200 = JobPage.from_dict(response.json())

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
) -> Response[JobPage | Problem]:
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
    kind: None | str | Unset = UNSET,
    status: JobStatus | None | Unset = UNSET,
    equipment_id: None | Unset | UUID = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
) -> Response[JobPage | Problem]:
    """The project's jobs, newest first (a supplier sees only its organisation's)

     The project's jobs, newest first (a supplier sees only its organisation's).

    Args:
        project_id (UUID):
        kind (None | str | Unset):
        status (JobStatus | None | Unset):
        equipment_id (None | Unset | UUID): only the jobs on this equipment
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobPage | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        kind=kind,
        status=status,
        equipment_id=equipment_id,
        limit=limit,
        offset=offset,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    kind: None | str | Unset = UNSET,
    status: JobStatus | None | Unset = UNSET,
    equipment_id: None | Unset | UUID = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
) -> JobPage | Problem | None:
    """The project's jobs, newest first (a supplier sees only its organisation's)

     The project's jobs, newest first (a supplier sees only its organisation's).

    Args:
        project_id (UUID):
        kind (None | str | Unset):
        status (JobStatus | None | Unset):
        equipment_id (None | Unset | UUID): only the jobs on this equipment
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobPage | Problem
    """

    return sync_detailed(
        project_id=project_id,
        client=client,
        kind=kind,
        status=status,
        equipment_id=equipment_id,
        limit=limit,
        offset=offset,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    kind: None | str | Unset = UNSET,
    status: JobStatus | None | Unset = UNSET,
    equipment_id: None | Unset | UUID = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
) -> Response[JobPage | Problem]:
    """The project's jobs, newest first (a supplier sees only its organisation's)

     The project's jobs, newest first (a supplier sees only its organisation's).

    Args:
        project_id (UUID):
        kind (None | str | Unset):
        status (JobStatus | None | Unset):
        equipment_id (None | Unset | UUID): only the jobs on this equipment
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobPage | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        kind=kind,
        status=status,
        equipment_id=equipment_id,
        limit=limit,
        offset=offset,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    kind: None | str | Unset = UNSET,
    status: JobStatus | None | Unset = UNSET,
    equipment_id: None | Unset | UUID = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
) -> JobPage | Problem | None:
    """The project's jobs, newest first (a supplier sees only its organisation's)

     The project's jobs, newest first (a supplier sees only its organisation's).

    Args:
        project_id (UUID):
        kind (None | str | Unset):
        status (JobStatus | None | Unset):
        equipment_id (None | Unset | UUID): only the jobs on this equipment
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobPage | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            kind=kind,
            status=status,
            equipment_id=equipment_id,
            limit=limit,
            offset=offset,
        )
    ).parsed
