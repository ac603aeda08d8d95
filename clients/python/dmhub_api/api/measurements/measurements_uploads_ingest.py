from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.ingest_options import IngestOptions
from ...models.problem import Problem
from ...models.recording_read import RecordingRead
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    upload_id: UUID,
    *,
    body: IngestOptions | None | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/uploads/{upload_id}/ingest".format(
            project_id=quote(str(project_id), safe=""),
            upload_id=quote(str(upload_id), safe=""),
        ),
    }

    if isinstance(body, IngestOptions):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | RecordingRead | None:
    if response.status_code == 201:
        response_201 = RecordingRead.from_dict(response.json())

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
) -> Response[Problem | RecordingRead]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    upload_id: UUID,
    *,
    client: AuthenticatedClient,
    body: IngestOptions | None | Unset = UNSET,
) -> Response[Problem | RecordingRead]:
    """Validate the uploaded file and store it as an immutable recording

     Validate the uploaded file and store it as an immutable recording.

    A file that does not describe its channels — or whose refusal a mapping can fix (unknown unit,
    repeated channel names, missing sample rate …) — leaves the upload waiting (``needs_mapping``, 422
    with
    the raw channels and the ``upload_id``); post again with a ``mapping`` or ``fs_hz``. Any other
    refused
    file is deleted: nothing of it remains.

    Args:
        project_id (UUID):
        upload_id (UUID):
        body (IngestOptions | None | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RecordingRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        upload_id=upload_id,
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    upload_id: UUID,
    *,
    client: AuthenticatedClient,
    body: IngestOptions | None | Unset = UNSET,
) -> Problem | RecordingRead | None:
    """Validate the uploaded file and store it as an immutable recording

     Validate the uploaded file and store it as an immutable recording.

    A file that does not describe its channels — or whose refusal a mapping can fix (unknown unit,
    repeated channel names, missing sample rate …) — leaves the upload waiting (``needs_mapping``, 422
    with
    the raw channels and the ``upload_id``); post again with a ``mapping`` or ``fs_hz``. Any other
    refused
    file is deleted: nothing of it remains.

    Args:
        project_id (UUID):
        upload_id (UUID):
        body (IngestOptions | None | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RecordingRead
    """

    return sync_detailed(
        project_id=project_id,
        upload_id=upload_id,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    upload_id: UUID,
    *,
    client: AuthenticatedClient,
    body: IngestOptions | None | Unset = UNSET,
) -> Response[Problem | RecordingRead]:
    """Validate the uploaded file and store it as an immutable recording

     Validate the uploaded file and store it as an immutable recording.

    A file that does not describe its channels — or whose refusal a mapping can fix (unknown unit,
    repeated channel names, missing sample rate …) — leaves the upload waiting (``needs_mapping``, 422
    with
    the raw channels and the ``upload_id``); post again with a ``mapping`` or ``fs_hz``. Any other
    refused
    file is deleted: nothing of it remains.

    Args:
        project_id (UUID):
        upload_id (UUID):
        body (IngestOptions | None | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RecordingRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        upload_id=upload_id,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    upload_id: UUID,
    *,
    client: AuthenticatedClient,
    body: IngestOptions | None | Unset = UNSET,
) -> Problem | RecordingRead | None:
    """Validate the uploaded file and store it as an immutable recording

     Validate the uploaded file and store it as an immutable recording.

    A file that does not describe its channels — or whose refusal a mapping can fix (unknown unit,
    repeated channel names, missing sample rate …) — leaves the upload waiting (``needs_mapping``, 422
    with
    the raw channels and the ``upload_id``); post again with a ``mapping`` or ``fs_hz``. Any other
    refused
    file is deleted: nothing of it remains.

    Args:
        project_id (UUID):
        upload_id (UUID):
        body (IngestOptions | None | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RecordingRead
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            upload_id=upload_id,
            client=client,
            body=body,
        )
    ).parsed
