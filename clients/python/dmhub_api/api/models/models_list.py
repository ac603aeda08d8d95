import datetime
from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.model_page import ModelPage
from ...models.models_list_requirement_item_type_0 import ModelsListRequirementItemType0
from ...models.models_list_state_type_0 import ModelsListStateType0
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    *,
    equipment_id: None | Unset | UUID = UNSET,
    requirement_item: ModelsListRequirementItemType0 | None | Unset = UNSET,
    state: ModelsListStateType0 | None | Unset = UNSET,
    updated_since: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_equipment_id: None | str | Unset
    if isinstance(equipment_id, Unset):
        json_equipment_id = UNSET
    elif isinstance(equipment_id, UUID):
        json_equipment_id = str(equipment_id)
    else:
        json_equipment_id = equipment_id
    params["equipment_id"] = json_equipment_id

    json_requirement_item: None | str | Unset
    if isinstance(requirement_item, Unset):
        json_requirement_item = UNSET
    elif isinstance(requirement_item, ModelsListRequirementItemType0):
        json_requirement_item = requirement_item.value
    else:
        json_requirement_item = requirement_item
    params["requirement_item"] = json_requirement_item

    json_state: None | str | Unset
    if isinstance(state, Unset):
        json_state = UNSET
    elif isinstance(state, ModelsListStateType0):
        json_state = state.value
    else:
        json_state = state
    params["state"] = json_state

    json_updated_since: None | str | Unset
    if isinstance(updated_since, Unset):
        json_updated_since = UNSET
    elif isinstance(updated_since, datetime.datetime):
        json_updated_since = updated_since.isoformat()
    else:
        json_updated_since = updated_since
    params["updated_since"] = json_updated_since

    params["limit"] = limit

    params["offset"] = offset

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/models".format(
            project_id=quote(str(project_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ModelPage | Problem | None:
    if response.status_code == 200:
        response_200 = ModelPage.from_dict(response.json())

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
) -> Response[ModelPage | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_id: None | Unset | UUID = UNSET,
    requirement_item: ModelsListRequirementItemType0 | None | Unset = UNSET,
    state: ModelsListStateType0 | None | Unset = UNSET,
    updated_since: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> Response[ModelPage | Problem]:
    """The project's disturbance models, oldest first, filtered

     The project's disturbance models, oldest first, filtered (a supplier sees only its organisation's):
    ``?state=approved`` the models a pipeline may fetch, ``&updated_since=…`` those changed since its
    last
    run.

    Args:
        project_id (UUID):
        equipment_id (None | Unset | UUID): only this equipment's models
        requirement_item (ModelsListRequirementItemType0 | None | Unset): only models of this
            requirement item (a model's ``item``)
        state (ModelsListStateType0 | None | Unset): only models with a version in this state
            (approved: what pipelines fetch)
        updated_since (datetime.datetime | None | Unset): only models changed at or after this
            time (ISO 8601 with an offset): the model, a new version, or a version's state
        limit (int | Unset):  Default: 100.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ModelPage | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        equipment_id=equipment_id,
        requirement_item=requirement_item,
        state=state,
        updated_since=updated_since,
        limit=limit,
        offset=offset,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_id: None | Unset | UUID = UNSET,
    requirement_item: ModelsListRequirementItemType0 | None | Unset = UNSET,
    state: ModelsListStateType0 | None | Unset = UNSET,
    updated_since: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> ModelPage | Problem | None:
    """The project's disturbance models, oldest first, filtered

     The project's disturbance models, oldest first, filtered (a supplier sees only its organisation's):
    ``?state=approved`` the models a pipeline may fetch, ``&updated_since=…`` those changed since its
    last
    run.

    Args:
        project_id (UUID):
        equipment_id (None | Unset | UUID): only this equipment's models
        requirement_item (ModelsListRequirementItemType0 | None | Unset): only models of this
            requirement item (a model's ``item``)
        state (ModelsListStateType0 | None | Unset): only models with a version in this state
            (approved: what pipelines fetch)
        updated_since (datetime.datetime | None | Unset): only models changed at or after this
            time (ISO 8601 with an offset): the model, a new version, or a version's state
        limit (int | Unset):  Default: 100.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ModelPage | Problem
    """

    return sync_detailed(
        project_id=project_id,
        client=client,
        equipment_id=equipment_id,
        requirement_item=requirement_item,
        state=state,
        updated_since=updated_since,
        limit=limit,
        offset=offset,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_id: None | Unset | UUID = UNSET,
    requirement_item: ModelsListRequirementItemType0 | None | Unset = UNSET,
    state: ModelsListStateType0 | None | Unset = UNSET,
    updated_since: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> Response[ModelPage | Problem]:
    """The project's disturbance models, oldest first, filtered

     The project's disturbance models, oldest first, filtered (a supplier sees only its organisation's):
    ``?state=approved`` the models a pipeline may fetch, ``&updated_since=…`` those changed since its
    last
    run.

    Args:
        project_id (UUID):
        equipment_id (None | Unset | UUID): only this equipment's models
        requirement_item (ModelsListRequirementItemType0 | None | Unset): only models of this
            requirement item (a model's ``item``)
        state (ModelsListStateType0 | None | Unset): only models with a version in this state
            (approved: what pipelines fetch)
        updated_since (datetime.datetime | None | Unset): only models changed at or after this
            time (ISO 8601 with an offset): the model, a new version, or a version's state
        limit (int | Unset):  Default: 100.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ModelPage | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        equipment_id=equipment_id,
        requirement_item=requirement_item,
        state=state,
        updated_since=updated_since,
        limit=limit,
        offset=offset,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_id: None | Unset | UUID = UNSET,
    requirement_item: ModelsListRequirementItemType0 | None | Unset = UNSET,
    state: ModelsListStateType0 | None | Unset = UNSET,
    updated_since: datetime.datetime | None | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> ModelPage | Problem | None:
    """The project's disturbance models, oldest first, filtered

     The project's disturbance models, oldest first, filtered (a supplier sees only its organisation's):
    ``?state=approved`` the models a pipeline may fetch, ``&updated_since=…`` those changed since its
    last
    run.

    Args:
        project_id (UUID):
        equipment_id (None | Unset | UUID): only this equipment's models
        requirement_item (ModelsListRequirementItemType0 | None | Unset): only models of this
            requirement item (a model's ``item``)
        state (ModelsListStateType0 | None | Unset): only models with a version in this state
            (approved: what pipelines fetch)
        updated_since (datetime.datetime | None | Unset): only models changed at or after this
            time (ISO 8601 with an offset): the model, a new version, or a version's state
        limit (int | Unset):  Default: 100.
        offset (int | Unset):  Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ModelPage | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            equipment_id=equipment_id,
            requirement_item=requirement_item,
            state=state,
            updated_since=updated_since,
            limit=limit,
            offset=offset,
        )
    ).parsed
