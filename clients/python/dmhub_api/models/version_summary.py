from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.version_summary_kinds_item import VersionSummaryKindsItem
from ..models.version_summary_state import VersionSummaryState
from ..types import UNSET, Unset

T = TypeVar("T", bound="VersionSummary")


@_attrs_define
class VersionSummary:
    """
    Attributes:
        id (UUID):
        model_id (UUID):
        number (int):
        state (VersionSummaryState): the review state (dmhub.disturbance_models.lifecycle)
        axes (list[str]):
        kinds (list[VersionSummaryKindsItem]):
        content_sha256 (str): SHA-256 of the canonical JSON of the delivered content
        created_by_id (None | UUID):
        created_at (datetime.datetime):
        state_changed_at (datetime.datetime | None | Unset): when the state last changed
        allowed_actions (list[str] | Unset): the review transitions the caller may apply now
    """

    id: UUID
    model_id: UUID
    number: int
    state: VersionSummaryState
    axes: list[str]
    kinds: list[VersionSummaryKindsItem]
    content_sha256: str
    created_by_id: None | UUID
    created_at: datetime.datetime
    state_changed_at: datetime.datetime | None | Unset = UNSET
    allowed_actions: list[str] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        model_id = str(self.model_id)

        number = self.number

        state = self.state.value

        axes = self.axes

        kinds = []
        for kinds_item_data in self.kinds:
            kinds_item = kinds_item_data.value
            kinds.append(kinds_item)

        content_sha256 = self.content_sha256

        created_by_id: None | str
        if isinstance(self.created_by_id, UUID):
            created_by_id = str(self.created_by_id)
        else:
            created_by_id = self.created_by_id

        created_at = self.created_at.isoformat()

        state_changed_at: None | str | Unset
        if isinstance(self.state_changed_at, Unset):
            state_changed_at = UNSET
        elif isinstance(self.state_changed_at, datetime.datetime):
            state_changed_at = self.state_changed_at.isoformat()
        else:
            state_changed_at = self.state_changed_at

        allowed_actions: list[str] | Unset = UNSET
        if not isinstance(self.allowed_actions, Unset):
            allowed_actions = self.allowed_actions

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "model_id": model_id,
                "number": number,
                "state": state,
                "axes": axes,
                "kinds": kinds,
                "content_sha256": content_sha256,
                "created_by_id": created_by_id,
                "created_at": created_at,
            }
        )
        if state_changed_at is not UNSET:
            field_dict["state_changed_at"] = state_changed_at
        if allowed_actions is not UNSET:
            field_dict["allowed_actions"] = allowed_actions

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        id = UUID(d.pop("id"))

        model_id = UUID(d.pop("model_id"))

        number = d.pop("number")

        state = VersionSummaryState(d.pop("state"))

        axes = cast(list[str], d.pop("axes"))

        kinds = []
        _kinds = d.pop("kinds")
        for kinds_item_data in _kinds:
            kinds_item = VersionSummaryKindsItem(kinds_item_data)

            kinds.append(kinds_item)

        content_sha256 = d.pop("content_sha256")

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

        def _parse_state_changed_at(data: object) -> datetime.datetime | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                state_changed_at_type_0 = datetime.datetime.fromisoformat(data)

                return state_changed_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None | Unset, data)

        state_changed_at = _parse_state_changed_at(d.pop("state_changed_at", UNSET))

        allowed_actions = cast(list[str], d.pop("allowed_actions", UNSET))

        version_summary = cls(
            id=id,
            model_id=model_id,
            number=number,
            state=state,
            axes=axes,
            kinds=kinds,
            content_sha256=content_sha256,
            created_by_id=created_by_id,
            created_at=created_at,
            state_changed_at=state_changed_at,
            allowed_actions=allowed_actions,
        )

        version_summary.additional_properties = d
        return version_summary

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
