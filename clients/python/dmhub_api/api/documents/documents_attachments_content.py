from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    attachment_id: UUID,
    *,
    inline: bool | Unset = False,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["inline"] = inline

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/attachments/{attachment_id}/content".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
            attachment_id=quote(str(attachment_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Any | Problem | None:
    if response.status_code == 200:
        response_200 = cast(Any, None)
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
) -> Response[Any | Problem]:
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
    attachment_id: UUID,
    *,
    client: AuthenticatedClient,
    inline: bool | Unset = False,
) -> Response[Any | Problem]:
    """The attached file, byte for byte, with its sniffed media type

     The attached file, byte for byte, with its sniffed media type.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        attachment_id (UUID):
        inline (bool | Unset): show in the browser instead of downloading Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        attachment_id=attachment_id,
        inline=inline,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    attachment_id: UUID,
    *,
    client: AuthenticatedClient,
    inline: bool | Unset = False,
) -> Any | Problem | None:
    """The attached file, byte for byte, with its sniffed media type

     The attached file, byte for byte, with its sniffed media type.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        attachment_id (UUID):
        inline (bool | Unset): show in the browser instead of downloading Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem
    """

    return sync_detailed(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        attachment_id=attachment_id,
        client=client,
        inline=inline,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    attachment_id: UUID,
    *,
    client: AuthenticatedClient,
    inline: bool | Unset = False,
) -> Response[Any | Problem]:
    """The attached file, byte for byte, with its sniffed media type

     The attached file, byte for byte, with its sniffed media type.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        attachment_id (UUID):
        inline (bool | Unset): show in the browser instead of downloading Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Any | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        attachment_id=attachment_id,
        inline=inline,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    attachment_id: UUID,
    *,
    client: AuthenticatedClient,
    inline: bool | Unset = False,
) -> Any | Problem | None:
    """The attached file, byte for byte, with its sniffed media type

     The attached file, byte for byte, with its sniffed media type.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        attachment_id (UUID):
        inline (bool | Unset): show in the browser instead of downloading Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Any | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            model_id=model_id,
            version_id=version_id,
            attachment_id=attachment_id,
            client=client,
            inline=inline,
        )
    ).parsed
