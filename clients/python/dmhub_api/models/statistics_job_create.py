from __future__ import annotations

from collections.abc import Mapping
from typing import (
    TYPE_CHECKING,
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.statistics_params import StatisticsParams


T = TypeVar("T", bound="StatisticsJobCreate")


@_attrs_define
class StatisticsJobCreate:
    """Start a 'statistics' job. table 6.3.4-1 per channel, whole record and moving window

    Attributes:
        kind (Literal['statistics']): the job kind
        params (StatisticsParams): ``statistics``: table 6.3.4-1 per channel, whole record and moving window. No
            preprocessing unless
            asked for (removing the mean would erase statistic ①).
    """

    kind: Literal["statistics"]
    params: StatisticsParams

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        params = self.params.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "params": params,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.statistics_params import StatisticsParams

        d = dict(src_dict)
        kind = cast(Literal["statistics"], d.pop("kind"))
        if kind != "statistics":
            raise ValueError(f"kind must match const 'statistics', got '{kind}'")

        params = StatisticsParams.from_dict(d.pop("params"))

        statistics_job_create = cls(
            kind=kind,
            params=params,
        )

        return statistics_job_create
