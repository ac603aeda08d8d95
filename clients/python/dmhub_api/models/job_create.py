from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.job_create_params import JobCreateParams


T = TypeVar("T", bound="JobCreate")


@_attrs_define
class JobCreate:
    """Start a job. ``params`` are checked against the kind's parameter model before anything is
    created: a bad one answers 422 naming the field (``["body", "params", "overlap"]``).

        Attributes:
            kind (str): a job kind of GET …/job-kinds
            params (JobCreateParams | Unset): the kind's parameters
    """

    kind: str
    params: JobCreateParams | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        params: dict[str, Any] | Unset = UNSET
        if not isinstance(self.params, Unset):
            params = self.params.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
            }
        )
        if params is not UNSET:
            field_dict["params"] = params

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.job_create_params import JobCreateParams

        d = dict(src_dict)
        kind = d.pop("kind")

        _params = d.pop("params", UNSET)
        params: JobCreateParams | Unset
        if isinstance(_params, Unset):
            params = UNSET
        else:
            params = JobCreateParams.from_dict(_params)

        job_create = cls(
            kind=kind,
            params=params,
        )

        return job_create
