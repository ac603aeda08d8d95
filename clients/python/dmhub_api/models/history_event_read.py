from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.history_event_read_details import HistoryEventReadDetails
    from ..models.user_ref import UserRef


T = TypeVar("T", bound="HistoryEventRead")


@_attrs_define
class HistoryEventRead:
    """
    Attributes:
        at (datetime.datetime):
        event (str): model_created, version_created, document_edited, attachment_<verb>, a transition action (submit,
            start_review, approve, request_changes, withdraw, supersede), comment, reply, thread_resolved
        version_number (int | None):
        actor (None | UserRef):
        details (HistoryEventReadDetails):
    """

    at: datetime.datetime
    event: str
    version_number: int | None
    actor: None | UserRef
    details: HistoryEventReadDetails
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.user_ref import UserRef

        at = self.at.isoformat()

        event = self.event

        version_number: int | None
        version_number = self.version_number

        actor: dict[str, Any] | None
        if isinstance(self.actor, UserRef):
            actor = self.actor.to_dict()
        else:
            actor = self.actor

        details = self.details.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "at": at,
                "event": event,
                "version_number": version_number,
                "actor": actor,
                "details": details,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.history_event_read_details import HistoryEventReadDetails
        from ..models.user_ref import UserRef

        d = dict(src_dict)
        at = datetime.datetime.fromisoformat(d.pop("at"))

        event = d.pop("event")

        def _parse_version_number(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        version_number = _parse_version_number(d.pop("version_number"))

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

        details = HistoryEventReadDetails.from_dict(d.pop("details"))

        history_event_read = cls(
            at=at,
            event=event,
            version_number=version_number,
            actor=actor,
            details=details,
        )

        history_event_read.additional_properties = d
        return history_event_read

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
