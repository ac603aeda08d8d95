from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.axis_diff_status import AxisDiffStatus
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.field_change import FieldChange
    from ..models.lines_diff import LinesDiff


T = TypeVar("T", bound="AxisDiff")


@_attrs_define
class AxisDiff:
    """
    Attributes:
        axis (str):
        status (AxisDiffStatus):
        kind_old (None | str):
        kind_new (None | str):
        fields (list[FieldChange]): scalar fields that differ (unit, form, amplitude_meaning …)
        changed_arrays (list[str]): list or object fields that differ, other than the line table (values, phase_rad …)
        lines (LinesDiff | None): line tables (line spectra, sine series); null otherwise
        unit (None | str | Unset): unit of the line amplitudes with their meaning (the newer version's), e.g. 'N m 0-p
            (worst window)'; null without a line table
    """

    axis: str
    status: AxisDiffStatus
    kind_old: None | str
    kind_new: None | str
    fields: list[FieldChange]
    changed_arrays: list[str]
    lines: LinesDiff | None
    unit: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.lines_diff import LinesDiff

        axis = self.axis

        status = self.status.value

        kind_old: None | str
        kind_old = self.kind_old

        kind_new: None | str
        kind_new = self.kind_new

        fields = []
        for fields_item_data in self.fields:
            fields_item = fields_item_data.to_dict()
            fields.append(fields_item)

        changed_arrays = self.changed_arrays

        lines: dict[str, Any] | None
        if isinstance(self.lines, LinesDiff):
            lines = self.lines.to_dict()
        else:
            lines = self.lines

        unit: None | str | Unset
        if isinstance(self.unit, Unset):
            unit = UNSET
        else:
            unit = self.unit

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axis": axis,
                "status": status,
                "kind_old": kind_old,
                "kind_new": kind_new,
                "fields": fields,
                "changed_arrays": changed_arrays,
                "lines": lines,
            }
        )
        if unit is not UNSET:
            field_dict["unit"] = unit

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.field_change import FieldChange
        from ..models.lines_diff import LinesDiff

        d = dict(src_dict)
        axis = d.pop("axis")

        status = AxisDiffStatus(d.pop("status"))

        def _parse_kind_old(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        kind_old = _parse_kind_old(d.pop("kind_old"))

        def _parse_kind_new(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        kind_new = _parse_kind_new(d.pop("kind_new"))

        fields = []
        _fields = d.pop("fields")
        for fields_item_data in _fields:
            fields_item = FieldChange.from_dict(fields_item_data)

            fields.append(fields_item)

        changed_arrays = cast(list[str], d.pop("changed_arrays"))

        def _parse_lines(data: object) -> LinesDiff | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                lines_type_0 = LinesDiff.from_dict(data)

                return lines_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LinesDiff | None, data)

        lines = _parse_lines(d.pop("lines"))

        def _parse_unit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        unit = _parse_unit(d.pop("unit", UNSET))

        axis_diff = cls(
            axis=axis,
            status=status,
            kind_old=kind_old,
            kind_new=kind_new,
            fields=fields,
            changed_arrays=changed_arrays,
            lines=lines,
            unit=unit,
        )

        axis_diff.additional_properties = d
        return axis_diff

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
