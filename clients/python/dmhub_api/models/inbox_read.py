from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.inbox_item import InboxItem


T = TypeVar("T", bound="InboxRead")


@_attrs_define
class InboxRead:
    """
    Attributes:
        awaiting_review (list[InboxItem]): submitted and in review (reviewers)
        sent_back (list[InboxItem]): changes requested and not yet continued in a newer version (the supplier's
            organisation)
        submitted (list[InboxItem]): the supplier organisation's versions waiting for a decision
    """

    awaiting_review: list[InboxItem]
    sent_back: list[InboxItem]
    submitted: list[InboxItem]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        awaiting_review = []
        for awaiting_review_item_data in self.awaiting_review:
            awaiting_review_item = awaiting_review_item_data.to_dict()
            awaiting_review.append(awaiting_review_item)

        sent_back = []
        for sent_back_item_data in self.sent_back:
            sent_back_item = sent_back_item_data.to_dict()
            sent_back.append(sent_back_item)

        submitted = []
        for submitted_item_data in self.submitted:
            submitted_item = submitted_item_data.to_dict()
            submitted.append(submitted_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "awaiting_review": awaiting_review,
                "sent_back": sent_back,
                "submitted": submitted,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.inbox_item import InboxItem

        d = dict(src_dict)
        awaiting_review = []
        _awaiting_review = d.pop("awaiting_review")
        for awaiting_review_item_data in _awaiting_review:
            awaiting_review_item = InboxItem.from_dict(awaiting_review_item_data)

            awaiting_review.append(awaiting_review_item)

        sent_back = []
        _sent_back = d.pop("sent_back")
        for sent_back_item_data in _sent_back:
            sent_back_item = InboxItem.from_dict(sent_back_item_data)

            sent_back.append(sent_back_item)

        submitted = []
        _submitted = d.pop("submitted")
        for submitted_item_data in _submitted:
            submitted_item = InboxItem.from_dict(submitted_item_data)

            submitted.append(submitted_item)

        inbox_read = cls(
            awaiting_review=awaiting_review,
            sent_back=sent_back,
            submitted=submitted,
        )

        inbox_read.additional_properties = d
        return inbox_read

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
