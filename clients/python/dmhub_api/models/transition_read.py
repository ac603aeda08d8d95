from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.transition_read_details import TransitionReadDetails
    from ..models.user_ref import UserRef


T = TypeVar("T", bound="TransitionRead")


@_attrs_define
class TransitionRead:
    """
    Attributes:
        id (UUID):
        version_id (UUID):
        action (str): the action, or supersede (the system, when another version is approved)
        from_state (str):
        to_state (str):
        reason (str):
        details (TransitionReadDetails): e.g. supersedes (ids) on approve, superseded_by on supersede
        actor (None | UserRef): who decided (null: the system or a deleted account)
        created_at (datetime.datetime):
    """

    id: UUID
    version_id: UUID
    action: str
    from_state: str
    to_state: str
    reason: str
    details: TransitionReadDetails
    actor: None | UserRef
    created_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.user_ref import UserRef

        id = str(self.id)

        version_id = str(self.version_id)

        action = self.action

        from_state = self.from_state

        to_state = self.to_state

        reason = self.reason

        details = self.details.to_dict()

        actor: dict[str, Any] | None
        if isinstance(self.actor, UserRef):
            actor = self.actor.to_dict()
        else:
            actor = self.actor

        created_at = self.created_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "version_id": version_id,
                "action": action,
                "from_state": from_state,
                "to_state": to_state,
                "reason": reason,
                "details": details,
                "actor": actor,
                "created_at": created_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.transition_read_details import TransitionReadDetails
        from ..models.user_ref import UserRef

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        version_id = UUID(d.pop("version_id"))

        action = d.pop("action")

        from_state = d.pop("from_state")

        to_state = d.pop("to_state")

        reason = d.pop("reason")

        details = TransitionReadDetails.from_dict(d.pop("details"))

        def _parse_actor(data: object) -> None | UserRef:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                actor_type_0 = UserRef.from_dict(data)

                return actor_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UserRef, data)

        actor = _parse_actor(d.pop("actor"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        transition_read = cls(
            id=id,
            version_id=version_id,
            action=action,
            from_state=from_state,
            to_state=to_state,
            reason=reason,
            details=details,
            actor=actor,
            created_at=created_at,
        )

        transition_read.additional_properties = d
        return transition_read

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
