from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.audit_event_read_details import AuditEventReadDetails


T = TypeVar("T", bound="AuditEventRead")


@_attrs_define
class AuditEventRead:
    """
    Attributes:
        id (UUID):
        occurred_at (datetime.datetime):
        actor_user_id (None | UUID):
        actor_email (None | str):
        auth_method (None | str): session, token, cli, or none (e.g. a failed sign-in)
        token_id (None | UUID):
        action (str):
        object_type (None | str):
        object_id (None | str):
        project_id (None | UUID):
        client_ip (None | str):
        user_agent (None | str):
        details (AuditEventReadDetails):
    """

    id: UUID
    occurred_at: datetime.datetime
    actor_user_id: None | UUID
    actor_email: None | str
    auth_method: None | str
    token_id: None | UUID
    action: str
    object_type: None | str
    object_id: None | str
    project_id: None | UUID
    client_ip: None | str
    user_agent: None | str
    details: AuditEventReadDetails
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        occurred_at = self.occurred_at.isoformat()

        actor_user_id: None | str
        if isinstance(self.actor_user_id, UUID):
            actor_user_id = str(self.actor_user_id)
        else:
            actor_user_id = self.actor_user_id

        actor_email: None | str
        actor_email = self.actor_email

        auth_method: None | str
        auth_method = self.auth_method

        token_id: None | str
        if isinstance(self.token_id, UUID):
            token_id = str(self.token_id)
        else:
            token_id = self.token_id

        action = self.action

        object_type: None | str
        object_type = self.object_type

        object_id: None | str
        object_id = self.object_id

        project_id: None | str
        if isinstance(self.project_id, UUID):
            project_id = str(self.project_id)
        else:
            project_id = self.project_id

        client_ip: None | str
        client_ip = self.client_ip

        user_agent: None | str
        user_agent = self.user_agent

        details = self.details.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "occurred_at": occurred_at,
                "actor_user_id": actor_user_id,
                "actor_email": actor_email,
                "auth_method": auth_method,
                "token_id": token_id,
                "action": action,
                "object_type": object_type,
                "object_id": object_id,
                "project_id": project_id,
                "client_ip": client_ip,
                "user_agent": user_agent,
                "details": details,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.audit_event_read_details import AuditEventReadDetails

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        occurred_at = datetime.datetime.fromisoformat(d.pop("occurred_at"))

        def _parse_actor_user_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                actor_user_id_type_0 = UUID(data)

                return actor_user_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        actor_user_id = _parse_actor_user_id(d.pop("actor_user_id"))

        def _parse_actor_email(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        actor_email = _parse_actor_email(d.pop("actor_email"))

        def _parse_auth_method(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        auth_method = _parse_auth_method(d.pop("auth_method"))

        def _parse_token_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                token_id_type_0 = UUID(data)

                return token_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        token_id = _parse_token_id(d.pop("token_id"))

        action = d.pop("action")

        def _parse_object_type(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        object_type = _parse_object_type(d.pop("object_type"))

        def _parse_object_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        object_id = _parse_object_id(d.pop("object_id"))

        def _parse_project_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                project_id_type_0 = UUID(data)

                return project_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        project_id = _parse_project_id(d.pop("project_id"))

        def _parse_client_ip(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        client_ip = _parse_client_ip(d.pop("client_ip"))

        def _parse_user_agent(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        user_agent = _parse_user_agent(d.pop("user_agent"))

        details = AuditEventReadDetails.from_dict(d.pop("details"))

        audit_event_read = cls(
            id=id,
            occurred_at=occurred_at,
            actor_user_id=actor_user_id,
            actor_email=actor_email,
            auth_method=auth_method,
            token_id=token_id,
            action=action,
            object_type=object_type,
            object_id=object_id,
            project_id=project_id,
            client_ip=client_ip,
            user_agent=user_agent,
            details=details,
        )

        audit_event_read.additional_properties = d
        return audit_event_read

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
