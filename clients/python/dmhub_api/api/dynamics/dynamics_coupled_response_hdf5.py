from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.coupled_response_read import CoupledResponseRead
from ...models.problem import Problem
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    project_id: UUID,
    *,
    body: File | Unset = UNSET,
    filename: str,
    dof_per_source: int | Unset = 6,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    params: dict[str, Any] = {}

    params["filename"] = filename

    params["dof_per_source"] = dof_per_source

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/dynamics/coupled-response/hdf5".format(
            project_id=quote(str(project_id), safe=""),
        ),
        "params": params,
    }

    if not isinstance(body, Unset):
        _kwargs["content"] = body.payload
    headers["Content-Type"] = "application/x-hdf5"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> CoupledResponseRead | Problem | None:
    if response.status_code == 200:
        response_200 = CoupledResponseRead.from_dict(response.json())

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
) -> Response[CoupledResponseRead | Problem]:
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
    body: File | Unset = UNSET,
    filename: str,
    dof_per_source: int | Unset = 6,
) -> Response[CoupledResponseRead | Problem]:
    """The coupled analysis

     The coupled analysis (eqs. 6.4-1, I.4-1) from an HDF5 file sent as the raw body: datasets
    ``freq_hz`` (n_freq,), ``structure_dynamic_mass`` (n_freq, n, n), ``source_dynamic_mass`` (n_freq,
    n, n)
    or per-source blocks (N, n_freq, d, d), ``blocked_force`` (n_freq, n), optional
    ``structure_transfer``
    (n_freq, M, n); complex datasets native complex or real. Nothing is stored.

    Args:
        project_id (UUID):
        filename (str): the file's name
        dof_per_source (int | Unset): interface DOF of one source Default: 6.
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CoupledResponseRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        body=body,
        filename=filename,
        dof_per_source=dof_per_source,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: str,
    dof_per_source: int | Unset = 6,
) -> CoupledResponseRead | Problem | None:
    """The coupled analysis

     The coupled analysis (eqs. 6.4-1, I.4-1) from an HDF5 file sent as the raw body: datasets
    ``freq_hz`` (n_freq,), ``structure_dynamic_mass`` (n_freq, n, n), ``source_dynamic_mass`` (n_freq,
    n, n)
    or per-source blocks (N, n_freq, d, d), ``blocked_force`` (n_freq, n), optional
    ``structure_transfer``
    (n_freq, M, n); complex datasets native complex or real. Nothing is stored.

    Args:
        project_id (UUID):
        filename (str): the file's name
        dof_per_source (int | Unset): interface DOF of one source Default: 6.
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CoupledResponseRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        client=client,
        body=body,
        filename=filename,
        dof_per_source=dof_per_source,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: str,
    dof_per_source: int | Unset = 6,
) -> Response[CoupledResponseRead | Problem]:
    """The coupled analysis

     The coupled analysis (eqs. 6.4-1, I.4-1) from an HDF5 file sent as the raw body: datasets
    ``freq_hz`` (n_freq,), ``structure_dynamic_mass`` (n_freq, n, n), ``source_dynamic_mass`` (n_freq,
    n, n)
    or per-source blocks (N, n_freq, d, d), ``blocked_force`` (n_freq, n), optional
    ``structure_transfer``
    (n_freq, M, n); complex datasets native complex or real. Nothing is stored.

    Args:
        project_id (UUID):
        filename (str): the file's name
        dof_per_source (int | Unset): interface DOF of one source Default: 6.
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CoupledResponseRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        body=body,
        filename=filename,
        dof_per_source=dof_per_source,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: str,
    dof_per_source: int | Unset = 6,
) -> CoupledResponseRead | Problem | None:
    """The coupled analysis

     The coupled analysis (eqs. 6.4-1, I.4-1) from an HDF5 file sent as the raw body: datasets
    ``freq_hz`` (n_freq,), ``structure_dynamic_mass`` (n_freq, n, n), ``source_dynamic_mass`` (n_freq,
    n, n)
    or per-source blocks (N, n_freq, d, d), ``blocked_force`` (n_freq, n), optional
    ``structure_transfer``
    (n_freq, M, n); complex datasets native complex or real. Nothing is stored.

    Args:
        project_id (UUID):
        filename (str): the file's name
        dof_per_source (int | Unset): interface DOF of one source Default: 6.
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CoupledResponseRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            body=body,
            filename=filename,
            dof_per_source=dof_per_source,
        )
    ).parsed
