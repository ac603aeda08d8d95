from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.compliance_read_verdict import ComplianceReadVerdict

if TYPE_CHECKING:
    from ..models.compliance_read_inputs_item import ComplianceReadInputsItem
    from ..models.compliance_read_params import ComplianceReadParams
    from ..models.compliance_read_requirement import ComplianceReadRequirement
    from ..models.compliance_read_summary import ComplianceReadSummary


T = TypeVar("T", bound="ComplianceRead")


@_attrs_define
class ComplianceRead:
    """
    Attributes:
        id (UUID):
        project_id (UUID):
        equipment_id (UUID):
        organisation_id (UUID):
        job_id (None | UUID):
        requirement_set_id (None | UUID):
        subject_kind (str):
        subject_id (UUID):
        verdict (ComplianceReadVerdict): fail if any line fails, pass if every line passes
        created_at (datetime.datetime):
        requirement (ComplianceReadRequirement): the requirement judged against, as it was then
        requirement_sha256 (str):
        params (ComplianceReadParams):
        inputs (list[ComplianceReadInputsItem]):
        summary (ComplianceReadSummary): verdict; per envelope line and axis: verdict, worst margin [dB] and its
            frequency, exceeding ranges, counts of pass / fail / not assessable / outside points; the model comparison
        software_version (str):
        result_sha256 (str):
    """

    id: UUID
    project_id: UUID
    equipment_id: UUID
    organisation_id: UUID
    job_id: None | UUID
    requirement_set_id: None | UUID
    subject_kind: str
    subject_id: UUID
    verdict: ComplianceReadVerdict
    created_at: datetime.datetime
    requirement: ComplianceReadRequirement
    requirement_sha256: str
    params: ComplianceReadParams
    inputs: list[ComplianceReadInputsItem]
    summary: ComplianceReadSummary
    software_version: str
    result_sha256: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        project_id = str(self.project_id)

        equipment_id = str(self.equipment_id)

        organisation_id = str(self.organisation_id)

        job_id: None | str
        if isinstance(self.job_id, UUID):
            job_id = str(self.job_id)
        else:
            job_id = self.job_id

        requirement_set_id: None | str
        if isinstance(self.requirement_set_id, UUID):
            requirement_set_id = str(self.requirement_set_id)
        else:
            requirement_set_id = self.requirement_set_id

        subject_kind = self.subject_kind

        subject_id = str(self.subject_id)

        verdict = self.verdict.value

        created_at = self.created_at.isoformat()

        requirement = self.requirement.to_dict()

        requirement_sha256 = self.requirement_sha256

        params = self.params.to_dict()

        inputs = []
        for inputs_item_data in self.inputs:
            inputs_item = inputs_item_data.to_dict()
            inputs.append(inputs_item)

        summary = self.summary.to_dict()

        software_version = self.software_version

        result_sha256 = self.result_sha256

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "project_id": project_id,
                "equipment_id": equipment_id,
                "organisation_id": organisation_id,
                "job_id": job_id,
                "requirement_set_id": requirement_set_id,
                "subject_kind": subject_kind,
                "subject_id": subject_id,
                "verdict": verdict,
                "created_at": created_at,
                "requirement": requirement,
                "requirement_sha256": requirement_sha256,
                "params": params,
                "inputs": inputs,
                "summary": summary,
                "software_version": software_version,
                "result_sha256": result_sha256,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.compliance_read_inputs_item import ComplianceReadInputsItem
        from ..models.compliance_read_params import ComplianceReadParams
        from ..models.compliance_read_requirement import ComplianceReadRequirement
        from ..models.compliance_read_summary import ComplianceReadSummary

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        project_id = UUID(d.pop("project_id"))

        equipment_id = UUID(d.pop("equipment_id"))

        organisation_id = UUID(d.pop("organisation_id"))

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

        def _parse_requirement_set_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                requirement_set_id_type_0 = UUID(data)

                return requirement_set_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        requirement_set_id = _parse_requirement_set_id(d.pop("requirement_set_id"))

        subject_kind = d.pop("subject_kind")

        subject_id = UUID(d.pop("subject_id"))

        verdict = ComplianceReadVerdict(d.pop("verdict"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        requirement = ComplianceReadRequirement.from_dict(d.pop("requirement"))

        requirement_sha256 = d.pop("requirement_sha256")

        params = ComplianceReadParams.from_dict(d.pop("params"))

        inputs = []
        _inputs = d.pop("inputs")
        for inputs_item_data in _inputs:
            inputs_item = ComplianceReadInputsItem.from_dict(inputs_item_data)

            inputs.append(inputs_item)

        summary = ComplianceReadSummary.from_dict(d.pop("summary"))

        software_version = d.pop("software_version")

        result_sha256 = d.pop("result_sha256")

        compliance_read = cls(
            id=id,
            project_id=project_id,
            equipment_id=equipment_id,
            organisation_id=organisation_id,
            job_id=job_id,
            requirement_set_id=requirement_set_id,
            subject_kind=subject_kind,
            subject_id=subject_id,
            verdict=verdict,
            created_at=created_at,
            requirement=requirement,
            requirement_sha256=requirement_sha256,
            params=params,
            inputs=inputs,
            summary=summary,
            software_version=software_version,
            result_sha256=result_sha256,
        )

        compliance_read.additional_properties = d
        return compliance_read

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
