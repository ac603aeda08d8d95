from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.models_versions_speed_figure_colour_scale import (
    ModelsVersionsSpeedFigureColourScale,
)
from ...models.models_versions_speed_figure_response_models_versions_speed_figure import (
    ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    axis: None | str | Unset = UNSET,
    colour_scale: ModelsVersionsSpeedFigureColourScale
    | Unset = ModelsVersionsSpeedFigureColourScale.DB,
    max_bins: int | Unset = 1024,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_axis: None | str | Unset
    if isinstance(axis, Unset):
        json_axis = UNSET
    else:
        json_axis = axis
    params["axis"] = json_axis

    json_colour_scale: str | Unset = UNSET
    if not isinstance(colour_scale, Unset):
        json_colour_scale = colour_scale.value

    params["colour_scale"] = json_colour_scale

    params["max_bins"] = max_bins

    json_lang: None | str | Unset
    if isinstance(lang, Unset):
        json_lang = UNSET
    else:
        json_lang = lang
    params["lang"] = json_lang

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/speed-figure".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem | None:
    if response.status_code == 200:
        response_200 = (
            ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure.from_dict(
                response.json()
            )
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
) -> Response[ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem]:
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
    axis: None | str | Unset = UNSET,
    colour_scale: ModelsVersionsSpeedFigureColourScale
    | Unset = ModelsVersionsSpeedFigureColourScale.DB,
    max_bins: int | Unset = 1024,
    lang: None | str | Unset = UNSET,
) -> Response[ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem]:
    """The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap

     The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap
    (frequency [Hz] across, speed [rpm] up, colour the model's PSD or narrowband RMS): the measurements
    themselves, without interpolation. ``…/figure?speed_rpm=`` draws the spectrum at one speed
    (interpolated in power between the measured ones).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        axis (None | str | Unset): the speed-spectrum axis (default the version's first)
        colour_scale (ModelsVersionsSpeedFigureColourScale | Unset): colour as dB (10·log10 PSD,
            20·log10 rms) or linear Default: ModelsVersionsSpeedFigureColourScale.DB.
        max_bins (int | Unset): frequency columns at most Default: 1024.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        axis=axis,
        colour_scale=colour_scale,
        max_bins=max_bins,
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
    axis: None | str | Unset = UNSET,
    colour_scale: ModelsVersionsSpeedFigureColourScale
    | Unset = ModelsVersionsSpeedFigureColourScale.DB,
    max_bins: int | Unset = 1024,
    lang: None | str | Unset = UNSET,
) -> ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem | None:
    """The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap

     The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap
    (frequency [Hz] across, speed [rpm] up, colour the model's PSD or narrowband RMS): the measurements
    themselves, without interpolation. ``…/figure?speed_rpm=`` draws the spectrum at one speed
    (interpolated in power between the measured ones).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        axis (None | str | Unset): the speed-spectrum axis (default the version's first)
        colour_scale (ModelsVersionsSpeedFigureColourScale | Unset): colour as dB (10·log10 PSD,
            20·log10 rms) or linear Default: ModelsVersionsSpeedFigureColourScale.DB.
        max_bins (int | Unset): frequency columns at most Default: 1024.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem
    """

    return sync_detailed(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        client=client,
        axis=axis,
        colour_scale=colour_scale,
        max_bins=max_bins,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    axis: None | str | Unset = UNSET,
    colour_scale: ModelsVersionsSpeedFigureColourScale
    | Unset = ModelsVersionsSpeedFigureColourScale.DB,
    max_bins: int | Unset = 1024,
    lang: None | str | Unset = UNSET,
) -> Response[ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem]:
    """The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap

     The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap
    (frequency [Hz] across, speed [rpm] up, colour the model's PSD or narrowband RMS): the measurements
    themselves, without interpolation. ``…/figure?speed_rpm=`` draws the spectrum at one speed
    (interpolated in power between the measured ones).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        axis (None | str | Unset): the speed-spectrum axis (default the version's first)
        colour_scale (ModelsVersionsSpeedFigureColourScale | Unset): colour as dB (10·log10 PSD,
            20·log10 rms) or linear Default: ModelsVersionsSpeedFigureColourScale.DB.
        max_bins (int | Unset): frequency columns at most Default: 1024.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        axis=axis,
        colour_scale=colour_scale,
        max_bins=max_bins,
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
    axis: None | str | Unset = UNSET,
    colour_scale: ModelsVersionsSpeedFigureColourScale
    | Unset = ModelsVersionsSpeedFigureColourScale.DB,
    max_bins: int | Unset = 1024,
    lang: None | str | Unset = UNSET,
) -> ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem | None:
    """The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap

     The spectra a speed spectrum stores, one per measured speed, as the standard waterfall heatmap
    (frequency [Hz] across, speed [rpm] up, colour the model's PSD or narrowband RMS): the measurements
    themselves, without interpolation. ``…/figure?speed_rpm=`` draws the spectrum at one speed
    (interpolated in power between the measured ones).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        axis (None | str | Unset): the speed-spectrum axis (default the version's first)
        colour_scale (ModelsVersionsSpeedFigureColourScale | Unset): colour as dB (10·log10 PSD,
            20·log10 rms) or linear Default: ModelsVersionsSpeedFigureColourScale.DB.
        max_bins (int | Unset): frequency columns at most Default: 1024.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ModelsVersionsSpeedFigureResponseModelsVersionsSpeedFigure | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            model_id=model_id,
            version_id=version_id,
            client=client,
            axis=axis,
            colour_scale=colour_scale,
            max_bins=max_bins,
            lang=lang,
        )
    ).parsed
