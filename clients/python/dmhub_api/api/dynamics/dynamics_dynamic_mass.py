from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.dynamic_mass_read import DynamicMassRead
from ...models.dynamic_mass_request import DynamicMassRequest
from ...models.dynamics_dynamic_mass_format import DynamicsDynamicMassFormat
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    *,
    body: DynamicMassRequest,
    format_: DynamicsDynamicMassFormat | Unset = DynamicsDynamicMassFormat.JSON,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/dynamics/dynamic-mass".format(
            project_id=quote(str(project_id), safe=""),
        ),
        "params": params,
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> DynamicMassRead | Problem | None:
    if response.status_code == 200:
        response_200 = DynamicMassRead.from_dict(response.json())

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
) -> Response[DynamicMassRead | Problem]:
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
    body: DynamicMassRequest,
    format_: DynamicsDynamicMassFormat | Unset = DynamicsDynamicMassFormat.JSON,
) -> Response[DynamicMassRead | Problem]:
    """The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data

     The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data (eq. II.1-35): natural frequencies,
    damping ratios and effective masses (or coupling vectors δ_i and modal masses μ_i, M_ei =
    δ_i·δ_iᵀ/μ_i),
    with the static mass M_S or the residual mass M_R = M_S − Σ M_ei. Complex values as re / im (and
    |M|,
    phase in degrees); units kg, kg m, kg m². ``format=h5`` answers the HDF5 file of the coupled-
    response
    input layout (``source_dynamic_mass`` or ``structure_dynamic_mass`` by ``role``). Nothing is stored.

    Args:
        project_id (UUID):
        format_ (DynamicsDynamicMassFormat | Unset): json, or h5: a file POST …/dynamics/coupled-
            response/hdf5 reads Default: DynamicsDynamicMassFormat.JSON.
        body (DynamicMassRequest): The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei of eq. II.1-35
            from modal data, on a frequency grid.

            Give the static mass M_S (eq. II.1-38, M(0)) or the residual mass M_R = M_S − Σ M_ei (the
            mass rigidly on
            the interface, M(∞)). ``?format=h5`` answers an HDF5 file holding ``freq_hz`` and
            ``<role>_dynamic_mass`` as ``POST …/dynamics/coupled-response/hdf5`` reads them.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DynamicMassRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        body=body,
        format_=format_,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: DynamicMassRequest,
    format_: DynamicsDynamicMassFormat | Unset = DynamicsDynamicMassFormat.JSON,
) -> DynamicMassRead | Problem | None:
    """The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data

     The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data (eq. II.1-35): natural frequencies,
    damping ratios and effective masses (or coupling vectors δ_i and modal masses μ_i, M_ei =
    δ_i·δ_iᵀ/μ_i),
    with the static mass M_S or the residual mass M_R = M_S − Σ M_ei. Complex values as re / im (and
    |M|,
    phase in degrees); units kg, kg m, kg m². ``format=h5`` answers the HDF5 file of the coupled-
    response
    input layout (``source_dynamic_mass`` or ``structure_dynamic_mass`` by ``role``). Nothing is stored.

    Args:
        project_id (UUID):
        format_ (DynamicsDynamicMassFormat | Unset): json, or h5: a file POST …/dynamics/coupled-
            response/hdf5 reads Default: DynamicsDynamicMassFormat.JSON.
        body (DynamicMassRequest): The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei of eq. II.1-35
            from modal data, on a frequency grid.

            Give the static mass M_S (eq. II.1-38, M(0)) or the residual mass M_R = M_S − Σ M_ei (the
            mass rigidly on
            the interface, M(∞)). ``?format=h5`` answers an HDF5 file holding ``freq_hz`` and
            ``<role>_dynamic_mass`` as ``POST …/dynamics/coupled-response/hdf5`` reads them.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DynamicMassRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        client=client,
        body=body,
        format_=format_,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: DynamicMassRequest,
    format_: DynamicsDynamicMassFormat | Unset = DynamicsDynamicMassFormat.JSON,
) -> Response[DynamicMassRead | Problem]:
    """The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data

     The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data (eq. II.1-35): natural frequencies,
    damping ratios and effective masses (or coupling vectors δ_i and modal masses μ_i, M_ei =
    δ_i·δ_iᵀ/μ_i),
    with the static mass M_S or the residual mass M_R = M_S − Σ M_ei. Complex values as re / im (and
    |M|,
    phase in degrees); units kg, kg m, kg m². ``format=h5`` answers the HDF5 file of the coupled-
    response
    input layout (``source_dynamic_mass`` or ``structure_dynamic_mass`` by ``role``). Nothing is stored.

    Args:
        project_id (UUID):
        format_ (DynamicsDynamicMassFormat | Unset): json, or h5: a file POST …/dynamics/coupled-
            response/hdf5 reads Default: DynamicsDynamicMassFormat.JSON.
        body (DynamicMassRequest): The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei of eq. II.1-35
            from modal data, on a frequency grid.

            Give the static mass M_S (eq. II.1-38, M(0)) or the residual mass M_R = M_S − Σ M_ei (the
            mass rigidly on
            the interface, M(∞)). ``?format=h5`` answers an HDF5 file holding ``freq_hz`` and
            ``<role>_dynamic_mass`` as ``POST …/dynamics/coupled-response/hdf5`` reads them.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DynamicMassRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        body=body,
        format_=format_,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: DynamicMassRequest,
    format_: DynamicsDynamicMassFormat | Unset = DynamicsDynamicMassFormat.JSON,
) -> DynamicMassRead | Problem | None:
    """The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data

     The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei from modal data (eq. II.1-35): natural frequencies,
    damping ratios and effective masses (or coupling vectors δ_i and modal masses μ_i, M_ei =
    δ_i·δ_iᵀ/μ_i),
    with the static mass M_S or the residual mass M_R = M_S − Σ M_ei. Complex values as re / im (and
    |M|,
    phase in degrees); units kg, kg m, kg m². ``format=h5`` answers the HDF5 file of the coupled-
    response
    input layout (``source_dynamic_mass`` or ``structure_dynamic_mass`` by ``role``). Nothing is stored.

    Args:
        project_id (UUID):
        format_ (DynamicsDynamicMassFormat | Unset): json, or h5: a file POST …/dynamics/coupled-
            response/hdf5 reads Default: DynamicsDynamicMassFormat.JSON.
        body (DynamicMassRequest): The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei of eq. II.1-35
            from modal data, on a frequency grid.

            Give the static mass M_S (eq. II.1-38, M(0)) or the residual mass M_R = M_S − Σ M_ei (the
            mass rigidly on
            the interface, M(∞)). ``?format=h5`` answers an HDF5 file holding ``freq_hz`` and
            ``<role>_dynamic_mass`` as ``POST …/dynamics/coupled-response/hdf5`` reads them.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DynamicMassRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            body=body,
            format_=format_,
        )
    ).parsed
