from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.role import Role

if TYPE_CHECKING:
    from ..models.member_organisation import MemberOrganisation
    from ..models.member_user import MemberUser


T = TypeVar("T", bound="MembershipRead")


@_attrs_define
class MembershipRead:
    """
    Attributes:
        id (UUID):
        project_id (UUID):
        role (Role):
        user (MemberUser):
        organisation (MemberOrganisation | None):
        created_at (datetime.datetime):
    """

    id: UUID
    project_id: UUID
    role: Role
    user: MemberUser
    organisation: MemberOrganisation | None
    created_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.member_organisation import MemberOrganisation

        id = str(self.id)

        project_id = str(self.project_id)

        role = self.role.value

        user = self.user.to_dict()

        organisation: dict[str, Any] | None
        if isinstance(self.organisation, MemberOrganisation):
            organisation = self.organisation.to_dict()
        else:
            organisation = self.organisation

        created_at = self.created_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "project_id": project_id,
                "role": role,
                "user": user,
                "organisation": organisation,
                "created_at": created_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.member_organisation import MemberOrganisation
        from ..models.member_user import MemberUser

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        project_id = UUID(d.pop("project_id"))

        role = Role(d.pop("role"))

        user = MemberUser.from_dict(d.pop("user"))

        def _parse_organisation(data: object) -> MemberOrganisation | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                organisation_type_0 = MemberOrganisation.from_dict(data)

                return organisation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MemberOrganisation | None, data)

        organisation = _parse_organisation(d.pop("organisation"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        membership_read = cls(
            id=id,
            project_id=project_id,
            role=role,
            user=user,
            organisation=organisation,
            created_at=created_at,
        )

        membership_read.additional_properties = d
        return membership_read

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
