from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.job_status import JobStatus

if TYPE_CHECKING:
    from ..models.attempt_read import AttemptRead
    from ..models.input_read import InputRead
    from ..models.job_read_params import JobReadParams
    from ..models.job_read_result_type_0 import JobReadResultType0


T = TypeVar("T", bound="JobRead")


@_attrs_define
class JobRead:
    """
    Attributes:
        id (UUID):
        kind (str):
        status (JobStatus):
        params (JobReadParams):
        inputs (list[InputRead]):
        project_id (UUID):
        equipment_id (None | UUID):
        organisation_id (None | UUID):
        progress (float): 0 to 1
        message (str): what the job is doing (or did last)
        cancel_requested (bool):
        attempts (int): attempts started so far (a lost worker's attempt counts)
        max_attempts (int):
        created_at (datetime.datetime):
        started_at (datetime.datetime | None): start of the latest attempt
        finished_at (datetime.datetime | None):
        heartbeat_at (datetime.datetime | None): last sign of life of the worker running it
        worker (None | str): the worker holding the job while it runs
        error (None | str): why it failed (or was cancelled)
        result (JobReadResultType0 | None): only when succeeded: {summary, blobs: [{name, sha256}], and the references
            the job's kind stored, e.g. analysis_id}
        history (list[AttemptRead]):
        requested_by_id (None | UUID):
        idempotency_key (None | str):
        software_version (str):
    """

    id: UUID
    kind: str
    status: JobStatus
    params: JobReadParams
    inputs: list[InputRead]
    project_id: UUID
    equipment_id: None | UUID
    organisation_id: None | UUID
    progress: float
    message: str
    cancel_requested: bool
    attempts: int
    max_attempts: int
    created_at: datetime.datetime
    started_at: datetime.datetime | None
    finished_at: datetime.datetime | None
    heartbeat_at: datetime.datetime | None
    worker: None | str
    error: None | str
    result: JobReadResultType0 | None
    history: list[AttemptRead]
    requested_by_id: None | UUID
    idempotency_key: None | str
    software_version: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.job_read_result_type_0 import JobReadResultType0

        id = str(self.id)

        kind = self.kind

        status = self.status.value

        params = self.params.to_dict()

        inputs = []
        for inputs_item_data in self.inputs:
            inputs_item = inputs_item_data.to_dict()
            inputs.append(inputs_item)

        project_id = str(self.project_id)

        equipment_id: None | str
        if isinstance(self.equipment_id, UUID):
            equipment_id = str(self.equipment_id)
        else:
            equipment_id = self.equipment_id

        organisation_id: None | str
        if isinstance(self.organisation_id, UUID):
            organisation_id = str(self.organisation_id)
        else:
            organisation_id = self.organisation_id

        progress = self.progress

        message = self.message

        cancel_requested = self.cancel_requested

        attempts = self.attempts

        max_attempts = self.max_attempts

        created_at = self.created_at.isoformat()

        started_at: None | str
        if isinstance(self.started_at, datetime.datetime):
            started_at = self.started_at.isoformat()
        else:
            started_at = self.started_at

        finished_at: None | str
        if isinstance(self.finished_at, datetime.datetime):
            finished_at = self.finished_at.isoformat()
        else:
            finished_at = self.finished_at

        heartbeat_at: None | str
        if isinstance(self.heartbeat_at, datetime.datetime):
            heartbeat_at = self.heartbeat_at.isoformat()
        else:
            heartbeat_at = self.heartbeat_at

        worker: None | str
        worker = self.worker

        error: None | str
        error = self.error

        result: dict[str, Any] | None
        if isinstance(self.result, JobReadResultType0):
            result = self.result.to_dict()
        else:
            result = self.result

        history = []
        for history_item_data in self.history:
            history_item = history_item_data.to_dict()
            history.append(history_item)

        requested_by_id: None | str
        if isinstance(self.requested_by_id, UUID):
            requested_by_id = str(self.requested_by_id)
        else:
            requested_by_id = self.requested_by_id

        idempotency_key: None | str
        idempotency_key = self.idempotency_key

        software_version = self.software_version

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "kind": kind,
                "status": status,
                "params": params,
                "inputs": inputs,
                "project_id": project_id,
                "equipment_id": equipment_id,
                "organisation_id": organisation_id,
                "progress": progress,
                "message": message,
                "cancel_requested": cancel_requested,
                "attempts": attempts,
                "max_attempts": max_attempts,
                "created_at": created_at,
                "started_at": started_at,
                "finished_at": finished_at,
                "heartbeat_at": heartbeat_at,
                "worker": worker,
                "error": error,
                "result": result,
                "history": history,
                "requested_by_id": requested_by_id,
                "idempotency_key": idempotency_key,
                "software_version": software_version,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.attempt_read import AttemptRead
        from ..models.input_read import InputRead
        from ..models.job_read_params import JobReadParams
        from ..models.job_read_result_type_0 import JobReadResultType0

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        kind = d.pop("kind")

        status = JobStatus(d.pop("status"))

        params = JobReadParams.from_dict(d.pop("params"))

        inputs = []
        _inputs = d.pop("inputs")
        for inputs_item_data in _inputs:
            inputs_item = InputRead.from_dict(inputs_item_data)

            inputs.append(inputs_item)

        project_id = UUID(d.pop("project_id"))

        def _parse_equipment_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                equipment_id_type_0 = UUID(data)

                return equipment_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        equipment_id = _parse_equipment_id(d.pop("equipment_id"))

        def _parse_organisation_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                organisation_id_type_0 = UUID(data)

                return organisation_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        organisation_id = _parse_organisation_id(d.pop("organisation_id"))

        progress = d.pop("progress")

        message = d.pop("message")

        cancel_requested = d.pop("cancel_requested")

        attempts = d.pop("attempts")

        max_attempts = d.pop("max_attempts")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        def _parse_started_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                started_at_type_0 = datetime.datetime.fromisoformat(data)

                return started_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        started_at = _parse_started_at(d.pop("started_at"))

        def _parse_finished_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                finished_at_type_0 = datetime.datetime.fromisoformat(data)

                return finished_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))

        def _parse_heartbeat_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                heartbeat_at_type_0 = datetime.datetime.fromisoformat(data)

                return heartbeat_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        heartbeat_at = _parse_heartbeat_at(d.pop("heartbeat_at"))

        def _parse_worker(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        worker = _parse_worker(d.pop("worker"))

        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))

        def _parse_result(data: object) -> JobReadResultType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                result_type_0 = JobReadResultType0.from_dict(data)

                return result_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JobReadResultType0 | None, data)

        result = _parse_result(d.pop("result"))

        history = []
        _history = d.pop("history")
        for history_item_data in _history:
            history_item = AttemptRead.from_dict(history_item_data)

            history.append(history_item)

        def _parse_requested_by_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                requested_by_id_type_0 = UUID(data)

                return requested_by_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        requested_by_id = _parse_requested_by_id(d.pop("requested_by_id"))

        def _parse_idempotency_key(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        idempotency_key = _parse_idempotency_key(d.pop("idempotency_key"))

        software_version = d.pop("software_version")

        job_read = cls(
            id=id,
            kind=kind,
            status=status,
            params=params,
            inputs=inputs,
            project_id=project_id,
            equipment_id=equipment_id,
            organisation_id=organisation_id,
            progress=progress,
            message=message,
            cancel_requested=cancel_requested,
            attempts=attempts,
            max_attempts=max_attempts,
            created_at=created_at,
            started_at=started_at,
            finished_at=finished_at,
            heartbeat_at=heartbeat_at,
            worker=worker,
            error=error,
            result=result,
            history=history,
            requested_by_id=requested_by_id,
            idempotency_key=idempotency_key,
            software_version=software_version,
        )

        job_read.additional_properties = d
        return job_read

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
