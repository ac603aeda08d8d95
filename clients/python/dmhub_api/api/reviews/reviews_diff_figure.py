from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.reviews_diff_figure_response_reviews_diff_figure import (
    ReviewsDiffFigureResponseReviewsDiffFigure,
)
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    against: UUID,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_against = str(against)
    params["against"] = json_against

    params["f_min_hz"] = f_min_hz

    params["f_max_hz"] = f_max_hz

    params["delta_f_hz"] = delta_f_hz

    json_speed_rpm: float | None | Unset
    if isinstance(speed_rpm, Unset):
        json_speed_rpm = UNSET
    else:
        json_speed_rpm = speed_rpm
    params["speed_rpm"] = json_speed_rpm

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
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/diff/figure".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | ReviewsDiffFigureResponseReviewsDiffFigure | None:
    if response.status_code == 200:
        response_200 = ReviewsDiffFigureResponseReviewsDiffFigure.from_dict(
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
) -> Response[Problem | ReviewsDiffFigureResponseReviewsDiffFigure]:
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
    against: UUID,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> Response[Problem | ReviewsDiffFigureResponseReviewsDiffFigure]:
    """Both versions overlaid, one row per axis: line tables as stems

     Both versions overlaid, one row per axis: line tables as stems (rms), continuous spectra as the
    narrowband RMS per bin of ``delta_f_hz`` — the older version grey, the newer in colour. Axes that
    cannot be drawn as a spectrum (statistics, waveforms without one) are listed in
    ``layout.meta.not_drawn``.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        against (UUID): the other version of the same model (the older side)
        f_min_hz (float | Unset): lowest frequency [Hz] Default: 0.0.
        f_max_hz (float | Unset): highest frequency [Hz] Default: 1000.0.
        delta_f_hz (float | Unset): bin width of the narrowband RMS [Hz] Default: 1.0.
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        max_points (int | Unset):  Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | ReviewsDiffFigureResponseReviewsDiffFigure]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        against=against,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        delta_f_hz=delta_f_hz,
        speed_rpm=speed_rpm,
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
    against: UUID,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> Problem | ReviewsDiffFigureResponseReviewsDiffFigure | None:
    """Both versions overlaid, one row per axis: line tables as stems

     Both versions overlaid, one row per axis: line tables as stems (rms), continuous spectra as the
    narrowband RMS per bin of ``delta_f_hz`` — the older version grey, the newer in colour. Axes that
    cannot be drawn as a spectrum (statistics, waveforms without one) are listed in
    ``layout.meta.not_drawn``.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        against (UUID): the other version of the same model (the older side)
        f_min_hz (float | Unset): lowest frequency [Hz] Default: 0.0.
        f_max_hz (float | Unset): highest frequency [Hz] Default: 1000.0.
        delta_f_hz (float | Unset): bin width of the narrowband RMS [Hz] Default: 1.0.
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        max_points (int | Unset):  Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | ReviewsDiffFigureResponseReviewsDiffFigure
    """

    return sync_detailed(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        client=client,
        against=against,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        delta_f_hz=delta_f_hz,
        speed_rpm=speed_rpm,
        max_points=max_points,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    against: UUID,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> Response[Problem | ReviewsDiffFigureResponseReviewsDiffFigure]:
    """Both versions overlaid, one row per axis: line tables as stems

     Both versions overlaid, one row per axis: line tables as stems (rms), continuous spectra as the
    narrowband RMS per bin of ``delta_f_hz`` — the older version grey, the newer in colour. Axes that
    cannot be drawn as a spectrum (statistics, waveforms without one) are listed in
    ``layout.meta.not_drawn``.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        against (UUID): the other version of the same model (the older side)
        f_min_hz (float | Unset): lowest frequency [Hz] Default: 0.0.
        f_max_hz (float | Unset): highest frequency [Hz] Default: 1000.0.
        delta_f_hz (float | Unset): bin width of the narrowband RMS [Hz] Default: 1.0.
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        max_points (int | Unset):  Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | ReviewsDiffFigureResponseReviewsDiffFigure]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        against=against,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        delta_f_hz=delta_f_hz,
        speed_rpm=speed_rpm,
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
    against: UUID,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    max_points: int | Unset = 2000,
    lang: None | str | Unset = UNSET,
) -> Problem | ReviewsDiffFigureResponseReviewsDiffFigure | None:
    """Both versions overlaid, one row per axis: line tables as stems

     Both versions overlaid, one row per axis: line tables as stems (rms), continuous spectra as the
    narrowband RMS per bin of ``delta_f_hz`` — the older version grey, the newer in colour. Axes that
    cannot be drawn as a spectrum (statistics, waveforms without one) are listed in
    ``layout.meta.not_drawn``.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        against (UUID): the other version of the same model (the older side)
        f_min_hz (float | Unset): lowest frequency [Hz] Default: 0.0.
        f_max_hz (float | Unset): highest frequency [Hz] Default: 1000.0.
        delta_f_hz (float | Unset): bin width of the narrowband RMS [Hz] Default: 1.0.
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        max_points (int | Unset):  Default: 2000.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | ReviewsDiffFigureResponseReviewsDiffFigure
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            model_id=model_id,
            version_id=version_id,
            client=client,
            against=against,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            delta_f_hz=delta_f_hz,
            speed_rpm=speed_rpm,
            max_points=max_points,
            lang=lang,
        )
    ).parsed
