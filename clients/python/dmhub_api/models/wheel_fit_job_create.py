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
    from ..models.wheel_fit_params import WheelFitParams


T = TypeVar("T", bound="WheelFitJobCreate")


@_attrs_define
class WheelFitJobCreate:
    """Start a 'wheel_fit' job. harmonic model (h_i, C_i) per component and static / dynamic imbalance from a waterfall

    Attributes:
        kind (Literal['wheel_fit']): the job kind
        params (WheelFitParams | Unset): ``wheel_fit``: the empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i)
            per component and the
            static / dynamic imbalance from a waterfall of constant-speed runs (App. V, §10.1.2).

            Give ``waterfall_analysis_id`` (a ``waterfall`` analysis of the equipment) or ``run_ids`` (constant-speed
            runs; the waterfall is then computed in the job with the preprocessing and spectral parameters, which
            take the defaults of the equipment kind when left out).
    """

    kind: Literal["wheel_fit"]
    params: WheelFitParams | Unset = UNSET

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
        from ..models.wheel_fit_params import WheelFitParams

        d = dict(src_dict)
        kind = cast(Literal["wheel_fit"], d.pop("kind"))
        if kind != "wheel_fit":
            raise ValueError(f"kind must match const 'wheel_fit', got '{kind}'")

        _params = d.pop("params", UNSET)
        params: WheelFitParams | Unset
        if isinstance(_params, Unset):
            params = UNSET
        else:
            params = WheelFitParams.from_dict(_params)

        wheel_fit_job_create = cls(
            kind=kind,
            params=params,
        )

        return wheel_fit_job_create
