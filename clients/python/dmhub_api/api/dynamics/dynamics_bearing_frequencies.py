from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.bearing_frequencies_read import BearingFrequenciesRead
from ...models.dynamics_bearing_frequencies_rotating_ring_type_0 import (
    DynamicsBearingFrequenciesRotatingRingType0,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    equipment_id: UUID,
    *,
    speed_rpm: float,
    rotating_ring: DynamicsBearingFrequenciesRotatingRingType0 | None | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["speed_rpm"] = speed_rpm

    json_rotating_ring: None | str | Unset
    if isinstance(rotating_ring, Unset):
        json_rotating_ring = UNSET
    elif isinstance(rotating_ring, DynamicsBearingFrequenciesRotatingRingType0):
        json_rotating_ring = rotating_ring.value
    else:
        json_rotating_ring = rotating_ring
    params["rotating_ring"] = json_rotating_ring

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/equipment/{equipment_id}/dynamics/bearing-frequencies".format(
            project_id=quote(str(project_id), safe=""),
            equipment_id=quote(str(equipment_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> BearingFrequenciesRead | Problem | None:
    if response.status_code == 200:
        response_200 = BearingFrequenciesRead.from_dict(response.json())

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
) -> Response[BearingFrequenciesRead | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    equipment_id: UUID,
    *,
    client: AuthenticatedClient,
    speed_rpm: float,
    rotating_ring: DynamicsBearingFrequenciesRotatingRingType0 | None | Unset = UNSET,
) -> Response[BearingFrequenciesRead | Problem]:
    """Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed

     Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed
    (eqs. 10.1.2-1 … -4), with each line's order h (its multiple of the shaft speed).

    Args:
        project_id (UUID):
        equipment_id (UUID):
        speed_rpm (float): shaft speed [rpm]; the sign is the sense of rotation
        rotating_ring (DynamicsBearingFrequenciesRotatingRingType0 | None | Unset): default: the
            bearing's own setting

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BearingFrequenciesRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        equipment_id=equipment_id,
        speed_rpm=speed_rpm,
        rotating_ring=rotating_ring,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    equipment_id: UUID,
    *,
    client: AuthenticatedClient,
    speed_rpm: float,
    rotating_ring: DynamicsBearingFrequenciesRotatingRingType0 | None | Unset = UNSET,
) -> BearingFrequenciesRead | Problem | None:
    """Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed

     Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed
    (eqs. 10.1.2-1 … -4), with each line's order h (its multiple of the shaft speed).

    Args:
        project_id (UUID):
        equipment_id (UUID):
        speed_rpm (float): shaft speed [rpm]; the sign is the sense of rotation
        rotating_ring (DynamicsBearingFrequenciesRotatingRingType0 | None | Unset): default: the
            bearing's own setting

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BearingFrequenciesRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        equipment_id=equipment_id,
        client=client,
        speed_rpm=speed_rpm,
        rotating_ring=rotating_ring,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    equipment_id: UUID,
    *,
    client: AuthenticatedClient,
    speed_rpm: float,
    rotating_ring: DynamicsBearingFrequenciesRotatingRingType0 | None | Unset = UNSET,
) -> Response[BearingFrequenciesRead | Problem]:
    """Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed

     Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed
    (eqs. 10.1.2-1 … -4), with each line's order h (its multiple of the shaft speed).

    Args:
        project_id (UUID):
        equipment_id (UUID):
        speed_rpm (float): shaft speed [rpm]; the sign is the sense of rotation
        rotating_ring (DynamicsBearingFrequenciesRotatingRingType0 | None | Unset): default: the
            bearing's own setting

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BearingFrequenciesRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        equipment_id=equipment_id,
        speed_rpm=speed_rpm,
        rotating_ring=rotating_ring,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    equipment_id: UUID,
    *,
    client: AuthenticatedClient,
    speed_rpm: float,
    rotating_ring: DynamicsBearingFrequenciesRotatingRingType0 | None | Unset = UNSET,
) -> BearingFrequenciesRead | Problem | None:
    """Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed

     Cage, ball spin, ball defect, outer and inner race frequencies of the wheel's bearing at a speed
    (eqs. 10.1.2-1 … -4), with each line's order h (its multiple of the shaft speed).

    Args:
        project_id (UUID):
        equipment_id (UUID):
        speed_rpm (float): shaft speed [rpm]; the sign is the sense of rotation
        rotating_ring (DynamicsBearingFrequenciesRotatingRingType0 | None | Unset): default: the
            bearing's own setting

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BearingFrequenciesRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            equipment_id=equipment_id,
            client=client,
            speed_rpm=speed_rpm,
            rotating_ring=rotating_ring,
        )
    ).parsed
