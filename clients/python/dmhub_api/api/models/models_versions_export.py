from http import HTTPStatus
from typing import Any
from urllib.parse import quote
from uuid import UUID

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.exported_document import ExportedDocument
from ...models.models_versions_export_format import ModelsVersionsExportFormat
from ...models.models_versions_export_table import ModelsVersionsExportTable
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    format_: ModelsVersionsExportFormat | Unset = ModelsVersionsExportFormat.JSON,
    axis: None | str | Unset = UNSET,
    grid_id: int | Unset = 1,
    first_id: int | Unset = 1000,
    speed_rpm: float | None | Unset = UNSET,
    table: ModelsVersionsExportTable | Unset = ModelsVersionsExportTable.REPRESENTATION,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_format_: str | Unset = UNSET
    if not isinstance(format_, Unset):
        json_format_ = format_.value

    params["format"] = json_format_

    json_axis: None | str | Unset
    if isinstance(axis, Unset):
        json_axis = UNSET
    else:
        json_axis = axis
    params["axis"] = json_axis

    params["grid_id"] = grid_id

    params["first_id"] = first_id

    json_speed_rpm: float | None | Unset
    if isinstance(speed_rpm, Unset):
        json_speed_rpm = UNSET
    else:
        json_speed_rpm = speed_rpm
    params["speed_rpm"] = json_speed_rpm

    json_table: str | Unset = UNSET
    if not isinstance(table, Unset):
        json_table = table.value

    params["table"] = json_table

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/export".format(
            project_id=quote(str(project_id), safe=""),
            model_id=quote(str(model_id), safe=""),
            version_id=quote(str(version_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ExportedDocument | Problem | None:
    if response.status_code == 200:
        response_200 = ExportedDocument.from_dict(response.json())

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
) -> Response[ExportedDocument | Problem]:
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
    format_: ModelsVersionsExportFormat | Unset = ModelsVersionsExportFormat.JSON,
    axis: None | str | Unset = UNSET,
    grid_id: int | Unset = 1,
    first_id: int | Unset = 1000,
    speed_rpm: float | None | Unset = UNSET,
    table: ModelsVersionsExportTable | Unset = ModelsVersionsExportTable.REPRESENTATION,
) -> Response[ExportedDocument | Problem]:
    """The version for system analyses: the versioned JSON document `dmhub.disturbance-model/1`

     The version for system analyses: the versioned JSON document ``dmhub.disturbance-model/1`` (re-
    imports
    exactly), CSV per axis (or the cross-spectral matrix), MATLAB .mat or HDF5 (layouts in
    :mod:`dmhub.disturbance_models.document`).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        format_ (ModelsVersionsExportFormat | Unset): json, csv (every axis, or one with axis),
            mat, h5 or bdf (NASTRAN bulk data) Default: ModelsVersionsExportFormat.JSON.
        axis (None | str | Unset): csv: one axis in the per-axis layout (without: one CSV of every
            axis)
        grid_id (int | Unset): bdf: the GRID the interface DOFs (Fx … Mz = 1 … 6) act at Default:
            1.
        first_id (int | Unset): bdf: the first id of the DLOAD/RLOAD2/DAREA/TABLED1/RANDPS sets
            Default: 1000.
        speed_rpm (float | None | Unset): bdf: the speed [rpm] to evaluate a harmonic model or
            speed spectrum at
        table (ModelsVersionsExportTable | Unset): csv: an axis's representation (default) or the
            cross-spectral matrix (long: frequency, axis_i, axis_j, re, im, unit, phase_rad,
            coherence) Default: ModelsVersionsExportTable.REPRESENTATION.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ExportedDocument | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        format_=format_,
        axis=axis,
        grid_id=grid_id,
        first_id=first_id,
        speed_rpm=speed_rpm,
        table=table,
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
    format_: ModelsVersionsExportFormat | Unset = ModelsVersionsExportFormat.JSON,
    axis: None | str | Unset = UNSET,
    grid_id: int | Unset = 1,
    first_id: int | Unset = 1000,
    speed_rpm: float | None | Unset = UNSET,
    table: ModelsVersionsExportTable | Unset = ModelsVersionsExportTable.REPRESENTATION,
) -> ExportedDocument | Problem | None:
    """The version for system analyses: the versioned JSON document `dmhub.disturbance-model/1`

     The version for system analyses: the versioned JSON document ``dmhub.disturbance-model/1`` (re-
    imports
    exactly), CSV per axis (or the cross-spectral matrix), MATLAB .mat or HDF5 (layouts in
    :mod:`dmhub.disturbance_models.document`).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        format_ (ModelsVersionsExportFormat | Unset): json, csv (every axis, or one with axis),
            mat, h5 or bdf (NASTRAN bulk data) Default: ModelsVersionsExportFormat.JSON.
        axis (None | str | Unset): csv: one axis in the per-axis layout (without: one CSV of every
            axis)
        grid_id (int | Unset): bdf: the GRID the interface DOFs (Fx … Mz = 1 … 6) act at Default:
            1.
        first_id (int | Unset): bdf: the first id of the DLOAD/RLOAD2/DAREA/TABLED1/RANDPS sets
            Default: 1000.
        speed_rpm (float | None | Unset): bdf: the speed [rpm] to evaluate a harmonic model or
            speed spectrum at
        table (ModelsVersionsExportTable | Unset): csv: an axis's representation (default) or the
            cross-spectral matrix (long: frequency, axis_i, axis_j, re, im, unit, phase_rad,
            coherence) Default: ModelsVersionsExportTable.REPRESENTATION.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ExportedDocument | Problem
    """

    return sync_detailed(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        client=client,
        format_=format_,
        axis=axis,
        grid_id=grid_id,
        first_id=first_id,
        speed_rpm=speed_rpm,
        table=table,
    ).parsed


async def asyncio_detailed(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: ModelsVersionsExportFormat | Unset = ModelsVersionsExportFormat.JSON,
    axis: None | str | Unset = UNSET,
    grid_id: int | Unset = 1,
    first_id: int | Unset = 1000,
    speed_rpm: float | None | Unset = UNSET,
    table: ModelsVersionsExportTable | Unset = ModelsVersionsExportTable.REPRESENTATION,
) -> Response[ExportedDocument | Problem]:
    """The version for system analyses: the versioned JSON document `dmhub.disturbance-model/1`

     The version for system analyses: the versioned JSON document ``dmhub.disturbance-model/1`` (re-
    imports
    exactly), CSV per axis (or the cross-spectral matrix), MATLAB .mat or HDF5 (layouts in
    :mod:`dmhub.disturbance_models.document`).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        format_ (ModelsVersionsExportFormat | Unset): json, csv (every axis, or one with axis),
            mat, h5 or bdf (NASTRAN bulk data) Default: ModelsVersionsExportFormat.JSON.
        axis (None | str | Unset): csv: one axis in the per-axis layout (without: one CSV of every
            axis)
        grid_id (int | Unset): bdf: the GRID the interface DOFs (Fx … Mz = 1 … 6) act at Default:
            1.
        first_id (int | Unset): bdf: the first id of the DLOAD/RLOAD2/DAREA/TABLED1/RANDPS sets
            Default: 1000.
        speed_rpm (float | None | Unset): bdf: the speed [rpm] to evaluate a harmonic model or
            speed spectrum at
        table (ModelsVersionsExportTable | Unset): csv: an axis's representation (default) or the
            cross-spectral matrix (long: frequency, axis_i, axis_j, re, im, unit, phase_rad,
            coherence) Default: ModelsVersionsExportTable.REPRESENTATION.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ExportedDocument | Problem]
    """

    kwargs = _get_kwargs(
        project_id=project_id,
        model_id=model_id,
        version_id=version_id,
        format_=format_,
        axis=axis,
        grid_id=grid_id,
        first_id=first_id,
        speed_rpm=speed_rpm,
        table=table,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    project_id: UUID,
    model_id: UUID,
    version_id: UUID,
    *,
    client: AuthenticatedClient,
    format_: ModelsVersionsExportFormat | Unset = ModelsVersionsExportFormat.JSON,
    axis: None | str | Unset = UNSET,
    grid_id: int | Unset = 1,
    first_id: int | Unset = 1000,
    speed_rpm: float | None | Unset = UNSET,
    table: ModelsVersionsExportTable | Unset = ModelsVersionsExportTable.REPRESENTATION,
) -> ExportedDocument | Problem | None:
    """The version for system analyses: the versioned JSON document `dmhub.disturbance-model/1`

     The version for system analyses: the versioned JSON document ``dmhub.disturbance-model/1`` (re-
    imports
    exactly), CSV per axis (or the cross-spectral matrix), MATLAB .mat or HDF5 (layouts in
    :mod:`dmhub.disturbance_models.document`).

    Args:
        project_id (UUID):
        model_id (UUID):
        version_id (UUID):
        format_ (ModelsVersionsExportFormat | Unset): json, csv (every axis, or one with axis),
            mat, h5 or bdf (NASTRAN bulk data) Default: ModelsVersionsExportFormat.JSON.
        axis (None | str | Unset): csv: one axis in the per-axis layout (without: one CSV of every
            axis)
        grid_id (int | Unset): bdf: the GRID the interface DOFs (Fx … Mz = 1 … 6) act at Default:
            1.
        first_id (int | Unset): bdf: the first id of the DLOAD/RLOAD2/DAREA/TABLED1/RANDPS sets
            Default: 1000.
        speed_rpm (float | None | Unset): bdf: the speed [rpm] to evaluate a harmonic model or
            speed spectrum at
        table (ModelsVersionsExportTable | Unset): csv: an axis's representation (default) or the
            cross-spectral matrix (long: frequency, axis_i, axis_j, re, im, unit, phase_rad,
            coherence) Default: ModelsVersionsExportTable.REPRESENTATION.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ExportedDocument | Problem
    """

    return (
        await asyncio_detailed(
            project_id=project_id,
            model_id=model_id,
            version_id=version_id,
            client=client,
            format_=format_,
            axis=axis,
            grid_id=grid_id,
            first_id=first_id,
            speed_rpm=speed_rpm,
            table=table,
        )
    ).parsed
