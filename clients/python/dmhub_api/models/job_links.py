from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.job_links_result import JobLinksResult


T = TypeVar("T", bound="JobLinks")


@_attrs_define
class JobLinks:
    """
    Attributes:
        job (str): the full job (GET): parameters, inputs, history and the result summary
        events (str): progress as Server-Sent Events
        result (JobLinksResult | Unset): once succeeded: what the job stored, by reference (e.g. analysis_id → its URL
            path)
    """

    job: str
    events: str
    result: JobLinksResult | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        job = self.job

        events = self.events

        result: dict[str, Any] | Unset = UNSET
        if not isinstance(self.result, Unset):
            result = self.result.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "job": job,
                "events": events,
            }
        )
        if result is not UNSET:
            field_dict["result"] = result

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.job_links_result import JobLinksResult

        d = dict(src_dict)
        job = d.pop("job")

        events = d.pop("events")

        _result = d.pop("result", UNSET)
        result: JobLinksResult | Unset
        if isinstance(_result, Unset):
            result = UNSET
        else:
            result = JobLinksResult.from_dict(_result)

        job_links = cls(
            job=job,
            events=events,
            result=result,
        )

        job_links.additional_properties = d
        return job_links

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
