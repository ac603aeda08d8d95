from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.line_read import LineRead


T = TypeVar("T", bound="LinesRead")


@_attrs_define
class LinesRead:
    """
    Attributes:
        axis (str):
        quantity (str): line_0p or line_rms
        unit (str): e.g. 'N 0-p', 'N m rms'
        speed_rpm (float | None):
        dc_value (float):
        lines (list[LineRead]):
        source_kind (str):
    """

    axis: str
    quantity: str
    unit: str
    speed_rpm: float | None
    dc_value: float
    lines: list[LineRead]
    source_kind: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis

        quantity = self.quantity

        unit = self.unit

        speed_rpm: float | None
        speed_rpm = self.speed_rpm

        dc_value = self.dc_value

        lines = []
        for lines_item_data in self.lines:
            lines_item = lines_item_data.to_dict()
            lines.append(lines_item)

        source_kind = self.source_kind

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axis": axis,
                "quantity": quantity,
                "unit": unit,
                "speed_rpm": speed_rpm,
                "dc_value": dc_value,
                "lines": lines,
                "source_kind": source_kind,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.line_read import LineRead

        d = dict(src_dict)
        axis = d.pop("axis")

        quantity = d.pop("quantity")

        unit = d.pop("unit")

        def _parse_speed_rpm(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm"))

        dc_value = d.pop("dc_value")

        lines = []
        _lines = d.pop("lines")
        for lines_item_data in _lines:
            lines_item = LineRead.from_dict(lines_item_data)

            lines.append(lines_item)

        source_kind = d.pop("source_kind")

        lines_read = cls(
            axis=axis,
            quantity=quantity,
            unit=unit,
            speed_rpm=speed_rpm,
            dc_value=dc_value,
            lines=lines,
            source_kind=source_kind,
        )

        lines_read.additional_properties = d
        return lines_read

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
