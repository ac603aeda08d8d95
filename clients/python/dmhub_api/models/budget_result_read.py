from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.budget_result_read_inputs_item import BudgetResultReadInputsItem
    from ..models.budget_result_read_params import BudgetResultReadParams
    from ..models.budget_result_read_summary import BudgetResultReadSummary


T = TypeVar("T", bound="BudgetResultRead")


@_attrs_define
class BudgetResultRead:
    """
    Attributes:
        id (UUID):
        job_id (None | UUID):
        scenario_id (None | UUID):
        transfer_function_id (None | UUID):
        verdict (str):
        draft (bool): a draft (not approved) model version was used
        stale (bool): a model version it used has been superseded since
        stale_versions (list[UUID]):
        params (BudgetResultReadParams):
        inputs (list[BudgetResultReadInputsItem]):
        software_version (str):
        summary (BudgetResultReadSummary):
        result_sha256 (str):
        result_size_bytes (int):
        created_at (datetime.datetime):
    """

    id: UUID
    job_id: None | UUID
    scenario_id: None | UUID
    transfer_function_id: None | UUID
    verdict: str
    draft: bool
    stale: bool
    stale_versions: list[UUID]
    params: BudgetResultReadParams
    inputs: list[BudgetResultReadInputsItem]
    software_version: str
    summary: BudgetResultReadSummary
    result_sha256: str
    result_size_bytes: int
    created_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        job_id: None | str
        if isinstance(self.job_id, UUID):
            job_id = str(self.job_id)
        else:
            job_id = self.job_id

        scenario_id: None | str
        if isinstance(self.scenario_id, UUID):
            scenario_id = str(self.scenario_id)
        else:
            scenario_id = self.scenario_id

        transfer_function_id: None | str
        if isinstance(self.transfer_function_id, UUID):
            transfer_function_id = str(self.transfer_function_id)
        else:
            transfer_function_id = self.transfer_function_id

        verdict = self.verdict

        draft = self.draft

        stale = self.stale

        stale_versions = []
        for stale_versions_item_data in self.stale_versions:
            stale_versions_item = str(stale_versions_item_data)
            stale_versions.append(stale_versions_item)

        params = self.params.to_dict()

        inputs = []
        for inputs_item_data in self.inputs:
            inputs_item = inputs_item_data.to_dict()
            inputs.append(inputs_item)

        software_version = self.software_version

        summary = self.summary.to_dict()

        result_sha256 = self.result_sha256

        result_size_bytes = self.result_size_bytes

        created_at = self.created_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "job_id": job_id,
                "scenario_id": scenario_id,
                "transfer_function_id": transfer_function_id,
                "verdict": verdict,
                "draft": draft,
                "stale": stale,
                "stale_versions": stale_versions,
                "params": params,
                "inputs": inputs,
                "software_version": software_version,
                "summary": summary,
                "result_sha256": result_sha256,
                "result_size_bytes": result_size_bytes,
                "created_at": created_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.budget_result_read_inputs_item import BudgetResultReadInputsItem
        from ..models.budget_result_read_params import BudgetResultReadParams
        from ..models.budget_result_read_summary import BudgetResultReadSummary

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        def _parse_job_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                job_id_type_0 = UUID(data)

                return job_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        job_id = _parse_job_id(d.pop("job_id"))

        def _parse_scenario_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                scenario_id_type_0 = UUID(data)

                return scenario_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        scenario_id = _parse_scenario_id(d.pop("scenario_id"))

        def _parse_transfer_function_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                transfer_function_id_type_0 = UUID(data)

                return transfer_function_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        transfer_function_id = _parse_transfer_function_id(
            d.pop("transfer_function_id")
        )

        verdict = d.pop("verdict")

        draft = d.pop("draft")

        stale = d.pop("stale")

        stale_versions = []
        _stale_versions = d.pop("stale_versions")
        for stale_versions_item_data in _stale_versions:
            stale_versions_item = UUID(stale_versions_item_data)

            stale_versions.append(stale_versions_item)

        params = BudgetResultReadParams.from_dict(d.pop("params"))

        inputs = []
        _inputs = d.pop("inputs")
        for inputs_item_data in _inputs:
            inputs_item = BudgetResultReadInputsItem.from_dict(inputs_item_data)

            inputs.append(inputs_item)

        software_version = d.pop("software_version")

        summary = BudgetResultReadSummary.from_dict(d.pop("summary"))

        result_sha256 = d.pop("result_sha256")

        result_size_bytes = d.pop("result_size_bytes")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        budget_result_read = cls(
            id=id,
            job_id=job_id,
            scenario_id=scenario_id,
            transfer_function_id=transfer_function_id,
            verdict=verdict,
            draft=draft,
            stale=stale,
            stale_versions=stale_versions,
            params=params,
            inputs=inputs,
            software_version=software_version,
            summary=summary,
            result_sha256=result_sha256,
            result_size_bytes=result_size_bytes,
            created_at=created_at,
        )

        budget_result_read.additional_properties = d
        return budget_result_read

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
