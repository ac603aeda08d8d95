from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.my_membership import MyMembership


T = TypeVar("T", bound="MeRead")


@_attrs_define
class MeRead:
    """
    Attributes:
        id (UUID):
        email (str):
        display_name (str):
        is_site_admin (bool):
        is_active (bool):
        created_at (datetime.datetime):
        memberships (list[MyMembership]):
    """

    id: UUID
    email: str
    display_name: str
    is_site_admin: bool
    is_active: bool
    created_at: datetime.datetime
    memberships: list[MyMembership]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        email = self.email

        display_name = self.display_name

        is_site_admin = self.is_site_admin

        is_active = self.is_active

        created_at = self.created_at.isoformat()

        memberships = []
        for memberships_item_data in self.memberships:
            memberships_item = memberships_item_data.to_dict()
            memberships.append(memberships_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "email": email,
                "display_name": display_name,
                "is_site_admin": is_site_admin,
                "is_active": is_active,
                "created_at": created_at,
                "memberships": memberships,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.my_membership import MyMembership

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        email = d.pop("email")

        display_name = d.pop("display_name")

        is_site_admin = d.pop("is_site_admin")

        is_active = d.pop("is_active")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        memberships = []
        _memberships = d.pop("memberships")
        for memberships_item_data in _memberships:
            memberships_item = MyMembership.from_dict(memberships_item_data)

            memberships.append(memberships_item)

        me_read = cls(
            id=id,
            email=email,
            display_name=display_name,
            is_site_admin=is_site_admin,
            is_active=is_active,
            created_at=created_at,
            memberships=memberships,
        )

        me_read.additional_properties = d
        return me_read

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
