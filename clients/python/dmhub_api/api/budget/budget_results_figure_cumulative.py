from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.budget_results_figure_cumulative_response_budget_results_figure_cumulative import (
    BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_lang: None | str | Unset
    if isinstance(lang, Unset):
        json_lang = UNSET
    else:
        json_lang = lang
    params["lang"] = json_lang

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/budget/results/{budget_result_id}/figures/cumulative".format(
            project_id=quote(str(project_id), safe=""),
            budget_result_id=quote(str(budget_result_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> (
    BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem | None
):
    if response.status_code == 200:
        response_200 = BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative.from_dict(
            response.json()
        )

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
) -> Response[
    BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem
]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    client: AuthenticatedClient,
    lang: None | str | Unset = UNSET,
) -> Response[
    BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem
]:
    """The cumulative RMS against frequency per output, total and per source, each requirement of the
    output as a line

     The cumulative RMS against frequency per output, total and per source, each requirement of the
    output
    as a line (plotly JSON).

    Args:
        project_id (UUID):
        budget_result_id (UUID):
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        budget_result_id=budget_result_id,
        lang=lang,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    client: AuthenticatedClient,
    lang: None | str | Unset = UNSET,
) -> (
    BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem | None
):
    """The cumulative RMS against frequency per output, total and per source, each requirement of the
    output as a line

     The cumulative RMS against frequency per output, total and per source, each requirement of the
    output
    as a line (plotly JSON).

    Args:
        project_id (UUID):
        budget_result_id (UUID):
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem
    """

    return sync_detailed(
        project_id=project_id,
        budget_result_id=budget_result_id,
        client=client,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    client: AuthenticatedClient,
    lang: None | str | Unset = UNSET,
) -> Response[
    BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem
]:
    """The cumulative RMS against frequency per output, total and per source, each requirement of the
    output as a line

     The cumulative RMS against frequency per output, total and per source, each requirement of the
    output
    as a line (plotly JSON).

    Args:
        project_id (UUID):
        budget_result_id (UUID):
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        budget_result_id=budget_result_id,
        lang=lang,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    budget_result_id: UUID,
    *,
    client: AuthenticatedClient,
    lang: None | str | Unset = UNSET,
) -> (
    BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem | None
):
    """The cumulative RMS against frequency per output, total and per source, each requirement of the
    output as a line

     The cumulative RMS against frequency per output, total and per source, each requirement of the
    output
    as a line (plotly JSON).

    Args:
        project_id (UUID):
        budget_result_id (UUID):
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        BudgetResultsFigureCumulativeResponseBudgetResultsFigureCumulative | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            budget_result_id=budget_result_id,
            client=client,
            lang=lang,
        )
    ).parsed
