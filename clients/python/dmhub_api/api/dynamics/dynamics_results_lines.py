from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.dynamics_results_lines_quantity import DynamicsResultsLinesQuantity
from ...models.lines_read import LinesRead
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    dynamics_result_id: UUID,
    *,
    component: str,
    speed_rpm: float,
    quantity: DynamicsResultsLinesQuantity
    | Unset = DynamicsResultsLinesQuantity.LINE_0P,
    extrapolate: bool | Unset = False,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["component"] = component

    params["speed_rpm"] = speed_rpm

    json_quantity: str | Unset = UNSET
    if not isinstance(quantity, Unset):
        json_quantity = quantity.value

    params["quantity"] = json_quantity

    params["extrapolate"] = extrapolate

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/dynamics/results/{dynamics_result_id}/lines".format(
            project_id=quote(str(project_id), safe=""),
            dynamics_result_id=quote(str(dynamics_result_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> LinesRead | Problem | None:
    if response.status_code == 200:
        response_200 = LinesRead.from_dict(response.json())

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
) -> Response[LinesRead | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    dynamics_result_id: UUID,
    *,
    client: AuthenticatedClient,
    component: str,
    speed_rpm: float,
    quantity: DynamicsResultsLinesQuantity
    | Unset = DynamicsResultsLinesQuantity.LINE_0P,
    extrapolate: bool | Unset = False,
) -> Response[LinesRead | Problem]:
    """The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω²

     The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω² (the model's phases are unknown).

    Args:
        project_id (UUID):
        dynamics_result_id (UUID):
        component (str): the fitted component (Fx … Mz)
        speed_rpm (float): wheel speed [rpm] (measured or not)
        quantity (DynamicsResultsLinesQuantity | Unset):  Default:
            DynamicsResultsLinesQuantity.LINE_0P.
        extrapolate (bool | Unset): allow speeds outside the measured range Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[LinesRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        dynamics_result_id=dynamics_result_id,
        component=component,
        speed_rpm=speed_rpm,
        quantity=quantity,
        extrapolate=extrapolate,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    dynamics_result_id: UUID,
    *,
    client: AuthenticatedClient,
    component: str,
    speed_rpm: float,
    quantity: DynamicsResultsLinesQuantity
    | Unset = DynamicsResultsLinesQuantity.LINE_0P,
    extrapolate: bool | Unset = False,
) -> LinesRead | Problem | None:
    """The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω²

     The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω² (the model's phases are unknown).

    Args:
        project_id (UUID):
        dynamics_result_id (UUID):
        component (str): the fitted component (Fx … Mz)
        speed_rpm (float): wheel speed [rpm] (measured or not)
        quantity (DynamicsResultsLinesQuantity | Unset):  Default:
            DynamicsResultsLinesQuantity.LINE_0P.
        extrapolate (bool | Unset): allow speeds outside the measured range Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        LinesRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        dynamics_result_id=dynamics_result_id,
        client=client,
        component=component,
        speed_rpm=speed_rpm,
        quantity=quantity,
        extrapolate=extrapolate,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    dynamics_result_id: UUID,
    *,
    client: AuthenticatedClient,
    component: str,
    speed_rpm: float,
    quantity: DynamicsResultsLinesQuantity
    | Unset = DynamicsResultsLinesQuantity.LINE_0P,
    extrapolate: bool | Unset = False,
) -> Response[LinesRead | Problem]:
    """The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω²

     The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω² (the model's phases are unknown).

    Args:
        project_id (UUID):
        dynamics_result_id (UUID):
        component (str): the fitted component (Fx … Mz)
        speed_rpm (float): wheel speed [rpm] (measured or not)
        quantity (DynamicsResultsLinesQuantity | Unset):  Default:
            DynamicsResultsLinesQuantity.LINE_0P.
        extrapolate (bool | Unset): allow speeds outside the measured range Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[LinesRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        dynamics_result_id=dynamics_result_id,
        component=component,
        speed_rpm=speed_rpm,
        quantity=quantity,
        extrapolate=extrapolate,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    dynamics_result_id: UUID,
    *,
    client: AuthenticatedClient,
    component: str,
    speed_rpm: float,
    quantity: DynamicsResultsLinesQuantity
    | Unset = DynamicsResultsLinesQuantity.LINE_0P,
    extrapolate: bool | Unset = False,
) -> LinesRead | Problem | None:
    """The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω²

     The fitted harmonic model of a wheel_fit result evaluated at a speed: lines at h_i·Ω/2π of 0-p
    amplitude C_i·Ω² (the model's phases are unknown).

    Args:
        project_id (UUID):
        dynamics_result_id (UUID):
        component (str): the fitted component (Fx … Mz)
        speed_rpm (float): wheel speed [rpm] (measured or not)
        quantity (DynamicsResultsLinesQuantity | Unset):  Default:
            DynamicsResultsLinesQuantity.LINE_0P.
        extrapolate (bool | Unset): allow speeds outside the measured range Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        LinesRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            dynamics_result_id=dynamics_result_id,
            client=client,
            component=component,
            speed_rpm=speed_rpm,
            quantity=quantity,
            extrapolate=extrapolate,
        )
    ).parsed
