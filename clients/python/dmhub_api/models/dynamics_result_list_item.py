from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.dynamics_result_list_item_kind import DynamicsResultListItemKind

T = TypeVar("T", bound="DynamicsResultListItem")


@_attrs_define
class DynamicsResultListItem:
    """
    Attributes:
        id (UUID):
        project_id (UUID):
        equipment_id (None | UUID):
        organisation_id (None | UUID):
        kind (DynamicsResultListItemKind):
        job_id (None | UUID):
        result_sha256 (str): SHA-256 of the HDF5 result blob
        result_size_bytes (int):
        software_version (str):
        created_at (datetime.datetime):
    """

    id: UUID
    project_id: UUID
    equipment_id: None | UUID
    organisation_id: None | UUID
    kind: DynamicsResultListItemKind
    job_id: None | UUID
    result_sha256: str
    result_size_bytes: int
    software_version: str
    created_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        project_id = str(self.project_id)

        equipment_id: None | str
        if isinstance(self.equipment_id, UUID):
            equipment_id = str(self.equipment_id)
        else:
            equipment_id = self.equipment_id

        organisation_id: None | str
        if isinstance(self.organisation_id, UUID):
            organisation_id = str(self.organisation_id)
        else:
            organisation_id = self.organisation_id

        kind = self.kind.value

        job_id: None | str
        if isinstance(self.job_id, UUID):
            job_id = str(self.job_id)
        else:
            job_id = self.job_id

        result_sha256 = self.result_sha256

        result_size_bytes = self.result_size_bytes

        software_version = self.software_version

        created_at = self.created_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "project_id": project_id,
                "equipment_id": equipment_id,
                "organisation_id": organisation_id,
                "kind": kind,
                "job_id": job_id,
                "result_sha256": result_sha256,
                "result_size_bytes": result_size_bytes,
                "software_version": software_version,
                "created_at": created_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        id = UUID(d.pop("id"))

        project_id = UUID(d.pop("project_id"))

        def _parse_equipment_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                equipment_id_type_0 = UUID(data)

                return equipment_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        equipment_id = _parse_equipment_id(d.pop("equipment_id"))

        def _parse_organisation_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                organisation_id_type_0 = UUID(data)

                return organisation_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        organisation_id = _parse_organisation_id(d.pop("organisation_id"))

        kind = DynamicsResultListItemKind(d.pop("kind"))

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

        result_sha256 = d.pop("result_sha256")

        result_size_bytes = d.pop("result_size_bytes")

        software_version = d.pop("software_version")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        dynamics_result_list_item = cls(
            id=id,
            project_id=project_id,
            equipment_id=equipment_id,
            organisation_id=organisation_id,
            kind=kind,
            job_id=job_id,
            result_sha256=result_sha256,
            result_size_bytes=result_size_bytes,
            software_version=software_version,
            created_at=created_at,
        )

        dynamics_result_list_item.additional_properties = d
        return dynamics_result_list_item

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
