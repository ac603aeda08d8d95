from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.budget_params_coupling import BudgetParamsCoupling
from ..models.budget_params_summation import BudgetParamsSummation
from ..types import UNSET, Unset

T = TypeVar("T", bound="BudgetParams")


@_attrs_define
class BudgetParams:
    """Parameters of the ``budget.analyse`` job.

    Attributes:
        scenario_id (UUID):
        transfer_function_id (UUID):
        summation (BudgetParamsSummation | Unset): lines at one frequency from sources of identical speed (one group):
            worst-case coherent Σ|A| or power √Σ|A|²; different frequencies and independent sources always add in power
            Default: BudgetParamsSummation.POWER.
        coupling (BudgetParamsCoupling | Unset): none: y = Σ H_i T_i W_i; dynamic_mass: eq. 6.4-1 with the uploaded ˢM
            and ᴰM Default: BudgetParamsCoupling.NONE.
        f_min_hz (float | None | Unset): lower end of the band (default: the transfer function's)
        f_max_hz (float | None | Unset): upper end of the band (default: the transfer function's)
    """

    scenario_id: UUID
    transfer_function_id: UUID
    summation: BudgetParamsSummation | Unset = BudgetParamsSummation.POWER
    coupling: BudgetParamsCoupling | Unset = BudgetParamsCoupling.NONE
    f_min_hz: float | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        scenario_id = str(self.scenario_id)

        transfer_function_id = str(self.transfer_function_id)

        summation: str | Unset = UNSET
        if not isinstance(self.summation, Unset):
            summation = self.summation.value

        coupling: str | Unset = UNSET
        if not isinstance(self.coupling, Unset):
            coupling = self.coupling.value

        f_min_hz: float | None | Unset
        if isinstance(self.f_min_hz, Unset):
            f_min_hz = UNSET
        else:
            f_min_hz = self.f_min_hz

        f_max_hz: float | None | Unset
        if isinstance(self.f_max_hz, Unset):
            f_max_hz = UNSET
        else:
            f_max_hz = self.f_max_hz

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "scenario_id": scenario_id,
                "transfer_function_id": transfer_function_id,
            }
        )
        if summation is not UNSET:
            field_dict["summation"] = summation
        if coupling is not UNSET:
            field_dict["coupling"] = coupling
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        scenario_id = UUID(d.pop("scenario_id"))

        transfer_function_id = UUID(d.pop("transfer_function_id"))

        _summation = d.pop("summation", UNSET)
        summation: BudgetParamsSummation | Unset
        if isinstance(_summation, Unset):
            summation = UNSET
        else:
            summation = BudgetParamsSummation(_summation)

        _coupling = d.pop("coupling", UNSET)
        coupling: BudgetParamsCoupling | Unset
        if isinstance(_coupling, Unset):
            coupling = UNSET
        else:
            coupling = BudgetParamsCoupling(_coupling)

        def _parse_f_min_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_min_hz = _parse_f_min_hz(d.pop("f_min_hz", UNSET))

        def _parse_f_max_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_max_hz = _parse_f_max_hz(d.pop("f_max_hz", UNSET))

        budget_params = cls(
            scenario_id=scenario_id,
            transfer_function_id=transfer_function_id,
            summation=summation,
            coupling=coupling,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
        )

        return budget_params
