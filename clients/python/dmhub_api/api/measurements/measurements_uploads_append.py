from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.upload_read import UploadRead
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    project_id: UUID,
    upload_id: UUID,
    *,
    body: File | Unset = UNSET,
    upload_offset: int | Unset = 0,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(upload_offset, Unset):
        headers["upload-offset"] = str(upload_offset)

    _kwargs: dict[str, Any] = {
        "method": "put",
        "url": "/api/v1/projects/{project_id}/uploads/{upload_id}/content".format(
            project_id=quote(str(project_id), safe=""),
            upload_id=quote(str(upload_id), safe=""),
        ),
    }

    if not isinstance(body, Unset):
        _kwargs["content"] = body.payload
    headers["Content-Type"] = "application/octet-stream"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | UploadRead | None:
    if response.status_code == 200:
        response_200 = UploadRead.from_dict(response.json())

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
) -> Response[Problem | UploadRead]:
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
    body: File | Unset = UNSET,
    upload_offset: int | Unset = 0,
) -> Response[Problem | UploadRead]:
    """Stream (part of) the file's bytes as the raw request body, starting at `Upload-Offset`

     Stream (part of) the file's bytes as the raw request body, starting at ``Upload-Offset``. The bytes
    are durable (and counted in ``received_bytes``) every 16 MiB, so a part cut off midway resumes from
    there.

    Args:
        project_id (UUID):
        upload_id (UUID):
        upload_offset (int | Unset): byte offset of this part (resume) Default: 0.
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | UploadRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        upload_id=upload_id,
        body=body,
        upload_offset=upload_offset,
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
    body: File | Unset = UNSET,
    upload_offset: int | Unset = 0,
) -> Problem | UploadRead | None:
    """Stream (part of) the file's bytes as the raw request body, starting at `Upload-Offset`

     Stream (part of) the file's bytes as the raw request body, starting at ``Upload-Offset``. The bytes
    are durable (and counted in ``received_bytes``) every 16 MiB, so a part cut off midway resumes from
    there.

    Args:
        project_id (UUID):
        upload_id (UUID):
        upload_offset (int | Unset): byte offset of this part (resume) Default: 0.
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | UploadRead
    """

    return sync_detailed(
        project_id=project_id,
        upload_id=upload_id,
        client=client,
        body=body,
        upload_offset=upload_offset,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    upload_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    upload_offset: int | Unset = 0,
) -> Response[Problem | UploadRead]:
    """Stream (part of) the file's bytes as the raw request body, starting at `Upload-Offset`

     Stream (part of) the file's bytes as the raw request body, starting at ``Upload-Offset``. The bytes
    are durable (and counted in ``received_bytes``) every 16 MiB, so a part cut off midway resumes from
    there.

    Args:
        project_id (UUID):
        upload_id (UUID):
        upload_offset (int | Unset): byte offset of this part (resume) Default: 0.
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | UploadRead]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        upload_id=upload_id,
        body=body,
        upload_offset=upload_offset,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    upload_id: UUID,
    *,
    client: AuthenticatedClient,
    body: File | Unset = UNSET,
    upload_offset: int | Unset = 0,
) -> Problem | UploadRead | None:
    """Stream (part of) the file's bytes as the raw request body, starting at `Upload-Offset`

     Stream (part of) the file's bytes as the raw request body, starting at ``Upload-Offset``. The bytes
    are durable (and counted in ``received_bytes``) every 16 MiB, so a part cut off midway resumes from
    there.

    Args:
        project_id (UUID):
        upload_id (UUID):
        upload_offset (int | Unset): byte offset of this part (resume) Default: 0.
        body (File | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | UploadRead
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            upload_id=upload_id,
            client=client,
            body=body,
            upload_offset=upload_offset,
        )
    ).parsed
