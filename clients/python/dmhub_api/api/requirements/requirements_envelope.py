from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.envelope_evaluation import EnvelopeEvaluation
from ...models.problem import Problem
from ...models.requirements_envelope_scale import RequirementsEnvelopeScale
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    requirement_set_id: UUID,
    *,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    n_points: int | Unset = 400,
    scale: RequirementsEnvelopeScale | Unset = RequirementsEnvelopeScale.LOG,
    delta_f_hz: float | None | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_f_min_hz: float | None | Unset
    if isinstance(f_min_hz, Unset):
        json_f_min_hz = UNSET
    else:
        json_f_min_hz = f_min_hz
    params["f_min_hz"] = json_f_min_hz

    json_f_max_hz: float | None | Unset
    if isinstance(f_max_hz, Unset):
        json_f_max_hz = UNSET
    else:
        json_f_max_hz = f_max_hz
    params["f_max_hz"] = json_f_max_hz

    params["n_points"] = n_points

    json_scale: str | Unset = UNSET
    if not isinstance(scale, Unset):
        json_scale = scale.value

    params["scale"] = json_scale

    json_delta_f_hz: float | None | Unset
    if isinstance(delta_f_hz, Unset):
        json_delta_f_hz = UNSET
    else:
        json_delta_f_hz = delta_f_hz
    params["delta_f_hz"] = json_delta_f_hz

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/requirement-sets/{requirement_set_id}/envelope".format(
            project_id=quote(str(project_id), safe=""),
            requirement_set_id=quote(str(requirement_set_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> EnvelopeEvaluation | Problem | None:
    if response.status_code == 200:
        response_200 = EnvelopeEvaluation.from_dict(response.json())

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
) -> Response[EnvelopeEvaluation | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    requirement_set_id: UUID,
    *,
    client: AuthenticatedClient,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    n_points: int | Unset = 400,
    scale: RequirementsEnvelopeScale | Unset = RequirementsEnvelopeScale.LOG,
    delta_f_hz: float | None | Unset = UNSET,
) -> Response[EnvelopeEvaluation | Problem]:
    """The set's envelopes on a grid: `n_points` log- or linearly spaced in [f_min_hz, f_max_hz]

     The set's envelopes on a grid: ``n_points`` log- or linearly spaced in [f_min_hz, f_max_hz] (default
    the band), or the bins k·Δf with ``delta_f_hz``; null outside the band.

    Args:
        project_id (UUID):
        requirement_set_id (UUID):
        f_min_hz (float | None | Unset): default: the lowest band edge
        f_max_hz (float | None | Unset): default: the highest band edge
        n_points (int | Unset):  Default: 400.
        scale (RequirementsEnvelopeScale | Unset):  Default: RequirementsEnvelopeScale.LOG.
        delta_f_hz (float | None | Unset): instead of n_points: the bins k·Δf

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[EnvelopeEvaluation | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        requirement_set_id=requirement_set_id,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        n_points=n_points,
        scale=scale,
        delta_f_hz=delta_f_hz,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    requirement_set_id: UUID,
    *,
    client: AuthenticatedClient,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    n_points: int | Unset = 400,
    scale: RequirementsEnvelopeScale | Unset = RequirementsEnvelopeScale.LOG,
    delta_f_hz: float | None | Unset = UNSET,
) -> EnvelopeEvaluation | Problem | None:
    """The set's envelopes on a grid: `n_points` log- or linearly spaced in [f_min_hz, f_max_hz]

     The set's envelopes on a grid: ``n_points`` log- or linearly spaced in [f_min_hz, f_max_hz] (default
    the band), or the bins k·Δf with ``delta_f_hz``; null outside the band.

    Args:
        project_id (UUID):
        requirement_set_id (UUID):
        f_min_hz (float | None | Unset): default: the lowest band edge
        f_max_hz (float | None | Unset): default: the highest band edge
        n_points (int | Unset):  Default: 400.
        scale (RequirementsEnvelopeScale | Unset):  Default: RequirementsEnvelopeScale.LOG.
        delta_f_hz (float | None | Unset): instead of n_points: the bins k·Δf

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        EnvelopeEvaluation | Problem
    """

    return sync_detailed(
        project_id=project_id,
        requirement_set_id=requirement_set_id,
        client=client,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        n_points=n_points,
        scale=scale,
        delta_f_hz=delta_f_hz,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    requirement_set_id: UUID,
    *,
    client: AuthenticatedClient,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    n_points: int | Unset = 400,
    scale: RequirementsEnvelopeScale | Unset = RequirementsEnvelopeScale.LOG,
    delta_f_hz: float | None | Unset = UNSET,
) -> Response[EnvelopeEvaluation | Problem]:
    """The set's envelopes on a grid: `n_points` log- or linearly spaced in [f_min_hz, f_max_hz]

     The set's envelopes on a grid: ``n_points`` log- or linearly spaced in [f_min_hz, f_max_hz] (default
    the band), or the bins k·Δf with ``delta_f_hz``; null outside the band.

    Args:
        project_id (UUID):
        requirement_set_id (UUID):
        f_min_hz (float | None | Unset): default: the lowest band edge
        f_max_hz (float | None | Unset): default: the highest band edge
        n_points (int | Unset):  Default: 400.
        scale (RequirementsEnvelopeScale | Unset):  Default: RequirementsEnvelopeScale.LOG.
        delta_f_hz (float | None | Unset): instead of n_points: the bins k·Δf

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[EnvelopeEvaluation | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        requirement_set_id=requirement_set_id,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        n_points=n_points,
        scale=scale,
        delta_f_hz=delta_f_hz,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    requirement_set_id: UUID,
    *,
    client: AuthenticatedClient,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    n_points: int | Unset = 400,
    scale: RequirementsEnvelopeScale | Unset = RequirementsEnvelopeScale.LOG,
    delta_f_hz: float | None | Unset = UNSET,
) -> EnvelopeEvaluation | Problem | None:
    """The set's envelopes on a grid: `n_points` log- or linearly spaced in [f_min_hz, f_max_hz]

     The set's envelopes on a grid: ``n_points`` log- or linearly spaced in [f_min_hz, f_max_hz] (default
    the band), or the bins k·Δf with ``delta_f_hz``; null outside the band.

    Args:
        project_id (UUID):
        requirement_set_id (UUID):
        f_min_hz (float | None | Unset): default: the lowest band edge
        f_max_hz (float | None | Unset): default: the highest band edge
        n_points (int | Unset):  Default: 400.
        scale (RequirementsEnvelopeScale | Unset):  Default: RequirementsEnvelopeScale.LOG.
        delta_f_hz (float | None | Unset): instead of n_points: the bins k·Δf

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        EnvelopeEvaluation | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            requirement_set_id=requirement_set_id,
            client=client,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            n_points=n_points,
            scale=scale,
            delta_f_hz=delta_f_hz,
        )
    ).parsed
