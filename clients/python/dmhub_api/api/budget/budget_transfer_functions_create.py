from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.budget_transfer_functions_create_body import (
    BudgetTransferFunctionsCreateBody,
)
from ...models.problem import Problem
from ...models.transfer_function_read import TransferFunctionRead
from ...types import Response


def _get_kwargs(
    project_id: UUID,
    *,
    body: BudgetTransferFunctionsCreateBody,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/budget/transfer-functions".format(
            project_id=quote(str(project_id), safe=""),
        ),
    }

    _kwargs["files"] = body.to_multipart()

    headers["Content-Type"] = "multipart/form-data; boundary=+++"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | TransferFunctionRead | None:
    if response.status_code == 201:
        response_201 = TransferFunctionRead.from_dict(response.json())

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

    if response.status_code == 415:
        response_415 = Problem.from_dict(response.json())

        return response_415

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
    *,
    client: AuthenticatedClient,
    body: BudgetTransferFunctionsCreateBody,
) -> Response[Problem | TransferFunctionRead]:
    """Upload H(f) from each installation's 6 DOF to each evaluation output

     Upload H(f) from each installation's 6 DOF to each evaluation output (multipart: ``file``, ``name``,
    ``description``, ``uff_nodes``): HDF5, MAT or UFF 58, optionally with ˢM(f) and ᴰM(f). Checked
    against
    the configuration — inputs 6 × installations, outputs the evaluation outputs, units (output unit)/(N
    or
    N m), a finite increasing grid — each refusal a 422 naming the field.

    Args:
        project_id (UUID):
        body (BudgetTransferFunctionsCreateBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TransferFunctionRead]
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
    body: BudgetTransferFunctionsCreateBody,
) -> Problem | TransferFunctionRead | None:
    """Upload H(f) from each installation's 6 DOF to each evaluation output

     Upload H(f) from each installation's 6 DOF to each evaluation output (multipart: ``file``, ``name``,
    ``description``, ``uff_nodes``): HDF5, MAT or UFF 58, optionally with ˢM(f) and ᴰM(f). Checked
    against
    the configuration — inputs 6 × installations, outputs the evaluation outputs, units (output unit)/(N
    or
    N m), a finite increasing grid — each refusal a 422 naming the field.

    Args:
        project_id (UUID):
        body (BudgetTransferFunctionsCreateBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TransferFunctionRead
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
    body: BudgetTransferFunctionsCreateBody,
) -> Response[Problem | TransferFunctionRead]:
    """Upload H(f) from each installation's 6 DOF to each evaluation output

     Upload H(f) from each installation's 6 DOF to each evaluation output (multipart: ``file``, ``name``,
    ``description``, ``uff_nodes``): HDF5, MAT or UFF 58, optionally with ˢM(f) and ᴰM(f). Checked
    against
    the configuration — inputs 6 × installations, outputs the evaluation outputs, units (output unit)/(N
    or
    N m), a finite increasing grid — each refusal a 422 naming the field.

    Args:
        project_id (UUID):
        body (BudgetTransferFunctionsCreateBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TransferFunctionRead]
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
    body: BudgetTransferFunctionsCreateBody,
) -> Problem | TransferFunctionRead | None:
    """Upload H(f) from each installation's 6 DOF to each evaluation output

     Upload H(f) from each installation's 6 DOF to each evaluation output (multipart: ``file``, ``name``,
    ``description``, ``uff_nodes``): HDF5, MAT or UFF 58, optionally with ˢM(f) and ᴰM(f). Checked
    against
    the configuration — inputs 6 × installations, outputs the evaluation outputs, units (output unit)/(N
    or
    N m), a finite increasing grid — each refusal a 422 naming the field.

    Args:
        project_id (UUID):
        body (BudgetTransferFunctionsCreateBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TransferFunctionRead
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            body=body,
        )
    ).parsed
