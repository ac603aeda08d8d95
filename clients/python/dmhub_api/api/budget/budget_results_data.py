from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.budget_results_data_format import BudgetResultsDataFormat
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    format_: BudgetResultsDataFormat | Unset = BudgetResultsDataFormat.HDF5,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/budget/results/{budget_result_id}/data".format(
            project_id=quote(str(project_id), safe=""),
            budget_result_id=quote(str(budget_result_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Any | Problem | None:
    if response.status_code == 200:
        response_200 = cast(Any, None)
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
) -> Response[Any | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: BudgetResultsDataFormat | Unset = BudgetResultsDataFormat.HDF5,
) -> Response[Any | Problem]:
    """The result's arrays, as the stored HDF5 or as CSV

     The result's arrays, as the stored HDF5 or as CSV.

    Args:
        project_id (UUID):
        budget_result_id (UUID):
        format_ (BudgetResultsDataFormat | Unset): hdf5 (all arrays) or csv Default:
            BudgetResultsDataFormat.HDF5.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        budget_result_id=budget_result_id,
        format_=format_,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: BudgetResultsDataFormat | Unset = BudgetResultsDataFormat.HDF5,
) -> Any | Problem | None:
    """The result's arrays, as the stored HDF5 or as CSV

     The result's arrays, as the stored HDF5 or as CSV.

    Args:
        project_id (UUID):
        budget_result_id (UUID):
        format_ (BudgetResultsDataFormat | Unset): hdf5 (all arrays) or csv Default:
            BudgetResultsDataFormat.HDF5.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem
    """

    return sync_detailed(
        project_id=project_id,
        budget_result_id=budget_result_id,
        client=client,
        format_=format_,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: BudgetResultsDataFormat | Unset = BudgetResultsDataFormat.HDF5,
) -> Response[Any | Problem]:
    """The result's arrays, as the stored HDF5 or as CSV

     The result's arrays, as the stored HDF5 or as CSV.

    Args:
        project_id (UUID):
        budget_result_id (UUID):
        format_ (BudgetResultsDataFormat | Unset): hdf5 (all arrays) or csv Default:
            BudgetResultsDataFormat.HDF5.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        budget_result_id=budget_result_id,
        format_=format_,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: BudgetResultsDataFormat | Unset = BudgetResultsDataFormat.HDF5,
) -> Any | Problem | None:
    """The result's arrays, as the stored HDF5 or as CSV

     The result's arrays, as the stored HDF5 or as CSV.

    Args:
        project_id (UUID):
        budget_result_id (UUID):
        format_ (BudgetResultsDataFormat | Unset): hdf5 (all arrays) or csv Default:
            BudgetResultsDataFormat.HDF5.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            budget_result_id=budget_result_id,
            client=client,
            format_=format_,
        )
    ).parsed
