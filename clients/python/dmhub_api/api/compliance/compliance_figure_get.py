from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.compliance_figure_get_response_compliance_figure_get import (
    ComplianceFigureGetResponseComplianceFigureGet,
)
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    compliance_id: UUID,
    *,
    line: None | str | Unset = UNSET,
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_line: None | str | Unset
    if isinstance(line, Unset):
        json_line = UNSET
    else:
        json_line = line
    params["line"] = json_line

    params["max_points"] = max_points

    json_f_min_hz: float | None | Unset
    if isinstance(f_min_hz, Unset):
        json_f_min_hz = UNSET
    else:
        json_f_min_hz = f_min_hz
    params["f_min_hz"] = json_f_min_hz

    json_f_max_hz: float | None | Unset
    if isinstance(f_max_hz, Unset):
        json_f_max_hz = UNSET
    else:
        json_f_max_hz = f_max_hz
    params["f_max_hz"] = json_f_max_hz

    json_lang: None | str | Unset
    if isinstance(lang, Unset):
        json_lang = UNSET
    else:
        json_lang = lang
    params["lang"] = json_lang

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/compliance/{compliance_id}/figure".format(
            project_id=quote(str(project_id), safe=""),
            compliance_id=quote(str(compliance_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ComplianceFigureGetResponseComplianceFigureGet | Problem | None:
    if response.status_code == 200:
        response_200 = ComplianceFigureGetResponseComplianceFigureGet.from_dict(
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
) -> Response[ComplianceFigureGetResponseComplianceFigureGet | Problem]:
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
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> Response[ComplianceFigureGetResponseComplianceFigureGet | Problem]:
    """The compliance figure of one envelope line

     The compliance figure of one envelope line (plotly ``{"data", "layout"}``): per axis the measured
    value against the requirement, exceeding ranges red, not-assessable bins grey, a PASS / FAIL badge
    and
    the worst margin; the other lines of the requirement dotted.

    Args:
        project_id (UUID):
        compliance_id (UUID):
        line (None | str | Unset): the envelope line judged (default the first)
        max_points (int | Unset):  Default: 2000.
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ComplianceFigureGetResponseComplianceFigureGet | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        compliance_id=compliance_id,
        line=line,
        max_points=max_points,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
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
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> ComplianceFigureGetResponseComplianceFigureGet | Problem | None:
    """The compliance figure of one envelope line

     The compliance figure of one envelope line (plotly ``{"data", "layout"}``): per axis the measured
    value against the requirement, exceeding ranges red, not-assessable bins grey, a PASS / FAIL badge
    and
    the worst margin; the other lines of the requirement dotted.

    Args:
        project_id (UUID):
        compliance_id (UUID):
        line (None | str | Unset): the envelope line judged (default the first)
        max_points (int | Unset):  Default: 2000.
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ComplianceFigureGetResponseComplianceFigureGet | Problem
    """

    return sync_detailed(
        project_id=project_id,
        compliance_id=compliance_id,
        client=client,
        line=line,
        max_points=max_points,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        lang=lang,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    compliance_id: UUID,
    *,
    client: AuthenticatedClient,
    line: None | str | Unset = UNSET,
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> Response[ComplianceFigureGetResponseComplianceFigureGet | Problem]:
    """The compliance figure of one envelope line

     The compliance figure of one envelope line (plotly ``{"data", "layout"}``): per axis the measured
    value against the requirement, exceeding ranges red, not-assessable bins grey, a PASS / FAIL badge
    and
    the worst margin; the other lines of the requirement dotted.

    Args:
        project_id (UUID):
        compliance_id (UUID):
        line (None | str | Unset): the envelope line judged (default the first)
        max_points (int | Unset):  Default: 2000.
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ComplianceFigureGetResponseComplianceFigureGet | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        compliance_id=compliance_id,
        line=line,
        max_points=max_points,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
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
    max_points: int | Unset = 2000,
    f_min_hz: float | None | Unset = UNSET,
    f_max_hz: float | None | Unset = UNSET,
    lang: None | str | Unset = UNSET,
) -> ComplianceFigureGetResponseComplianceFigureGet | Problem | None:
    """The compliance figure of one envelope line

     The compliance figure of one envelope line (plotly ``{"data", "layout"}``): per axis the measured
    value against the requirement, exceeding ranges red, not-assessable bins grey, a PASS / FAIL badge
    and
    the worst margin; the other lines of the requirement dotted.

    Args:
        project_id (UUID):
        compliance_id (UUID):
        line (None | str | Unset): the envelope line judged (default the first)
        max_points (int | Unset):  Default: 2000.
        f_min_hz (float | None | Unset):
        f_max_hz (float | None | Unset):
        lang (None | str | Unset): the language of the text drawn (en or ja); default the first of
            Accept-Language the server has, else en

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ComplianceFigureGetResponseComplianceFigureGet | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            compliance_id=compliance_id,
            client=client,
            line=line,
            max_points=max_points,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            lang=lang,
        )
    ).parsed
