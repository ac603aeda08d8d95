from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.recording_read import RecordingRead
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    project_id: UUID,
    run_id: UUID,
    *,
    body: File | Unset = UNSET,
    filename: str,
    fs_hz: float | None | Unset = UNSET,
    mapping: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    params: dict[str, Any] = {}

    params["filename"] = filename

    json_fs_hz: float | None | Unset
    if isinstance(fs_hz, Unset):
        json_fs_hz = UNSET
    else:
        json_fs_hz = fs_hz
    params["fs_hz"] = json_fs_hz

    json_mapping: None | str | Unset
    if isinstance(mapping, Unset):
        json_mapping = UNSET
    else:
        json_mapping = mapping
    params["mapping"] = json_mapping

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/runs/{run_id}/recordings".format(
            project_id=quote(str(project_id), safe=""),
            run_id=quote(str(run_id), safe=""),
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
    run_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: str,
    fs_hz: float | None | Unset = UNSET,
    mapping: None | str | Unset = UNSET,
) -> Response[Problem | RecordingRead]:
    """Upload a whole file as the raw request body and ingest it in one request

     Upload a whole file as the raw request body and ingest it in one request.

    For large files or flaky connections use the resumable ``…/uploads`` flow; when the file needs a
    channel mapping (or its refusal is one a mapping can fix), the 422 answer carries the ``upload_id``
    to
    post the mapping to — the file is kept, not sent again. The upload row is committed before the body
    streams and the recording inserted in a short transaction at the end: no database transaction is
    open while the body streams or the file is read.

    Args:
        project_id (UUID):
        run_id (UUID):
        filename (str): the file's name (its format)
        fs_hz (float | None | Unset): sample rate [Hz] when the file does not state it
        mapping (None | str | Unset): the channel mapping as a JSON list of {key, name, quantity,
            unit, axis, sensor, skip} (as posted to …/uploads/{id}/ingest), for files that do not
            describe their channels; a longer one goes in the body of the resumable flow's ingest
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RecordingRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        run_id=run_id,
        body=body,
        filename=filename,
        fs_hz=fs_hz,
        mapping=mapping,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    run_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: str,
    fs_hz: float | None | Unset = UNSET,
    mapping: None | str | Unset = UNSET,
) -> Problem | RecordingRead | None:
    """Upload a whole file as the raw request body and ingest it in one request

     Upload a whole file as the raw request body and ingest it in one request.

    For large files or flaky connections use the resumable ``…/uploads`` flow; when the file needs a
    channel mapping (or its refusal is one a mapping can fix), the 422 answer carries the ``upload_id``
    to
    post the mapping to — the file is kept, not sent again. The upload row is committed before the body
    streams and the recording inserted in a short transaction at the end: no database transaction is
    open while the body streams or the file is read.

    Args:
        project_id (UUID):
        run_id (UUID):
        filename (str): the file's name (its format)
        fs_hz (float | None | Unset): sample rate [Hz] when the file does not state it
        mapping (None | str | Unset): the channel mapping as a JSON list of {key, name, quantity,
            unit, axis, sensor, skip} (as posted to …/uploads/{id}/ingest), for files that do not
            describe their channels; a longer one goes in the body of the resumable flow's ingest
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RecordingRead
    """

    return sync_detailed(
        project_id=project_id,
        run_id=run_id,
        client=client,
        body=body,
        filename=filename,
        fs_hz=fs_hz,
        mapping=mapping,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    run_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: str,
    fs_hz: float | None | Unset = UNSET,
    mapping: None | str | Unset = UNSET,
) -> Response[Problem | RecordingRead]:
    """Upload a whole file as the raw request body and ingest it in one request

     Upload a whole file as the raw request body and ingest it in one request.

    For large files or flaky connections use the resumable ``…/uploads`` flow; when the file needs a
    channel mapping (or its refusal is one a mapping can fix), the 422 answer carries the ``upload_id``
    to
    post the mapping to — the file is kept, not sent again. The upload row is committed before the body
    streams and the recording inserted in a short transaction at the end: no database transaction is
    open while the body streams or the file is read.

    Args:
        project_id (UUID):
        run_id (UUID):
        filename (str): the file's name (its format)
        fs_hz (float | None | Unset): sample rate [Hz] when the file does not state it
        mapping (None | str | Unset): the channel mapping as a JSON list of {key, name, quantity,
            unit, axis, sensor, skip} (as posted to …/uploads/{id}/ingest), for files that do not
            describe their channels; a longer one goes in the body of the resumable flow's ingest
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RecordingRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        run_id=run_id,
        body=body,
        filename=filename,
        fs_hz=fs_hz,
        mapping=mapping,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    run_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    filename: str,
    fs_hz: float | None | Unset = UNSET,
    mapping: None | str | Unset = UNSET,
) -> Problem | RecordingRead | None:
    """Upload a whole file as the raw request body and ingest it in one request

     Upload a whole file as the raw request body and ingest it in one request.

    For large files or flaky connections use the resumable ``…/uploads`` flow; when the file needs a
    channel mapping (or its refusal is one a mapping can fix), the 422 answer carries the ``upload_id``
    to
    post the mapping to — the file is kept, not sent again. The upload row is committed before the body
    streams and the recording inserted in a short transaction at the end: no database transaction is
    open while the body streams or the file is read.

    Args:
        project_id (UUID):
        run_id (UUID):
        filename (str): the file's name (its format)
        fs_hz (float | None | Unset): sample rate [Hz] when the file does not state it
        mapping (None | str | Unset): the channel mapping as a JSON list of {key, name, quantity,
            unit, axis, sensor, skip} (as posted to …/uploads/{id}/ingest), for files that do not
            describe their channels; a longer one goes in the body of the resumable flow's ingest
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RecordingRead
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            run_id=run_id,
            client=client,
            body=body,
            filename=filename,
            fs_hz=fs_hz,
            mapping=mapping,
        )
    ).parsed
