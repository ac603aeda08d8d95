from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.dynamics_results_figure_response_dynamics_results_figure import (
    DynamicsResultsFigureResponseDynamicsResultsFigure,
)
from ...models.dynamics_results_figure_view_type_0 import DynamicsResultsFigureViewType0
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    dynamics_result_id: UUID,
    *,
    component: None | str | Unset = UNSET,
    view: DynamicsResultsFigureViewType0 | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_component: None | str | Unset
    if isinstance(component, Unset):
        json_component = UNSET
    else:
        json_component = component
    params["component"] = json_component

    json_view: None | str | Unset
    if isinstance(view, Unset):
        json_view = UNSET
    elif isinstance(view, DynamicsResultsFigureViewType0):
        json_view = view.value
    else:
        json_view = view
    params["view"] = json_view

    params["max_points"] = max_points

    json_lang: None | str | Unset
    if isinstance(lang, Unset):
        json_lang = UNSET
    else:
        json_lang = lang
    params["lang"] = json_lang

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/dynamics/results/{dynamics_result_id}/figure".format(
            project_id=quote(str(project_id), safe=""),
            dynamics_result_id=quote(str(dynamics_result_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> DynamicsResultsFigureResponseDynamicsResultsFigure | Problem | None:
    if response.status_code == 200:
        response_200 = DynamicsResultsFigureResponseDynamicsResultsFigure.from_dict(
            response.json()
        )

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
) -> Response[DynamicsResultsFigureResponseDynamicsResultsFigure | Problem]:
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
    component: None | str | Unset = UNSET,
    view: DynamicsResultsFigureViewType0 | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> Response[DynamicsResultsFigureResponseDynamicsResultsFigure | Problem]:
    """The plotly figure: the E_s heatmap per β with the validity contour

     The plotly figure: the E_s heatmap per β with the validity contour (gyro_validity), the fitted
    amplitudes against speed with the C·Ω² curves of one component (wheel_fit), or the evaluated time
    series
    (min/max envelope), spectrum (per-bucket maxima) or lines (dynamics_evaluate).

    Args:
        project_id (UUID):
        dynamics_result_id (UUID):
        component (None | str | Unset): wheel_fit: the component (default the first);
            dynamics_evaluate: one axis (default all)
        view (DynamicsResultsFigureViewType0 | None | Unset): dynamics_evaluate: which output
            (default the first computed); wheel_fit: amplitude (default, amplitudes against speed with
            the fitted model) or amplification (A/(C·Ω²) against frequency with the fitted structural
            modes)
        max_points (int | Unset): dynamics_evaluate: points per trace at most Default: 4000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DynamicsResultsFigureResponseDynamicsResultsFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        dynamics_result_id=dynamics_result_id,
        component=component,
        view=view,
        max_points=max_points,
        lang=lang,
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
    component: None | str | Unset = UNSET,
    view: DynamicsResultsFigureViewType0 | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> DynamicsResultsFigureResponseDynamicsResultsFigure | Problem | None:
    """The plotly figure: the E_s heatmap per β with the validity contour

     The plotly figure: the E_s heatmap per β with the validity contour (gyro_validity), the fitted
    amplitudes against speed with the C·Ω² curves of one component (wheel_fit), or the evaluated time
    series
    (min/max envelope), spectrum (per-bucket maxima) or lines (dynamics_evaluate).

    Args:
        project_id (UUID):
        dynamics_result_id (UUID):
        component (None | str | Unset): wheel_fit: the component (default the first);
            dynamics_evaluate: one axis (default all)
        view (DynamicsResultsFigureViewType0 | None | Unset): dynamics_evaluate: which output
            (default the first computed); wheel_fit: amplitude (default, amplitudes against speed with
            the fitted model) or amplification (A/(C·Ω²) against frequency with the fitted structural
            modes)
        max_points (int | Unset): dynamics_evaluate: points per trace at most Default: 4000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DynamicsResultsFigureResponseDynamicsResultsFigure | Problem
    """

    return sync_detailed(
        project_id=project_id,
        dynamics_result_id=dynamics_result_id,
        client=client,
        component=component,
        view=view,
        max_points=max_points,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    dynamics_result_id: UUID,
    *,
    client: AuthenticatedClient,
    component: None | str | Unset = UNSET,
    view: DynamicsResultsFigureViewType0 | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> Response[DynamicsResultsFigureResponseDynamicsResultsFigure | Problem]:
    """The plotly figure: the E_s heatmap per β with the validity contour

     The plotly figure: the E_s heatmap per β with the validity contour (gyro_validity), the fitted
    amplitudes against speed with the C·Ω² curves of one component (wheel_fit), or the evaluated time
    series
    (min/max envelope), spectrum (per-bucket maxima) or lines (dynamics_evaluate).

    Args:
        project_id (UUID):
        dynamics_result_id (UUID):
        component (None | str | Unset): wheel_fit: the component (default the first);
            dynamics_evaluate: one axis (default all)
        view (DynamicsResultsFigureViewType0 | None | Unset): dynamics_evaluate: which output
            (default the first computed); wheel_fit: amplitude (default, amplitudes against speed with
            the fitted model) or amplification (A/(C·Ω²) against frequency with the fitted structural
            modes)
        max_points (int | Unset): dynamics_evaluate: points per trace at most Default: 4000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DynamicsResultsFigureResponseDynamicsResultsFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        dynamics_result_id=dynamics_result_id,
        component=component,
        view=view,
        max_points=max_points,
        lang=lang,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    dynamics_result_id: UUID,
    *,
    client: AuthenticatedClient,
    component: None | str | Unset = UNSET,
    view: DynamicsResultsFigureViewType0 | None | Unset = UNSET,
    max_points: int | Unset = 4000,
    lang: None | str | Unset = UNSET,
) -> DynamicsResultsFigureResponseDynamicsResultsFigure | Problem | None:
    """The plotly figure: the E_s heatmap per β with the validity contour

     The plotly figure: the E_s heatmap per β with the validity contour (gyro_validity), the fitted
    amplitudes against speed with the C·Ω² curves of one component (wheel_fit), or the evaluated time
    series
    (min/max envelope), spectrum (per-bucket maxima) or lines (dynamics_evaluate).

    Args:
        project_id (UUID):
        dynamics_result_id (UUID):
        component (None | str | Unset): wheel_fit: the component (default the first);
            dynamics_evaluate: one axis (default all)
        view (DynamicsResultsFigureViewType0 | None | Unset): dynamics_evaluate: which output
            (default the first computed); wheel_fit: amplitude (default, amplitudes against speed with
            the fitted model) or amplification (A/(C·Ω²) against frequency with the fitted structural
            modes)
        max_points (int | Unset): dynamics_evaluate: points per trace at most Default: 4000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DynamicsResultsFigureResponseDynamicsResultsFigure | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            dynamics_result_id=dynamics_result_id,
            client=client,
            component=component,
            view=view,
            max_points=max_points,
            lang=lang,
        )
    ).parsed
