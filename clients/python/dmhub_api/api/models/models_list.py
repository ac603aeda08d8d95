from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.model_read import ModelRead
from ...models.models_list_item_type_0 import ModelsListItemType0
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    *,
    equipment_id: None | Unset | UUID = UNSET,
    item: ModelsListItemType0 | None | Unset = UNSET,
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

    json_item: None | str | Unset
    if isinstance(item, Unset):
        json_item = UNSET
    elif isinstance(item, ModelsListItemType0):
        json_item = item.value
    else:
        json_item = item
    params["item"] = json_item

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
) -> Problem | list[ModelRead] | None:
    if response.status_code == 200:
        response_200 = []
        _response_200 = response.json()
        for response_200_item_data in _response_200:
            response_200_item = ModelRead.from_dict(response_200_item_data)

            response_200.append(response_200_item)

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

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[Problem | list[ModelRead]]:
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
    item: ModelsListItemType0 | None | Unset = UNSET,
) -> Response[Problem | list[ModelRead]]:
    """Models List

     The project's disturbance models (a supplier sees only its organisation's).

    Args:
        project_id (UUID):
        equipment_id (None | Unset | UUID): only this equipment's models
        item (ModelsListItemType0 | None | Unset): only models of this requirement item

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | list[ModelRead]]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        equipment_id=equipment_id,
        item=item,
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
    item: ModelsListItemType0 | None | Unset = UNSET,
) -> Problem | list[ModelRead] | None:
    """Models List

     The project's disturbance models (a supplier sees only its organisation's).

    Args:
        project_id (UUID):
        equipment_id (None | Unset | UUID): only this equipment's models
        item (ModelsListItemType0 | None | Unset): only models of this requirement item

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | list[ModelRead]
    """

    return sync_detailed(
        project_id=project_id,
        client=client,
        equipment_id=equipment_id,
        item=item,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_id: None | Unset | UUID = UNSET,
    item: ModelsListItemType0 | None | Unset = UNSET,
) -> Response[Problem | list[ModelRead]]:
    """Models List

     The project's disturbance models (a supplier sees only its organisation's).

    Args:
        project_id (UUID):
        equipment_id (None | Unset | UUID): only this equipment's models
        item (ModelsListItemType0 | None | Unset): only models of this requirement item

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | list[ModelRead]]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        equipment_id=equipment_id,
        item=item,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    equipment_id: None | Unset | UUID = UNSET,
    item: ModelsListItemType0 | None | Unset = UNSET,
) -> Problem | list[ModelRead] | None:
    """Models List

     The project's disturbance models (a supplier sees only its organisation's).

    Args:
        project_id (UUID):
        equipment_id (None | Unset | UUID): only this equipment's models
        item (ModelsListItemType0 | None | Unset): only models of this requirement item

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | list[ModelRead]
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            equipment_id=equipment_id,
            item=item,
        )
    ).parsed
