from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.analyses_defaults_equipment_kind import AnalysesDefaultsEquipmentKind
from ...models.analyses_defaults_method_type_0 import AnalysesDefaultsMethodType0
from ...models.analysis_defaults_read import AnalysisDefaultsRead
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    *,
    equipment_kind: AnalysesDefaultsEquipmentKind,
    method: AnalysesDefaultsMethodType0 | None | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_equipment_kind = equipment_kind.value
    params["equipment_kind"] = json_equipment_kind

    json_method: None | str | Unset
    if isinstance(method, Unset):
        json_method = UNSET
    elif isinstance(method, AnalysesDefaultsMethodType0):
        json_method = method.value
    else:
        json_method = method
    params["method"] = json_method

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/analysis-defaults".format(
            project_id=quote(str(project_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> AnalysisDefaultsRead | Problem | None:
    if response.status_code == 200:
        response_200 = AnalysisDefaultsRead.from_dict(response.json())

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
) -> Response[AnalysisDefaultsRead | Problem]:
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
    equipment_kind: AnalysesDefaultsEquipmentKind,
    method: AnalysesDefaultsMethodType0 | None | Unset = UNSET,
) -> Response[AnalysisDefaultsRead | Problem]:
    """The processing defaults the server applies for this equipment kind and measurement method

     The processing defaults the server applies for this equipment kind and measurement method (window,
    resolution or segment, overlap, preprocessing, band), with the windows, averages and parameter
    fields
    of the analysis forms: what a parameter left out (``null``) becomes.

    Args:
        project_id (UUID):
        equipment_kind (AnalysesDefaultsEquipmentKind): the equipment's kind
        method (AnalysesDefaultsMethodType0 | None | Unset): the campaign's measurement method

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AnalysisDefaultsRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        equipment_kind=equipment_kind,
        method=method,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_kind: AnalysesDefaultsEquipmentKind,
    method: AnalysesDefaultsMethodType0 | None | Unset = UNSET,
) -> AnalysisDefaultsRead | Problem | None:
    """The processing defaults the server applies for this equipment kind and measurement method

     The processing defaults the server applies for this equipment kind and measurement method (window,
    resolution or segment, overlap, preprocessing, band), with the windows, averages and parameter
    fields
    of the analysis forms: what a parameter left out (``null``) becomes.

    Args:
        project_id (UUID):
        equipment_kind (AnalysesDefaultsEquipmentKind): the equipment's kind
        method (AnalysesDefaultsMethodType0 | None | Unset): the campaign's measurement method

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AnalysisDefaultsRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        client=client,
        equipment_kind=equipment_kind,
        method=method,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_kind: AnalysesDefaultsEquipmentKind,
    method: AnalysesDefaultsMethodType0 | None | Unset = UNSET,
) -> Response[AnalysisDefaultsRead | Problem]:
    """The processing defaults the server applies for this equipment kind and measurement method

     The processing defaults the server applies for this equipment kind and measurement method (window,
    resolution or segment, overlap, preprocessing, band), with the windows, averages and parameter
    fields
    of the analysis forms: what a parameter left out (``null``) becomes.

    Args:
        project_id (UUID):
        equipment_kind (AnalysesDefaultsEquipmentKind): the equipment's kind
        method (AnalysesDefaultsMethodType0 | None | Unset): the campaign's measurement method

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AnalysisDefaultsRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        equipment_kind=equipment_kind,
        method=method,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_kind: AnalysesDefaultsEquipmentKind,
    method: AnalysesDefaultsMethodType0 | None | Unset = UNSET,
) -> AnalysisDefaultsRead | Problem | None:
    """The processing defaults the server applies for this equipment kind and measurement method

     The processing defaults the server applies for this equipment kind and measurement method (window,
    resolution or segment, overlap, preprocessing, band), with the windows, averages and parameter
    fields
    of the analysis forms: what a parameter left out (``null``) becomes.

    Args:
        project_id (UUID):
        equipment_kind (AnalysesDefaultsEquipmentKind): the equipment's kind
        method (AnalysesDefaultsMethodType0 | None | Unset): the campaign's measurement method

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AnalysisDefaultsRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            equipment_kind=equipment_kind,
            method=method,
        )
    ).parsed
