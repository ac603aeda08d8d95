from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.jig_correction_read import JigCorrectionRead
from ...models.problem import Problem
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    project_id: UUID,
    campaign_id: UUID,
    *,
    body: File | Unset = UNSET,
    filename: None | str | Unset = UNSET,
    name: None | str | Unset = UNSET,
    points: None | str | Unset = UNSET,
    recording_id: None | Unset | UUID = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    params: dict[str, Any] = {}

    json_filename: None | str | Unset
    if isinstance(filename, Unset):
        json_filename = UNSET
    else:
        json_filename = filename
    params["filename"] = json_filename

    json_name: None | str | Unset
    if isinstance(name, Unset):
        json_name = UNSET
    else:
        json_name = name
    params["name"] = json_name

    json_points: None | str | Unset
    if isinstance(points, Unset):
        json_points = UNSET
    else:
        json_points = points
    params["points"] = json_points

    json_recording_id: None | str | Unset
    if isinstance(recording_id, Unset):
        json_recording_id = UNSET
    elif isinstance(recording_id, UUID):
        json_recording_id = str(recording_id)
    else:
        json_recording_id = recording_id
    params["recording_id"] = json_recording_id

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/campaigns/{campaign_id}/jig-corrections".format(
            project_id=quote(str(project_id), safe=""),
            campaign_id=quote(str(campaign_id), safe=""),
        ),
        "params": params,
    }

    if not isinstance(body, Unset):
        _kwargs["content"] = body.payload
    headers["Content-Type"] = "application/octet-stream"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> JigCorrectionRead | Problem | None:
    if response.status_code == 201:
        response_201 = JigCorrectionRead.from_dict(response.json())

        return response_201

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

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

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
) -> Response[JigCorrectionRead | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    campaign_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: None | str | Unset = UNSET,
    name: None | str | Unset = UNSET,
    points: None | str | Unset = UNSET,
    recording_id: None | Unset | UUID = UNSET,
) -> Response[JigCorrectionRead | Problem]:
    """Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω)

     Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω); or compute it from
    an FRF recording already uploaded to a run of the campaign (``recording_id``, empty body).

    Args:
        project_id (UUID):
        campaign_id (UUID):
        filename (None | str | Unset): FRF set file name (.h5 or .uff); required unless
            recording_id is given
        name (None | str | Unset):
        points (None | str | Unset): UFF / FRF recording: excitation points as JSON {"node": [x,
            y, z]} in metres
        recording_id (None | Unset | UUID): instead of a file: an FRF recording (kind frf) of a
            run of this campaign, whose FRFs are used as an uploaded UFF FRF set would be (no body)
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JigCorrectionRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        campaign_id=campaign_id,
        body=body,
        filename=filename,
        name=name,
        points=points,
        recording_id=recording_id,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    campaign_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: None | str | Unset = UNSET,
    name: None | str | Unset = UNSET,
    points: None | str | Unset = UNSET,
    recording_id: None | Unset | UUID = UNSET,
) -> JigCorrectionRead | Problem | None:
    """Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω)

     Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω); or compute it from
    an FRF recording already uploaded to a run of the campaign (``recording_id``, empty body).

    Args:
        project_id (UUID):
        campaign_id (UUID):
        filename (None | str | Unset): FRF set file name (.h5 or .uff); required unless
            recording_id is given
        name (None | str | Unset):
        points (None | str | Unset): UFF / FRF recording: excitation points as JSON {"node": [x,
            y, z]} in metres
        recording_id (None | Unset | UUID): instead of a file: an FRF recording (kind frf) of a
            run of this campaign, whose FRFs are used as an uploaded UFF FRF set would be (no body)
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JigCorrectionRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        campaign_id=campaign_id,
        client=client,
        body=body,
        filename=filename,
        name=name,
        points=points,
        recording_id=recording_id,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    campaign_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: None | str | Unset = UNSET,
    name: None | str | Unset = UNSET,
    points: None | str | Unset = UNSET,
    recording_id: None | Unset | UUID = UNSET,
) -> Response[JigCorrectionRead | Problem]:
    """Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω)

     Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω); or compute it from
    an FRF recording already uploaded to a run of the campaign (``recording_id``, empty body).

    Args:
        project_id (UUID):
        campaign_id (UUID):
        filename (None | str | Unset): FRF set file name (.h5 or .uff); required unless
            recording_id is given
        name (None | str | Unset):
        points (None | str | Unset): UFF / FRF recording: excitation points as JSON {"node": [x,
            y, z]} in metres
        recording_id (None | Unset | UUID): instead of a file: an FRF recording (kind frf) of a
            run of this campaign, whose FRFs are used as an uploaded UFF FRF set would be (no body)
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JigCorrectionRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        campaign_id=campaign_id,
        body=body,
        filename=filename,
        name=name,
        points=points,
        recording_id=recording_id,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    campaign_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: None | str | Unset = UNSET,
    name: None | str | Unset = UNSET,
    points: None | str | Unset = UNSET,
    recording_id: None | Unset | UUID = UNSET,
) -> JigCorrectionRead | Problem | None:
    """Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω)

     Upload an FRF set of the dynamometer + jig (raw body) and compute Q(ω) = S·R#(ω); or compute it from
    an FRF recording already uploaded to a run of the campaign (``recording_id``, empty body).

    Args:
        project_id (UUID):
        campaign_id (UUID):
        filename (None | str | Unset): FRF set file name (.h5 or .uff); required unless
            recording_id is given
        name (None | str | Unset):
        points (None | str | Unset): UFF / FRF recording: excitation points as JSON {"node": [x,
            y, z]} in metres
        recording_id (None | Unset | UUID): instead of a file: an FRF recording (kind frf) of a
            run of this campaign, whose FRFs are used as an uploaded UFF FRF set would be (no body)
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JigCorrectionRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            campaign_id=campaign_id,
            client=client,
            body=body,
            filename=filename,
            name=name,
            points=points,
            recording_id=recording_id,
        )
    ).parsed
