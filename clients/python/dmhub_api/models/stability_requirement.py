from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.stability_requirement_metric import StabilityRequirementMetric
from ..types import UNSET, Unset

T = TypeVar("T", bound="StabilityRequirement")


@_attrs_define
class StabilityRequirement:
    """
    Attributes:
        metric (StabilityRequirementMetric): rms: the whole band; windowed_mean over T_d (sinc²); jitter within T_j (1 −
            sinc²); stability over T_s (4 sin²); windowed_stability over T_s of means over T_d
        limit (float): the largest RMS allowed, in the output's unit (1 µrad: 1e-6)
        window_s (float | None | Unset): T_d, T_j or T_s [s] (not for rms)
        averaging_window_s (float | None | Unset): T_d of windowed_stability [s]
    """

    metric: StabilityRequirementMetric
    limit: float
    window_s: float | None | Unset = UNSET
    averaging_window_s: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        metric = self.metric.value

        limit = self.limit

        window_s: float | None | Unset
        if isinstance(self.window_s, Unset):
            window_s = UNSET
        else:
            window_s = self.window_s

        averaging_window_s: float | None | Unset
        if isinstance(self.averaging_window_s, Unset):
            averaging_window_s = UNSET
        else:
            averaging_window_s = self.averaging_window_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "metric": metric,
                "limit": limit,
            }
        )
        if window_s is not UNSET:
            field_dict["window_s"] = window_s
        if averaging_window_s is not UNSET:
            field_dict["averaging_window_s"] = averaging_window_s

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        metric = StabilityRequirementMetric(d.pop("metric"))

        limit = d.pop("limit")

        def _parse_window_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        window_s = _parse_window_s(d.pop("window_s", UNSET))

        def _parse_averaging_window_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        averaging_window_s = _parse_averaging_window_s(
            d.pop("averaging_window_s", UNSET)
        )

        stability_requirement = cls(
            metric=metric,
            limit=limit,
            window_s=window_s,
            averaging_window_s=averaging_window_s,
        )

        return stability_requirement
