from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.compliance_speed_figure_response_compliance_speed_figure import (
    ComplianceSpeedFigureResponseComplianceSpeedFigure,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    compliance_id: UUID,
    *,
    line: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_line: None | str | Unset
    if isinstance(line, Unset):
        json_line = UNSET
    else:
        json_line = line
    params["line"] = json_line

    json_lang: None | str | Unset
    if isinstance(lang, Unset):
        json_lang = UNSET
    else:
        json_lang = lang
    params["lang"] = json_lang

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/compliance/{compliance_id}/speed-figure".format(
            project_id=quote(str(project_id), safe=""),
            compliance_id=quote(str(compliance_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem | None:
    if response.status_code == 200:
        response_200 = ComplianceSpeedFigureResponseComplianceSpeedFigure.from_dict(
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
) -> Response[ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    line: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> Response[ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem]:
    """Margin against speed of one envelope line

     Margin against speed of one envelope line (plotly ``{"data", "layout"}``): the smallest margin over
    the axes at each speed of the grid, each axis dotted, the line / breakpoint crossings marked, the
    worst
    case (speed, margin, frequency, axis) marked and written. A result judged at one speed has no sweep:
    the figure is empty and says so (``layout.meta.has_sweep`` false).

    Args:
        project_id (UUID):
        compliance_id (UUID):
        line (None | str | Unset): the envelope line (default the first)
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        compliance_id=compliance_id,
        line=line,
        lang=lang,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    line: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem | None:
    """Margin against speed of one envelope line

     Margin against speed of one envelope line (plotly ``{"data", "layout"}``): the smallest margin over
    the axes at each speed of the grid, each axis dotted, the line / breakpoint crossings marked, the
    worst
    case (speed, margin, frequency, axis) marked and written. A result judged at one speed has no sweep:
    the figure is empty and says so (``layout.meta.has_sweep`` false).

    Args:
        project_id (UUID):
        compliance_id (UUID):
        line (None | str | Unset): the envelope line (default the first)
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem
    """

    return sync_detailed(
        project_id=project_id,
        compliance_id=compliance_id,
        client=client,
        line=line,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    line: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> Response[ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem]:
    """Margin against speed of one envelope line

     Margin against speed of one envelope line (plotly ``{"data", "layout"}``): the smallest margin over
    the axes at each speed of the grid, each axis dotted, the line / breakpoint crossings marked, the
    worst
    case (speed, margin, frequency, axis) marked and written. A result judged at one speed has no sweep:
    the figure is empty and says so (``layout.meta.has_sweep`` false).

    Args:
        project_id (UUID):
        compliance_id (UUID):
        line (None | str | Unset): the envelope line (default the first)
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        compliance_id=compliance_id,
        line=line,
        lang=lang,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    line: None | str | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem | None:
    """Margin against speed of one envelope line

     Margin against speed of one envelope line (plotly ``{"data", "layout"}``): the smallest margin over
    the axes at each speed of the grid, each axis dotted, the line / breakpoint crossings marked, the
    worst
    case (speed, margin, frequency, axis) marked and written. A result judged at one speed has no sweep:
    the figure is empty and says so (``layout.meta.has_sweep`` false).

    Args:
        project_id (UUID):
        compliance_id (UUID):
        line (None | str | Unset): the envelope line (default the first)
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ComplianceSpeedFigureResponseComplianceSpeedFigure | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            compliance_id=compliance_id,
            client=client,
            line=line,
            lang=lang,
        )
    ).parsed
