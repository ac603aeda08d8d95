from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="JoinRead")


@_attrs_define
class JoinRead:
    """
    Attributes:
        freq_hz (float):
        gap_hz (float):
        left_limit (float):
        right_limit (float):
        relative_jump (float):
        owner (str):
    """

    freq_hz: float
    gap_hz: float
    left_limit: float
    right_limit: float
    relative_jump: float
    owner: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        freq_hz = self.freq_hz

        gap_hz = self.gap_hz

        left_limit = self.left_limit

        right_limit = self.right_limit

        relative_jump = self.relative_jump

        owner = self.owner

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "freq_hz": freq_hz,
                "gap_hz": gap_hz,
                "left_limit": left_limit,
                "right_limit": right_limit,
                "relative_jump": relative_jump,
                "owner": owner,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        freq_hz = d.pop("freq_hz")

        gap_hz = d.pop("gap_hz")

        left_limit = d.pop("left_limit")

        right_limit = d.pop("right_limit")

        relative_jump = d.pop("relative_jump")

        owner = d.pop("owner")

        join_read = cls(
            freq_hz=freq_hz,
            gap_hz=gap_hz,
            left_limit=left_limit,
            right_limit=right_limit,
            relative_jump=relative_jump,
            owner=owner,
        )

        join_read.additional_properties = d
        return join_read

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
