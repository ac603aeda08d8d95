from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.role import Role

T = TypeVar("T", bound="ProjectRead")


@_attrs_define
class ProjectRead:
    """
    Attributes:
        id (UUID):
        name (str):
        description (str):
        created_at (datetime.datetime):
        my_role (None | Role): the caller's role; none for a site administrator who is not a member
        my_organisation_id (None | UUID):
    """

    id: UUID
    name: str
    description: str
    created_at: datetime.datetime
    my_role: None | Role
    my_organisation_id: None | UUID
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        name = self.name

        description = self.description

        created_at = self.created_at.isoformat()

        my_role: None | str
        if isinstance(self.my_role, Role):
            my_role = self.my_role.value
        else:
            my_role = self.my_role

        my_organisation_id: None | str
        if isinstance(self.my_organisation_id, UUID):
            my_organisation_id = str(self.my_organisation_id)
        else:
            my_organisation_id = self.my_organisation_id

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "name": name,
                "description": description,
                "created_at": created_at,
                "my_role": my_role,
                "my_organisation_id": my_organisation_id,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        id = UUID(d.pop("id"))

        name = d.pop("name")

        description = d.pop("description")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        def _parse_my_role(data: object) -> None | Role:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                my_role_type_0 = Role(data)

                return my_role_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Role, data)

        my_role = _parse_my_role(d.pop("my_role"))

        def _parse_my_organisation_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                my_organisation_id_type_0 = UUID(data)

                return my_organisation_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        my_organisation_id = _parse_my_organisation_id(d.pop("my_organisation_id"))

        project_read = cls(
            id=id,
            name=name,
            description=description,
            created_at=created_at,
            my_role=my_role,
            my_organisation_id=my_organisation_id,
        )

        project_read.additional_properties = d
        return project_read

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
