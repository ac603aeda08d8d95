import datetime
from http import HTTPStatus
from typing import Any
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.audit_page import AuditPage
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    actor_id: None | Unset | UUID = UNSET,
    action: None | str | Unset = UNSET,
    object_type: None | str | Unset = UNSET,
    object_id: None | str | Unset = UNSET,
    model_id: None | Unset | UUID = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    project_id: None | Unset | UUID = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_actor_id: None | str | Unset
    if isinstance(actor_id, Unset):
        json_actor_id = UNSET
    elif isinstance(actor_id, UUID):
        json_actor_id = str(actor_id)
    else:
        json_actor_id = actor_id
    params["actor_id"] = json_actor_id

    json_action: None | str | Unset
    if isinstance(action, Unset):
        json_action = UNSET
    else:
        json_action = action
    params["action"] = json_action

    json_object_type: None | str | Unset
    if isinstance(object_type, Unset):
        json_object_type = UNSET
    else:
        json_object_type = object_type
    params["object_type"] = json_object_type

    json_object_id: None | str | Unset
    if isinstance(object_id, Unset):
        json_object_id = UNSET
    else:
        json_object_id = object_id
    params["object_id"] = json_object_id

    json_model_id: None | str | Unset
    if isinstance(model_id, Unset):
        json_model_id = UNSET
    elif isinstance(model_id, UUID):
        json_model_id = str(model_id)
    else:
        json_model_id = model_id
    params["model_id"] = json_model_id

    json_since: None | str | Unset
    if isinstance(since, Unset):
        json_since = UNSET
    elif isinstance(since, datetime.datetime):
        json_since = since.isoformat()
    else:
        json_since = since
    params["since"] = json_since

    json_until: None | str | Unset
    if isinstance(until, Unset):
        json_until = UNSET
    elif isinstance(until, datetime.datetime):
        json_until = until.isoformat()
    else:
        json_until = until
    params["until"] = json_until

    params["limit"] = limit

    params["offset"] = offset

    json_project_id: None | str | Unset
    if isinstance(project_id, Unset):
        json_project_id = UNSET
    elif isinstance(project_id, UUID):
        json_project_id = str(project_id)
    else:
        json_project_id = project_id
    params["project_id"] = json_project_id

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/audit",
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> AuditPage | Problem | None:
    if response.status_code == 200:
        response_200 = AuditPage.from_dict(response.json())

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
) -> Response[AuditPage | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    actor_id: None | Unset | UUID = UNSET,
    action: None | str | Unset = UNSET,
    object_type: None | str | Unset = UNSET,
    object_id: None | str | Unset = UNSET,
    model_id: None | Unset | UUID = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    project_id: None | Unset | UUID = UNSET,
) -> Response[AuditPage | Problem]:
    """Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins

     Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins.

    Args:
        actor_id (None | Unset | UUID): the acting user
        action (None | str | Unset): exact, or a prefix such as token.*
        object_type (None | str | Unset):
        object_id (None | str | Unset):
        model_id (None | Unset | UUID): a disturbance model's whole history: events about the
            model itself or naming it in details.model_id (its versions, transitions, comments,
            documents, attachments)
        since (datetime.datetime | None | Unset): inclusive
        until (datetime.datetime | None | Unset): exclusive
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.
        project_id (None | Unset | UUID): only this project's events

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AuditPage | Problem]
    """

    kwargs = _get_kwargs(
        actor_id=actor_id,
        action=action,
        object_type=object_type,
        object_id=object_id,
        model_id=model_id,
        since=since,
        until=until,
        limit=limit,
        offset=offset,
        project_id=project_id,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
    actor_id: None | Unset | UUID = UNSET,
    action: None | str | Unset = UNSET,
    object_type: None | str | Unset = UNSET,
    object_id: None | str | Unset = UNSET,
    model_id: None | Unset | UUID = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    project_id: None | Unset | UUID = UNSET,
) -> AuditPage | Problem | None:
    """Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins

     Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins.

    Args:
        actor_id (None | Unset | UUID): the acting user
        action (None | str | Unset): exact, or a prefix such as token.*
        object_type (None | str | Unset):
        object_id (None | str | Unset):
        model_id (None | Unset | UUID): a disturbance model's whole history: events about the
            model itself or naming it in details.model_id (its versions, transitions, comments,
            documents, attachments)
        since (datetime.datetime | None | Unset): inclusive
        until (datetime.datetime | None | Unset): exclusive
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.
        project_id (None | Unset | UUID): only this project's events

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AuditPage | Problem
    """

    return sync_detailed(
        client=client,
        actor_id=actor_id,
        action=action,
        object_type=object_type,
        object_id=object_id,
        model_id=model_id,
        since=since,
        until=until,
        limit=limit,
        offset=offset,
        project_id=project_id,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    actor_id: None | Unset | UUID = UNSET,
    action: None | str | Unset = UNSET,
    object_type: None | str | Unset = UNSET,
    object_id: None | str | Unset = UNSET,
    model_id: None | Unset | UUID = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    project_id: None | Unset | UUID = UNSET,
) -> Response[AuditPage | Problem]:
    """Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins

     Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins.

    Args:
        actor_id (None | Unset | UUID): the acting user
        action (None | str | Unset): exact, or a prefix such as token.*
        object_type (None | str | Unset):
        object_id (None | str | Unset):
        model_id (None | Unset | UUID): a disturbance model's whole history: events about the
            model itself or naming it in details.model_id (its versions, transitions, comments,
            documents, attachments)
        since (datetime.datetime | None | Unset): inclusive
        until (datetime.datetime | None | Unset): exclusive
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.
        project_id (None | Unset | UUID): only this project's events

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AuditPage | Problem]
    """

    kwargs = _get_kwargs(
        actor_id=actor_id,
        action=action,
        object_type=object_type,
        object_id=object_id,
        model_id=model_id,
        since=since,
        until=until,
        limit=limit,
        offset=offset,
        project_id=project_id,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    actor_id: None | Unset | UUID = UNSET,
    action: None | str | Unset = UNSET,
    object_type: None | str | Unset = UNSET,
    object_id: None | str | Unset = UNSET,
    model_id: None | Unset | UUID = UNSET,
    since: datetime.datetime | None | Unset = UNSET,
    until: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 50,
    offset: int | Unset = 0,
    project_id: None | Unset | UUID = UNSET,
) -> AuditPage | Problem | None:
    """Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins

     Every audit event, including those outside projects (sign-ins, tokens, accounts); site admins.

    Args:
        actor_id (None | Unset | UUID): the acting user
        action (None | str | Unset): exact, or a prefix such as token.*
        object_type (None | str | Unset):
        object_id (None | str | Unset):
        model_id (None | Unset | UUID): a disturbance model's whole history: events about the
            model itself or naming it in details.model_id (its versions, transitions, comments,
            documents, attachments)
        since (datetime.datetime | None | Unset): inclusive
        until (datetime.datetime | None | Unset): exclusive
        limit (int | Unset):  Default: 50.
        offset (int | Unset):  Default: 0.
        project_id (None | Unset | UUID): only this project's events

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AuditPage | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            actor_id=actor_id,
            action=action,
            object_type=object_type,
            object_id=object_id,
            model_id=model_id,
            since=since,
            until=until,
            limit=limit,
            offset=offset,
            project_id=project_id,
        )
    ).parsed
