from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.models_versions_figure_quantity import ModelsVersionsFigureQuantity
from ...models.models_versions_figure_response_models_versions_figure import (
    ModelsVersionsFigureResponseModelsVersionsFigure,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    quantity: ModelsVersionsFigureQuantity
    | Unset = ModelsVersionsFigureQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    requirement_set_id: None | Unset | UUID = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_quantity: str | Unset = UNSET
    if not isinstance(quantity, Unset):
        json_quantity = quantity.value

    params["quantity"] = json_quantity

    params["f_min_hz"] = f_min_hz

    params["f_max_hz"] = f_max_hz

    params["delta_f_hz"] = delta_f_hz

    json_speed_rpm: float | None | Unset
    if isinstance(speed_rpm, Unset):
        json_speed_rpm = UNSET
    else:
        json_speed_rpm = speed_rpm
    params["speed_rpm"] = json_speed_rpm

    json_axis: list[str] | None | Unset
    if isinstance(axis, Unset):
        json_axis = UNSET
    elif isinstance(axis, list):
        json_axis = axis

    else:
        json_axis = axis
    params["axis"] = json_axis

    json_requirement_set_id: None | str | Unset
    if isinstance(requirement_set_id, Unset):
        json_requirement_set_id = UNSET
    elif isinstance(requirement_set_id, UUID):
        json_requirement_set_id = str(requirement_set_id)
    else:
        json_requirement_set_id = requirement_set_id
    params["requirement_set_id"] = json_requirement_set_id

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
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/figure".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ModelsVersionsFigureResponseModelsVersionsFigure | Problem | None:
    if response.status_code == 200:
        response_200 = ModelsVersionsFigureResponseModelsVersionsFigure.from_dict(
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
) -> Response[ModelsVersionsFigureResponseModelsVersionsFigure | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: ModelsVersionsFigureQuantity
    | Unset = ModelsVersionsFigureQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    requirement_set_id: None | Unset | UUID = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> Response[ModelsVersionsFigureResponseModelsVersionsFigure | Problem]:
    """The version evaluated like `…/spectrum` as the standard plotly figure: a spectrum per axis

     The version evaluated like ``…/spectrum`` as the standard plotly figure: a spectrum per axis (one
    row each) or a stem plot of the lines, optionally with a requirement set's envelope lines.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        quantity (ModelsVersionsFigureQuantity | Unset): what to plot Default:
            ModelsVersionsFigureQuantity.NARROWBAND_RMS.
        f_min_hz (float | Unset):  Default: 0.0.
        f_max_hz (float | Unset):  Default: 1000.0.
        delta_f_hz (float | Unset):  Default: 1.0.
        speed_rpm (float | None | Unset):
        axis (list[str] | None | Unset):
        requirement_set_id (None | Unset | UUID): draw this requirement set's envelopes (same
            quantity) too
        max_points (int | Unset):  Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ModelsVersionsFigureResponseModelsVersionsFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        quantity=quantity,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        delta_f_hz=delta_f_hz,
        speed_rpm=speed_rpm,
        axis=axis,
        requirement_set_id=requirement_set_id,
        max_points=max_points,
        lang=lang,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: ModelsVersionsFigureQuantity
    | Unset = ModelsVersionsFigureQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    requirement_set_id: None | Unset | UUID = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> ModelsVersionsFigureResponseModelsVersionsFigure | Problem | None:
    """The version evaluated like `…/spectrum` as the standard plotly figure: a spectrum per axis

     The version evaluated like ``…/spectrum`` as the standard plotly figure: a spectrum per axis (one
    row each) or a stem plot of the lines, optionally with a requirement set's envelope lines.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        quantity (ModelsVersionsFigureQuantity | Unset): what to plot Default:
            ModelsVersionsFigureQuantity.NARROWBAND_RMS.
        f_min_hz (float | Unset):  Default: 0.0.
        f_max_hz (float | Unset):  Default: 1000.0.
        delta_f_hz (float | Unset):  Default: 1.0.
        speed_rpm (float | None | Unset):
        axis (list[str] | None | Unset):
        requirement_set_id (None | Unset | UUID): draw this requirement set's envelopes (same
            quantity) too
        max_points (int | Unset):  Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ModelsVersionsFigureResponseModelsVersionsFigure | Problem
    """

    return sync_detailed(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        client=client,
        quantity=quantity,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        delta_f_hz=delta_f_hz,
        speed_rpm=speed_rpm,
        axis=axis,
        requirement_set_id=requirement_set_id,
        max_points=max_points,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: ModelsVersionsFigureQuantity
    | Unset = ModelsVersionsFigureQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    requirement_set_id: None | Unset | UUID = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> Response[ModelsVersionsFigureResponseModelsVersionsFigure | Problem]:
    """The version evaluated like `…/spectrum` as the standard plotly figure: a spectrum per axis

     The version evaluated like ``…/spectrum`` as the standard plotly figure: a spectrum per axis (one
    row each) or a stem plot of the lines, optionally with a requirement set's envelope lines.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        quantity (ModelsVersionsFigureQuantity | Unset): what to plot Default:
            ModelsVersionsFigureQuantity.NARROWBAND_RMS.
        f_min_hz (float | Unset):  Default: 0.0.
        f_max_hz (float | Unset):  Default: 1000.0.
        delta_f_hz (float | Unset):  Default: 1.0.
        speed_rpm (float | None | Unset):
        axis (list[str] | None | Unset):
        requirement_set_id (None | Unset | UUID): draw this requirement set's envelopes (same
            quantity) too
        max_points (int | Unset):  Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ModelsVersionsFigureResponseModelsVersionsFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        quantity=quantity,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        delta_f_hz=delta_f_hz,
        speed_rpm=speed_rpm,
        axis=axis,
        requirement_set_id=requirement_set_id,
        max_points=max_points,
        lang=lang,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: ModelsVersionsFigureQuantity
    | Unset = ModelsVersionsFigureQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
    requirement_set_id: None | Unset | UUID = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> ModelsVersionsFigureResponseModelsVersionsFigure | Problem | None:
    """The version evaluated like `…/spectrum` as the standard plotly figure: a spectrum per axis

     The version evaluated like ``…/spectrum`` as the standard plotly figure: a spectrum per axis (one
    row each) or a stem plot of the lines, optionally with a requirement set's envelope lines.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        quantity (ModelsVersionsFigureQuantity | Unset): what to plot Default:
            ModelsVersionsFigureQuantity.NARROWBAND_RMS.
        f_min_hz (float | Unset):  Default: 0.0.
        f_max_hz (float | Unset):  Default: 1000.0.
        delta_f_hz (float | Unset):  Default: 1.0.
        speed_rpm (float | None | Unset):
        axis (list[str] | None | Unset):
        requirement_set_id (None | Unset | UUID): draw this requirement set's envelopes (same
            quantity) too
        max_points (int | Unset):  Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ModelsVersionsFigureResponseModelsVersionsFigure | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            model_id=model_id,
            version_id=version_id,
            client=client,
            quantity=quantity,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            delta_f_hz=delta_f_hz,
            speed_rpm=speed_rpm,
            axis=axis,
            requirement_set_id=requirement_set_id,
            max_points=max_points,
            lang=lang,
        )
    ).parsed
