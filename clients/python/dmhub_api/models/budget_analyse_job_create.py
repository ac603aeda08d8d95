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
    from ..models.budget_params import BudgetParams


T = TypeVar("T", bound="BudgetAnalyseJobCreate")


@_attrs_define
class BudgetAnalyseJobCreate:
    """Start a 'budget.analyse' job. a scenario of the spacecraft configuration through a transfer function: response
    spectra per source and total, cumulative RMS, pointing metrics and verdicts, contributions, allocation scales,
    jitter against speed

        Attributes:
            kind (Literal['budget.analyse']): the job kind
            params (BudgetParams): Parameters of the ``budget.analyse`` job.
    """

    kind: Literal["budget.analyse"]
    params: BudgetParams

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
        from ..models.budget_params import BudgetParams

        d = dict(src_dict)
        kind = cast(Literal["budget.analyse"], d.pop("kind"))
        if kind != "budget.analyse":
            raise ValueError(f"kind must match const 'budget.analyse', got '{kind}'")

        params = BudgetParams.from_dict(d.pop("params"))

        budget_analyse_job_create = cls(
            kind=kind,
            params=params,
        )

        return budget_analyse_job_create
