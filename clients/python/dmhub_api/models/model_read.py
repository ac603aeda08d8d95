from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.model_read_item import ModelReadItem
from ..models.model_read_latest_state_type_0 import ModelReadLatestStateType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="ModelRead")


@_attrs_define
class ModelRead:
    """
    Attributes:
        id (UUID):
        project_id (UUID):
        equipment_id (UUID):
        organisation_id (UUID):
        item (ModelReadItem):
        name (str):
        description (str):
        created_by_id (None | UUID):
        created_at (datetime.datetime):
        updated_at (datetime.datetime):
        n_versions (int):
        latest_version (int | None): number of the newest version (None before the first)
        latest_state (ModelReadLatestStateType0 | None | Unset): state of the newest version
        approved_version_number (int | None | Unset): number of the current approved version (None when there is none)
    """

    id: UUID
    project_id: UUID
    equipment_id: UUID
    organisation_id: UUID
    item: ModelReadItem
    name: str
    description: str
    created_by_id: None | UUID
    created_at: datetime.datetime
    updated_at: datetime.datetime
    n_versions: int
    latest_version: int | None
    latest_state: ModelReadLatestStateType0 | None | Unset = UNSET
    approved_version_number: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        project_id = str(self.project_id)

        equipment_id = str(self.equipment_id)

        organisation_id = str(self.organisation_id)

        item = self.item.value

        name = self.name

        description = self.description

        created_by_id: None | str
        if isinstance(self.created_by_id, UUID):
            created_by_id = str(self.created_by_id)
        else:
            created_by_id = self.created_by_id

        created_at = self.created_at.isoformat()

        updated_at = self.updated_at.isoformat()

        n_versions = self.n_versions

        latest_version: int | None
        latest_version = self.latest_version

        latest_state: None | str | Unset
        if isinstance(self.latest_state, Unset):
            latest_state = UNSET
        elif isinstance(self.latest_state, ModelReadLatestStateType0):
            latest_state = self.latest_state.value
        else:
            latest_state = self.latest_state

        approved_version_number: int | None | Unset
        if isinstance(self.approved_version_number, Unset):
            approved_version_number = UNSET
        else:
            approved_version_number = self.approved_version_number

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "project_id": project_id,
                "equipment_id": equipment_id,
                "organisation_id": organisation_id,
                "item": item,
                "name": name,
                "description": description,
                "created_by_id": created_by_id,
                "created_at": created_at,
                "updated_at": updated_at,
                "n_versions": n_versions,
                "latest_version": latest_version,
            }
        )
        if latest_state is not UNSET:
            field_dict["latest_state"] = latest_state
        if approved_version_number is not UNSET:
            field_dict["approved_version_number"] = approved_version_number

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        id = UUID(d.pop("id"))

        project_id = UUID(d.pop("project_id"))

        equipment_id = UUID(d.pop("equipment_id"))

        organisation_id = UUID(d.pop("organisation_id"))

        item = ModelReadItem(d.pop("item"))

        name = d.pop("name")

        description = d.pop("description")

        def _parse_created_by_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                created_by_id_type_0 = UUID(data)

                return created_by_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        created_by_id = _parse_created_by_id(d.pop("created_by_id"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        updated_at = datetime.datetime.fromisoformat(d.pop("updated_at"))

        n_versions = d.pop("n_versions")

        def _parse_latest_version(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        latest_version = _parse_latest_version(d.pop("latest_version"))

        def _parse_latest_state(
            data: object,
        ) -> ModelReadLatestStateType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                latest_state_type_0 = ModelReadLatestStateType0(data)

                return latest_state_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ModelReadLatestStateType0 | None | Unset, data)

        latest_state = _parse_latest_state(d.pop("latest_state", UNSET))

        def _parse_approved_version_number(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        approved_version_number = _parse_approved_version_number(
            d.pop("approved_version_number", UNSET)
        )

        model_read = cls(
            id=id,
            project_id=project_id,
            equipment_id=equipment_id,
            organisation_id=organisation_id,
            item=item,
            name=name,
            description=description,
            created_by_id=created_by_id,
            created_at=created_at,
            updated_at=updated_at,
            n_versions=n_versions,
            latest_version=latest_version,
            latest_state=latest_state,
            approved_version_number=approved_version_number,
        )

        model_read.additional_properties = d
        return model_read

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
