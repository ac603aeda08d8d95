from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.budget_analyse_job_create import BudgetAnalyseJobCreate
from ...models.compliance_job_create import ComplianceJobCreate
from ...models.dynamics_evaluate_job_create import DynamicsEvaluateJobCreate
from ...models.gyro_validity_job_create import GyroValidityJobCreate
from ...models.job_read import JobRead
from ...models.lines_job_create import LinesJobCreate
from ...models.problem import Problem
from ...models.spectrogram_job_create import SpectrogramJobCreate
from ...models.spectrum_job_create import SpectrumJobCreate
from ...models.statistics_job_create import StatisticsJobCreate
from ...models.transfer_job_create import TransferJobCreate
from ...models.waterfall_job_create import WaterfallJobCreate
from ...models.wheel_fit_job_create import WheelFitJobCreate
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    *,
    body: BudgetAnalyseJobCreate
    | ComplianceJobCreate
    | DynamicsEvaluateJobCreate
    | GyroValidityJobCreate
    | LinesJobCreate
    | SpectrogramJobCreate
    | SpectrumJobCreate
    | StatisticsJobCreate
    | TransferJobCreate
    | WaterfallJobCreate
    | WheelFitJobCreate,
    idempotency_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/v1/projects/{project_id}/jobs".format(
            project_id=quote(str(project_id), safe=""),
        ),
    }

    if (
        isinstance(body, BudgetAnalyseJobCreate)
        or isinstance(body, ComplianceJobCreate)
        or isinstance(body, DynamicsEvaluateJobCreate)
        or isinstance(body, GyroValidityJobCreate)
        or isinstance(body, LinesJobCreate)
        or isinstance(body, SpectrogramJobCreate)
        or isinstance(body, SpectrumJobCreate)
        or isinstance(body, StatisticsJobCreate)
        or isinstance(body, TransferJobCreate)
        or isinstance(body, WaterfallJobCreate)
    ):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> JobRead | Problem | None:
    if response.status_code == 200:
        response_200 = JobRead.from_dict(response.json())

        return response_200

    if response.status_code == 202:
        response_202 = JobRead.from_dict(response.json())

        return response_202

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
) -> Response[JobRead | Problem]:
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
    body: BudgetAnalyseJobCreate
    | ComplianceJobCreate
    | DynamicsEvaluateJobCreate
    | GyroValidityJobCreate
    | LinesJobCreate
    | SpectrogramJobCreate
    | SpectrumJobCreate
    | StatisticsJobCreate
    | TransferJobCreate
    | WaterfallJobCreate
    | WheelFitJobCreate,
    idempotency_key: None | str | Unset = UNSET,
) -> Response[JobRead | Problem]:
    """Start a job: 202 with the queued job (poll it, or follow `…/events`)

     Start a job: 202 with the queued job (poll it, or follow ``…/events``). The parameters and inputs
    are checked first; nothing is created for a request that cannot run.

    Args:
        project_id (UUID):
        idempotency_key (None | str | Unset): retrying a request with the same key returns the job
            it started instead of a new one
        body (BudgetAnalyseJobCreate | ComplianceJobCreate | DynamicsEvaluateJobCreate |
            GyroValidityJobCreate | LinesJobCreate | SpectrogramJobCreate | SpectrumJobCreate |
            StatisticsJobCreate | TransferJobCreate | WaterfallJobCreate | WheelFitJobCreate): Start a
            job. ``params`` are checked against the kind's parameter model before anything is
                created: a bad one answers 422 naming the field (``["body", "params", "overlap"]``).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        body=body,
        idempotency_key=idempotency_key,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: BudgetAnalyseJobCreate
    | ComplianceJobCreate
    | DynamicsEvaluateJobCreate
    | GyroValidityJobCreate
    | LinesJobCreate
    | SpectrogramJobCreate
    | SpectrumJobCreate
    | StatisticsJobCreate
    | TransferJobCreate
    | WaterfallJobCreate
    | WheelFitJobCreate,
    idempotency_key: None | str | Unset = UNSET,
) -> JobRead | Problem | None:
    """Start a job: 202 with the queued job (poll it, or follow `…/events`)

     Start a job: 202 with the queued job (poll it, or follow ``…/events``). The parameters and inputs
    are checked first; nothing is created for a request that cannot run.

    Args:
        project_id (UUID):
        idempotency_key (None | str | Unset): retrying a request with the same key returns the job
            it started instead of a new one
        body (BudgetAnalyseJobCreate | ComplianceJobCreate | DynamicsEvaluateJobCreate |
            GyroValidityJobCreate | LinesJobCreate | SpectrogramJobCreate | SpectrumJobCreate |
            StatisticsJobCreate | TransferJobCreate | WaterfallJobCreate | WheelFitJobCreate): Start a
            job. ``params`` are checked against the kind's parameter model before anything is
                created: a bad one answers 422 naming the field (``["body", "params", "overlap"]``).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobRead | Problem
    """

    return sync_detailed(
        project_id=project_id,
        client=client,
        body=body,
        idempotency_key=idempotency_key,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: BudgetAnalyseJobCreate
    | ComplianceJobCreate
    | DynamicsEvaluateJobCreate
    | GyroValidityJobCreate
    | LinesJobCreate
    | SpectrogramJobCreate
    | SpectrumJobCreate
    | StatisticsJobCreate
    | TransferJobCreate
    | WaterfallJobCreate
    | WheelFitJobCreate,
    idempotency_key: None | str | Unset = UNSET,
) -> Response[JobRead | Problem]:
    """Start a job: 202 with the queued job (poll it, or follow `…/events`)

     Start a job: 202 with the queued job (poll it, or follow ``…/events``). The parameters and inputs
    are checked first; nothing is created for a request that cannot run.

    Args:
        project_id (UUID):
        idempotency_key (None | str | Unset): retrying a request with the same key returns the job
            it started instead of a new one
        body (BudgetAnalyseJobCreate | ComplianceJobCreate | DynamicsEvaluateJobCreate |
            GyroValidityJobCreate | LinesJobCreate | SpectrogramJobCreate | SpectrumJobCreate |
            StatisticsJobCreate | TransferJobCreate | WaterfallJobCreate | WheelFitJobCreate): Start a
            job. ``params`` are checked against the kind's parameter model before anything is
                created: a bad one answers 422 naming the field (``["body", "params", "overlap"]``).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobRead | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        body=body,
        idempotency_key=idempotency_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    *,
    client: AuthenticatedClient,
    body: BudgetAnalyseJobCreate
    | ComplianceJobCreate
    | DynamicsEvaluateJobCreate
    | GyroValidityJobCreate
    | LinesJobCreate
    | SpectrogramJobCreate
    | SpectrumJobCreate
    | StatisticsJobCreate
    | TransferJobCreate
    | WaterfallJobCreate
    | WheelFitJobCreate,
    idempotency_key: None | str | Unset = UNSET,
) -> JobRead | Problem | None:
    """Start a job: 202 with the queued job (poll it, or follow `…/events`)

     Start a job: 202 with the queued job (poll it, or follow ``…/events``). The parameters and inputs
    are checked first; nothing is created for a request that cannot run.

    Args:
        project_id (UUID):
        idempotency_key (None | str | Unset): retrying a request with the same key returns the job
            it started instead of a new one
        body (BudgetAnalyseJobCreate | ComplianceJobCreate | DynamicsEvaluateJobCreate |
            GyroValidityJobCreate | LinesJobCreate | SpectrogramJobCreate | SpectrumJobCreate |
            StatisticsJobCreate | TransferJobCreate | WaterfallJobCreate | WheelFitJobCreate): Start a
            job. ``params`` are checked against the kind's parameter model before anything is
                created: a bad one answers 422 naming the field (``["body", "params", "overlap"]``).

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobRead | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            client=client,
            body=body,
            idempotency_key=idempotency_key,
        )
    ).parsed
