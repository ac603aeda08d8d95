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

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.waterfall_params import WaterfallParams


T = TypeVar("T", bound="WaterfallJobCreate")


@_attrs_define
class WaterfallJobCreate:
    """Start a 'waterfall' job. spectra against speed with order lines

    Attributes:
        kind (Literal['waterfall']): the job kind
        params (WaterfallParams | Unset): ``waterfall``: spectra stacked against speed (§10.1.3.1, fig. 9.2-2) from
            constant-speed runs (speeds
            from the run conditions) or from one run-up / coast-down run (speed channel or tach pulses).
    """

    kind: Literal["waterfall"]
    params: WaterfallParams | Unset = UNSET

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
        from ..models.waterfall_params import WaterfallParams

        d = dict(src_dict)
        kind = cast(Literal["waterfall"], d.pop("kind"))
        if kind != "waterfall":
            raise ValueError(f"kind must match const 'waterfall', got '{kind}'")

        _params = d.pop("params", UNSET)
        params: WaterfallParams | Unset
        if isinstance(_params, Unset):
            params = UNSET
        else:
            params = WaterfallParams.from_dict(_params)

        waterfall_job_create = cls(
            kind=kind,
            params=params,
        )

        return waterfall_job_create
