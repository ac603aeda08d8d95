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
    from ..models.dynamics_evaluate_params import DynamicsEvaluateParams


T = TypeVar("T", bound="DynamicsEvaluateJobCreate")


@_attrs_define
class DynamicsEvaluateJobCreate:
    """Start a 'dynamics_evaluate' job. a representation or a disturbance-model version evaluated to a long time series, a
    spectrum and / or lines

        Attributes:
            kind (Literal['dynamics_evaluate']): the job kind
            params (DynamicsEvaluateParams | Unset): ``dynamics_evaluate``: a representation (any kind of §6.3 or a dynamics
                model) or the axes of a
                disturbance-model version evaluated to a long time series, a spectrum and / or lines, stored as an HDF5
                result (``…/dynamics/results/{id}``). For what is too large for the instant ``POST …/dynamics/evaluate``:
                up to :data:`JOB_SERIES_SAMPLES` samples (:data:`JOB_STEPPER_SAMPLES` for a stepper drive) and
                :data:`JOB_SPECTRUM_BINS` bins.

                With a version, axis k of the evaluated axes takes the phase seed ``phase_seed + k`` (as
                ``GET …/versions/{id}/time-series``); a single representation takes ``phase_seed``.
    """

    kind: Literal["dynamics_evaluate"]
    params: DynamicsEvaluateParams | Unset = UNSET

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
        from ..models.dynamics_evaluate_params import DynamicsEvaluateParams

        d = dict(src_dict)
        kind = cast(Literal["dynamics_evaluate"], d.pop("kind"))
        if kind != "dynamics_evaluate":
            raise ValueError(f"kind must match const 'dynamics_evaluate', got '{kind}'")

        _params = d.pop("params", UNSET)
        params: DynamicsEvaluateParams | Unset
        if isinstance(_params, Unset):
            params = UNSET
        else:
            params = DynamicsEvaluateParams.from_dict(_params)

        dynamics_evaluate_job_create = cls(
            kind=kind,
            params=params,
        )

        return dynamics_evaluate_job_create
