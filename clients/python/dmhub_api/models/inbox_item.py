from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="InboxItem")


@_attrs_define
class InboxItem:
    """
    Attributes:
        model_id (UUID):
        model_name (str):
        item (str):
        equipment_id (UUID):
        equipment_name (str):
        version_id (UUID):
        number (int):
        state (str):
        state_changed_at (datetime.datetime | None):
        open_threads (int): comment threads not resolved yet
    """

    model_id: UUID
    model_name: str
    item: str
    equipment_id: UUID
    equipment_name: str
    version_id: UUID
    number: int
    state: str
    state_changed_at: datetime.datetime | None
    open_threads: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        model_id = str(self.model_id)

        model_name = self.model_name

        item = self.item

        equipment_id = str(self.equipment_id)

        equipment_name = self.equipment_name

        version_id = str(self.version_id)

        number = self.number

        state = self.state

        state_changed_at: None | str
        if isinstance(self.state_changed_at, datetime.datetime):
            state_changed_at = self.state_changed_at.isoformat()
        else:
            state_changed_at = self.state_changed_at

        open_threads = self.open_threads

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "model_id": model_id,
                "model_name": model_name,
                "item": item,
                "equipment_id": equipment_id,
                "equipment_name": equipment_name,
                "version_id": version_id,
                "number": number,
                "state": state,
                "state_changed_at": state_changed_at,
                "open_threads": open_threads,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        model_id = UUID(d.pop("model_id"))

        model_name = d.pop("model_name")

        item = d.pop("item")

        equipment_id = UUID(d.pop("equipment_id"))

        equipment_name = d.pop("equipment_name")

        version_id = UUID(d.pop("version_id"))

        number = d.pop("number")

        state = d.pop("state")

        def _parse_state_changed_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                state_changed_at_type_0 = datetime.datetime.fromisoformat(data)

                return state_changed_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        state_changed_at = _parse_state_changed_at(d.pop("state_changed_at"))

        open_threads = d.pop("open_threads")

        inbox_item = cls(
            model_id=model_id,
            model_name=model_name,
            item=item,
            equipment_id=equipment_id,
            equipment_name=equipment_name,
            version_id=version_id,
            number=number,
            state=state,
            state_changed_at=state_changed_at,
            open_threads=open_threads,
        )

        inbox_item.additional_properties = d
        return inbox_item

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
