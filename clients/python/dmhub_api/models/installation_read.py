from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.resolved_version import ResolvedVersion


T = TypeVar("T", bound="InstallationRead")


@_attrs_define
class InstallationRead:
    """
    Attributes:
        id (UUID):
        label (str):
        group (str):
        model_id (UUID):
        model_name (str):
        equipment_id (UUID):
        model_version_id (None | UUID): the version chosen; null: the approved one
        version (None | ResolvedVersion): the version the analysis would use now; null when the model has no approved
            version
        position_m (list[float]):
        rotation (list[list[float]]):
        description (str):
        created_at (datetime.datetime):
        updated_at (datetime.datetime):
    """

    id: UUID
    label: str
    group: str
    model_id: UUID
    model_name: str
    equipment_id: UUID
    model_version_id: None | UUID
    version: None | ResolvedVersion
    position_m: list[float]
    rotation: list[list[float]]
    description: str
    created_at: datetime.datetime
    updated_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.resolved_version import ResolvedVersion

        id = str(self.id)

        label = self.label

        group = self.group

        model_id = str(self.model_id)

        model_name = self.model_name

        equipment_id = str(self.equipment_id)

        model_version_id: None | str
        if isinstance(self.model_version_id, UUID):
            model_version_id = str(self.model_version_id)
        else:
            model_version_id = self.model_version_id

        version: dict[str, Any] | None
        if isinstance(self.version, ResolvedVersion):
            version = self.version.to_dict()
        else:
            version = self.version

        position_m = self.position_m

        rotation = []
        for rotation_item_data in self.rotation:
            rotation_item = rotation_item_data

            rotation.append(rotation_item)

        description = self.description

        created_at = self.created_at.isoformat()

        updated_at = self.updated_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "label": label,
                "group": group,
                "model_id": model_id,
                "model_name": model_name,
                "equipment_id": equipment_id,
                "model_version_id": model_version_id,
                "version": version,
                "position_m": position_m,
                "rotation": rotation,
                "description": description,
                "created_at": created_at,
                "updated_at": updated_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.resolved_version import ResolvedVersion

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        label = d.pop("label")

        group = d.pop("group")

        model_id = UUID(d.pop("model_id"))

        model_name = d.pop("model_name")

        equipment_id = UUID(d.pop("equipment_id"))

        def _parse_model_version_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                model_version_id_type_0 = UUID(data)

                return model_version_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        model_version_id = _parse_model_version_id(d.pop("model_version_id"))

        def _parse_version(data: object) -> None | ResolvedVersion:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                version_type_0 = ResolvedVersion.from_dict(data)

                return version_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ResolvedVersion, data)

        version = _parse_version(d.pop("version"))

        position_m = cast(list[float], d.pop("position_m"))

        rotation = []
        _rotation = d.pop("rotation")
        for rotation_item_data in _rotation:
            rotation_item = cast(list[float], rotation_item_data)

            rotation.append(rotation_item)

        description = d.pop("description")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        updated_at = datetime.datetime.fromisoformat(d.pop("updated_at"))

        installation_read = cls(
            id=id,
            label=label,
            group=group,
            model_id=model_id,
            model_name=model_name,
            equipment_id=equipment_id,
            model_version_id=model_version_id,
            version=version,
            position_m=position_m,
            rotation=rotation,
            description=description,
            created_at=created_at,
            updated_at=updated_at,
        )

        installation_read.additional_properties = d
        return installation_read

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
