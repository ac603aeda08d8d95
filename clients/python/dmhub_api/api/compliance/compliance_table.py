from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.compliance_row import ComplianceRow
from ...models.compliance_table_format import ComplianceTableFormat
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    compliance_id: UUID,
    *,
    format_: ComplianceTableFormat | Unset = ComplianceTableFormat.JSON,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/compliance/{compliance_id}/table".format(
            project_id=quote(str(project_id), safe=""),
            compliance_id=quote(str(compliance_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | list[ComplianceRow] | None:
    if response.status_code == 200:
        response_200 = []
        _response_200 = response.json()
        for response_200_item_data in _response_200:
            response_200_item = ComplianceRow.from_dict(response_200_item_data)

            response_200.append(response_200_item)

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
) -> Response[Problem | list[ComplianceRow]]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: ComplianceTableFormat | Unset = ComplianceTableFormat.JSON,
) -> Response[Problem | list[ComplianceRow]]:
    """The results table: one row per envelope line and axis

     The results table: one row per envelope line and axis.

    Args:
        project_id (UUID):
        compliance_id (UUID):
        format_ (ComplianceTableFormat | Unset):  Default: ComplianceTableFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | list[ComplianceRow]]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        compliance_id=compliance_id,
        format_=format_,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: ComplianceTableFormat | Unset = ComplianceTableFormat.JSON,
) -> Problem | list[ComplianceRow] | None:
    """The results table: one row per envelope line and axis

     The results table: one row per envelope line and axis.

    Args:
        project_id (UUID):
        compliance_id (UUID):
        format_ (ComplianceTableFormat | Unset):  Default: ComplianceTableFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | list[ComplianceRow]
    """

    return sync_detailed(
        project_id=project_id,
        compliance_id=compliance_id,
        client=client,
        format_=format_,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: ComplianceTableFormat | Unset = ComplianceTableFormat.JSON,
) -> Response[Problem | list[ComplianceRow]]:
    """The results table: one row per envelope line and axis

     The results table: one row per envelope line and axis.

    Args:
        project_id (UUID):
        compliance_id (UUID):
        format_ (ComplianceTableFormat | Unset):  Default: ComplianceTableFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | list[ComplianceRow]]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        compliance_id=compliance_id,
        format_=format_,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: ComplianceTableFormat | Unset = ComplianceTableFormat.JSON,
) -> Problem | list[ComplianceRow] | None:
    """The results table: one row per envelope line and axis

     The results table: one row per envelope line and axis.

    Args:
        project_id (UUID):
        compliance_id (UUID):
        format_ (ComplianceTableFormat | Unset):  Default: ComplianceTableFormat.JSON.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | list[ComplianceRow]
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            compliance_id=compliance_id,
            client=client,
            format_=format_,
        )
    ).parsed
