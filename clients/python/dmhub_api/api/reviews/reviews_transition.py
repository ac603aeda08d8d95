from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.transition_request import TransitionRequest
from ...models.version_read import VersionRead
from ...types import Response


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    body: TransitionRequest,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/transitions".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | VersionRead | None:
    if response.status_code == 200:
        response_200 = VersionRead.from_dict(response.json())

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
) -> Response[Problem | VersionRead]:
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
    body: TransitionRequest,
) -> Response[Problem | VersionRead]:
    """Move the version on

     Move the version on (see the states in the README): suppliers ``submit`` (the description document
    must be complete: 409 listing what is missing) and ``withdraw``; reviewers ``start_review``,
    ``approve``
    (supersedes the previously approved version of the same equipment and item) and ``request_changes``.
    ``reason`` is required for approve, request_changes and withdraw. A role without the action's
    permission gets 403; an action that does not apply in the current state 409 with ``state`` and
    ``allowed_actions``. Approving a version whose latest compliance verdict is fail or not assessable
    (see ``…/approval-preflight``) needs ``acknowledge_verdict=true``: without it 409 with ``verdict``
    and ``results``.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        body (TransitionRequest): Move the version on: suppliers ``submit`` / ``withdraw``,
            reviewers ``start_review`` / ``approve`` /
            ``request_changes``. ``reason`` is the decision record, required (non-blank) for approve,
            request_changes
            and withdraw.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | VersionRead]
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
    body: TransitionRequest,
) -> Problem | VersionRead | None:
    """Move the version on

     Move the version on (see the states in the README): suppliers ``submit`` (the description document
    must be complete: 409 listing what is missing) and ``withdraw``; reviewers ``start_review``,
    ``approve``
    (supersedes the previously approved version of the same equipment and item) and ``request_changes``.
    ``reason`` is required for approve, request_changes and withdraw. A role without the action's
    permission gets 403; an action that does not apply in the current state 409 with ``state`` and
    ``allowed_actions``. Approving a version whose latest compliance verdict is fail or not assessable
    (see ``…/approval-preflight``) needs ``acknowledge_verdict=true``: without it 409 with ``verdict``
    and ``results``.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        body (TransitionRequest): Move the version on: suppliers ``submit`` / ``withdraw``,
            reviewers ``start_review`` / ``approve`` /
            ``request_changes``. ``reason`` is the decision record, required (non-blank) for approve,
            request_changes
            and withdraw.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | VersionRead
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
    body: TransitionRequest,
) -> Response[Problem | VersionRead]:
    """Move the version on

     Move the version on (see the states in the README): suppliers ``submit`` (the description document
    must be complete: 409 listing what is missing) and ``withdraw``; reviewers ``start_review``,
    ``approve``
    (supersedes the previously approved version of the same equipment and item) and ``request_changes``.
    ``reason`` is required for approve, request_changes and withdraw. A role without the action's
    permission gets 403; an action that does not apply in the current state 409 with ``state`` and
    ``allowed_actions``. Approving a version whose latest compliance verdict is fail or not assessable
    (see ``…/approval-preflight``) needs ``acknowledge_verdict=true``: without it 409 with ``verdict``
    and ``results``.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        body (TransitionRequest): Move the version on: suppliers ``submit`` / ``withdraw``,
            reviewers ``start_review`` / ``approve`` /
            ``request_changes``. ``reason`` is the decision record, required (non-blank) for approve,
            request_changes
            and withdraw.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | VersionRead]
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
    body: TransitionRequest,
) -> Problem | VersionRead | None:
    """Move the version on

     Move the version on (see the states in the README): suppliers ``submit`` (the description document
    must be complete: 409 listing what is missing) and ``withdraw``; reviewers ``start_review``,
    ``approve``
    (supersedes the previously approved version of the same equipment and item) and ``request_changes``.
    ``reason`` is required for approve, request_changes and withdraw. A role without the action's
    permission gets 403; an action that does not apply in the current state 409 with ``state`` and
    ``allowed_actions``. Approving a version whose latest compliance verdict is fail or not assessable
    (see ``…/approval-preflight``) needs ``acknowledge_verdict=true``: without it 409 with ``verdict``
    and ``results``.

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        body (TransitionRequest): Move the version on: suppliers ``submit`` / ``withdraw``,
            reviewers ``start_review`` / ``approve`` /
            ``request_changes``. ``reason`` is the decision record, required (non-blank) for approve,
            request_changes
            and withdraw.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | VersionRead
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
