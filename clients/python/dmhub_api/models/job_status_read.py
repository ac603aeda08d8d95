from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.job_status import JobStatus

if TYPE_CHECKING:
    from ..models.job_links import JobLinks


T = TypeVar("T", bound="JobStatusRead")


@_attrs_define
class JobStatusRead:
    """The slim state of a job to poll (``GET …/jobs/{job_id}/status``): progress and links, not the
    result summary. Send its ``ETag`` back in ``If-None-Match``: 304 while nothing changed.

        Attributes:
            id (UUID):
            kind (str):
            status (JobStatus):
            progress (float):
            message (str):
            attempts (int):
            max_attempts (int):
            cancel_requested (bool):
            error (None | str):
            links (JobLinks):
    """

    id: UUID
    kind: str
    status: JobStatus
    progress: float
    message: str
    attempts: int
    max_attempts: int
    cancel_requested: bool
    error: None | str
    links: JobLinks
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        kind = self.kind

        status = self.status.value

        progress = self.progress

        message = self.message

        attempts = self.attempts

        max_attempts = self.max_attempts

        cancel_requested = self.cancel_requested

        error: None | str
        error = self.error

        links = self.links.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "kind": kind,
                "status": status,
                "progress": progress,
                "message": message,
                "attempts": attempts,
                "max_attempts": max_attempts,
                "cancel_requested": cancel_requested,
                "error": error,
                "links": links,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.job_links import JobLinks

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        kind = d.pop("kind")

        status = JobStatus(d.pop("status"))

        progress = d.pop("progress")

        message = d.pop("message")

        attempts = d.pop("attempts")

        max_attempts = d.pop("max_attempts")

        cancel_requested = d.pop("cancel_requested")

        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))

        links = JobLinks.from_dict(d.pop("links"))

        job_status_read = cls(
            id=id,
            kind=kind,
            status=status,
            progress=progress,
            message=message,
            attempts=attempts,
            max_attempts=max_attempts,
            cancel_requested=cancel_requested,
            error=error,
            links=links,
        )

        job_status_read.additional_properties = d
        return job_status_read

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
