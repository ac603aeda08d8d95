from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.user_read import UserRead


T = TypeVar("T", bound="SessionRead")


@_attrs_define
class SessionRead:
    """The current browser session. Send ``csrf_token`` as ``X-CSRF-Token`` on state-changing requests.

    Attributes:
        user (UserRead):
        csrf_token (str):
        created_at (datetime.datetime):
        expires_at (datetime.datetime): absolute end of the session
        idle_expires_at (datetime.datetime): end of the session unless it is used before then
    """

    user: UserRead
    csrf_token: str
    created_at: datetime.datetime
    expires_at: datetime.datetime
    idle_expires_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        user = self.user.to_dict()

        csrf_token = self.csrf_token

        created_at = self.created_at.isoformat()

        expires_at = self.expires_at.isoformat()

        idle_expires_at = self.idle_expires_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "user": user,
                "csrf_token": csrf_token,
                "created_at": created_at,
                "expires_at": expires_at,
                "idle_expires_at": idle_expires_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.user_read import UserRead

        d = dict(src_dict)
        user = UserRead.from_dict(d.pop("user"))

        csrf_token = d.pop("csrf_token")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        expires_at = datetime.datetime.fromisoformat(d.pop("expires_at"))

        idle_expires_at = datetime.datetime.fromisoformat(d.pop("idle_expires_at"))

        session_read = cls(
            user=user,
            csrf_token=csrf_token,
            created_at=created_at,
            expires_at=expires_at,
            idle_expires_at=idle_expires_at,
        )

        session_read.additional_properties = d
        return session_read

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
