from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.attachment_read import AttachmentRead
from ...models.documents_attachments_create_body import DocumentsAttachmentsCreateBody
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    body: DocumentsAttachmentsCreateBody,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/attachments".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
    }

    _kwargs["files"] = body.to_multipart()

    headers["Content-Type"] = "multipart/form-data; boundary=+++"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> AttachmentRead | Problem | None:
    if response.status_code == 201:
        response_201 = AttachmentRead.from_dict(response.json())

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

    if response.status_code == 415:
        response_415 = Problem.from_dict(response.json())

        return response_415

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
) -> Response[AttachmentRead | Problem]:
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
    body: DocumentsAttachmentsCreateBody,
) -> Response[AttachmentRead | Problem]:
    """Attach a file

     Attach a file (multipart: ``file``, ``kind`` certificate | report | drawing | other,
    ``description``) to a draft version's document. The type comes from the content: PDF, PNG, JPEG,
    plain text or CSV (415 otherwise, or when the name says another type); at most
    ``DMHUB_ATTACHMENT_MAX_BYTES`` (413).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        body (DocumentsAttachmentsCreateBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AttachmentRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        body=body,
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
    body: DocumentsAttachmentsCreateBody,
) -> AttachmentRead | Problem | None:
    """Attach a file

     Attach a file (multipart: ``file``, ``kind`` certificate | report | drawing | other,
    ``description``) to a draft version's document. The type comes from the content: PDF, PNG, JPEG,
    plain text or CSV (415 otherwise, or when the name says another type); at most
    ``DMHUB_ATTACHMENT_MAX_BYTES`` (413).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        body (DocumentsAttachmentsCreateBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AttachmentRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    body: DocumentsAttachmentsCreateBody,
) -> Response[AttachmentRead | Problem]:
    """Attach a file

     Attach a file (multipart: ``file``, ``kind`` certificate | report | drawing | other,
    ``description``) to a draft version's document. The type comes from the content: PDF, PNG, JPEG,
    plain text or CSV (415 otherwise, or when the name says another type); at most
    ``DMHUB_ATTACHMENT_MAX_BYTES`` (413).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        body (DocumentsAttachmentsCreateBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AttachmentRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    body: DocumentsAttachmentsCreateBody,
) -> AttachmentRead | Problem | None:
    """Attach a file

     Attach a file (multipart: ``file``, ``kind`` certificate | report | drawing | other,
    ``description``) to a draft version's document. The type comes from the content: PDF, PNG, JPEG,
    plain text or CSV (415 otherwise, or when the name says another type); at most
    ``DMHUB_ATTACHMENT_MAX_BYTES`` (413).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        body (DocumentsAttachmentsCreateBody):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AttachmentRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            model_id=model_id,
            version_id=version_id,
            client=client,
            body=body,
        )
    ).parsed
