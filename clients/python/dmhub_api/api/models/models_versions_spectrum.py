from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.models_versions_spectrum_quantity import ModelsVersionsSpectrumQuantity
from ...models.problem import Problem
from ...models.spectrum_evaluation import SpectrumEvaluation
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    quantity: ModelsVersionsSpectrumQuantity
    | Unset = ModelsVersionsSpectrumQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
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

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/spectrum".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | SpectrumEvaluation | None:
    if response.status_code == 200:
        response_200 = SpectrumEvaluation.from_dict(response.json())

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
) -> Response[Problem | SpectrumEvaluation]:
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
    quantity: ModelsVersionsSpectrumQuantity
    | Unset = ModelsVersionsSpectrumQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
) -> Response[Problem | SpectrumEvaluation]:
    """The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz

     The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz, f_max_hz], or the lines (0-p or rms). Lines have no
    PSD and continuous spectra no lines: those requests answer 422 naming both.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        quantity (ModelsVersionsSpectrumQuantity | Unset): what to evaluate: a binned spectrum
            (psd, narrowband_rms) or lines Default: ModelsVersionsSpectrumQuantity.NARROWBAND_RMS.
        f_min_hz (float | Unset): lowest frequency [Hz] Default: 0.0.
        f_max_hz (float | Unset): highest frequency [Hz] Default: 1000.0.
        delta_f_hz (float | Unset): bin width Δf [Hz]: the grid k·Δf and the narrowband RMS bins
            Default: 1.0.
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        axis (list[str] | None | Unset): only these axes (repeat the parameter)

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SpectrumEvaluation]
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
    quantity: ModelsVersionsSpectrumQuantity
    | Unset = ModelsVersionsSpectrumQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
) -> Problem | SpectrumEvaluation | None:
    """The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz

     The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz, f_max_hz], or the lines (0-p or rms). Lines have no
    PSD and continuous spectra no lines: those requests answer 422 naming both.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        quantity (ModelsVersionsSpectrumQuantity | Unset): what to evaluate: a binned spectrum
            (psd, narrowband_rms) or lines Default: ModelsVersionsSpectrumQuantity.NARROWBAND_RMS.
        f_min_hz (float | Unset): lowest frequency [Hz] Default: 0.0.
        f_max_hz (float | Unset): highest frequency [Hz] Default: 1000.0.
        delta_f_hz (float | Unset): bin width Δf [Hz]: the grid k·Δf and the narrowband RMS bins
            Default: 1.0.
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        axis (list[str] | None | Unset): only these axes (repeat the parameter)

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SpectrumEvaluation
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
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: ModelsVersionsSpectrumQuantity
    | Unset = ModelsVersionsSpectrumQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
) -> Response[Problem | SpectrumEvaluation]:
    """The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz

     The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz, f_max_hz], or the lines (0-p or rms). Lines have no
    PSD and continuous spectra no lines: those requests answer 422 naming both.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        quantity (ModelsVersionsSpectrumQuantity | Unset): what to evaluate: a binned spectrum
            (psd, narrowband_rms) or lines Default: ModelsVersionsSpectrumQuantity.NARROWBAND_RMS.
        f_min_hz (float | Unset): lowest frequency [Hz] Default: 0.0.
        f_max_hz (float | Unset): highest frequency [Hz] Default: 1000.0.
        delta_f_hz (float | Unset): bin width Δf [Hz]: the grid k·Δf and the narrowband RMS bins
            Default: 1.0.
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        axis (list[str] | None | Unset): only these axes (repeat the parameter)

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SpectrumEvaluation]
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
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    quantity: ModelsVersionsSpectrumQuantity
    | Unset = ModelsVersionsSpectrumQuantity.NARROWBAND_RMS,
    f_min_hz: float | Unset = 0.0,
    f_max_hz: float | Unset = 1000.0,
    delta_f_hz: float | Unset = 1.0,
    speed_rpm: float | None | Unset = UNSET,
    axis: list[str] | None | Unset = UNSET,
) -> Problem | SpectrumEvaluation | None:
    """The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz

     The version evaluated on a frequency grid: per axis the PSD [unit²/Hz] or the narrowband RMS per bin
    of Δf [unit rms] on the bins k·Δf in [f_min_hz, f_max_hz], or the lines (0-p or rms). Lines have no
    PSD and continuous spectra no lines: those requests answer 422 naming both.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        quantity (ModelsVersionsSpectrumQuantity | Unset): what to evaluate: a binned spectrum
            (psd, narrowband_rms) or lines Default: ModelsVersionsSpectrumQuantity.NARROWBAND_RMS.
        f_min_hz (float | Unset): lowest frequency [Hz] Default: 0.0.
        f_max_hz (float | Unset): highest frequency [Hz] Default: 1000.0.
        delta_f_hz (float | Unset): bin width Δf [Hz]: the grid k·Δf and the narrowband RMS bins
            Default: 1.0.
        speed_rpm (float | None | Unset): wheel speed [rpm], for speed-dependent models
        axis (list[str] | None | Unset): only these axes (repeat the parameter)

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SpectrumEvaluation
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
        )
    ).parsed
