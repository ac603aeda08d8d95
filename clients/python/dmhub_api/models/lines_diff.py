from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.diff_line_read import DiffLineRead
    from ..models.line_change import LineChange


T = TypeVar("T", bound="LinesDiff")


@_attrs_define
class LinesDiff:
    """Lines matched by frequency (|Δf| ≤ 1e-9·max(1, f)); a matched line whose amplitude or label
    changed is ``changed``.

        Attributes:
            added (list[DiffLineRead]):
            removed (list[DiffLineRead]):
            changed (list[LineChange]):
            n_unchanged (int):
    """

    added: list[DiffLineRead]
    removed: list[DiffLineRead]
    changed: list[LineChange]
    n_unchanged: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        added = []
        for added_item_data in self.added:
            added_item = added_item_data.to_dict()
            added.append(added_item)

        removed = []
        for removed_item_data in self.removed:
            removed_item = removed_item_data.to_dict()
            removed.append(removed_item)

        changed = []
        for changed_item_data in self.changed:
            changed_item = changed_item_data.to_dict()
            changed.append(changed_item)

        n_unchanged = self.n_unchanged

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "added": added,
                "removed": removed,
                "changed": changed,
                "n_unchanged": n_unchanged,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.diff_line_read import DiffLineRead
        from ..models.line_change import LineChange

        d = dict(src_dict)
        added = []
        _added = d.pop("added")
        for added_item_data in _added:
            added_item = DiffLineRead.from_dict(added_item_data)

            added.append(added_item)

        removed = []
        _removed = d.pop("removed")
        for removed_item_data in _removed:
            removed_item = DiffLineRead.from_dict(removed_item_data)

            removed.append(removed_item)

        changed = []
        _changed = d.pop("changed")
        for changed_item_data in _changed:
            changed_item = LineChange.from_dict(changed_item_data)

            changed.append(changed_item)

        n_unchanged = d.pop("n_unchanged")

        lines_diff = cls(
            added=added,
            removed=removed,
            changed=changed,
            n_unchanged=n_unchanged,
        )

        lines_diff.additional_properties = d
        return lines_diff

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
