from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.documents_render_format import DocumentsRenderFormat
from ...models.problem import Problem
from ...models.rendered_document import RenderedDocument
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    format_: DocumentsRenderFormat | Unset = DocumentsRenderFormat.JSON,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_

    json_lang: None | str | Unset
    if isinstance(lang, Unset):
        json_lang = UNSET
    else:
        json_lang = lang
    params["lang"] = json_lang

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/document/render".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | RenderedDocument | None:
    if response.status_code == 200:
        response_200 = RenderedDocument.from_dict(response.json())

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

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[Problem | RenderedDocument]:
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
    format_: DocumentsRenderFormat | Unset = DocumentsRenderFormat.JSON,
    lang: None | str | Unset = UNSET,
) -> Response[Problem | RenderedDocument]:
    """The document rendered with its directives expanded: the parameter

     The document rendered with its directives expanded: the parameter, condition, field, provenance and
    compliance tables and the version's figures. PDF: A4 via WeasyPrint with vector (SVG) figures; takes
    a few seconds (Chromium renders the figures).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        format_ (DocumentsRenderFormat | Unset): json (fragment + figures, for the UI), html
            (standalone page) or pdf Default: DocumentsRenderFormat.JSON.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RenderedDocument]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        format_=format_,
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
    format_: DocumentsRenderFormat | Unset = DocumentsRenderFormat.JSON,
    lang: None | str | Unset = UNSET,
) -> Problem | RenderedDocument | None:
    """The document rendered with its directives expanded: the parameter

     The document rendered with its directives expanded: the parameter, condition, field, provenance and
    compliance tables and the version's figures. PDF: A4 via WeasyPrint with vector (SVG) figures; takes
    a few seconds (Chromium renders the figures).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        format_ (DocumentsRenderFormat | Unset): json (fragment + figures, for the UI), html
            (standalone page) or pdf Default: DocumentsRenderFormat.JSON.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RenderedDocument
    """

    return sync_detailed(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        client=client,
        format_=format_,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: DocumentsRenderFormat | Unset = DocumentsRenderFormat.JSON,
    lang: None | str | Unset = UNSET,
) -> Response[Problem | RenderedDocument]:
    """The document rendered with its directives expanded: the parameter

     The document rendered with its directives expanded: the parameter, condition, field, provenance and
    compliance tables and the version's figures. PDF: A4 via WeasyPrint with vector (SVG) figures; takes
    a few seconds (Chromium renders the figures).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        format_ (DocumentsRenderFormat | Unset): json (fragment + figures, for the UI), html
            (standalone page) or pdf Default: DocumentsRenderFormat.JSON.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | RenderedDocument]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        format_=format_,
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
    format_: DocumentsRenderFormat | Unset = DocumentsRenderFormat.JSON,
    lang: None | str | Unset = UNSET,
) -> Problem | RenderedDocument | None:
    """The document rendered with its directives expanded: the parameter

     The document rendered with its directives expanded: the parameter, condition, field, provenance and
    compliance tables and the version's figures. PDF: A4 via WeasyPrint with vector (SVG) figures; takes
    a few seconds (Chromium renders the figures).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        format_ (DocumentsRenderFormat | Unset): json (fragment + figures, for the UI), html
            (standalone page) or pdf Default: DocumentsRenderFormat.JSON.
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | RenderedDocument
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            model_id=model_id,
            version_id=version_id,
            client=client,
            format_=format_,
            lang=lang,
        )
    ).parsed
