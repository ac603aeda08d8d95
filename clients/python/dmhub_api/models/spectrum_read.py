from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="SpectrumRead")


@_attrs_define
class SpectrumRead:
    """
    Attributes:
        axis (str):
        quantity (str):
        unit (str):
        delta_f_hz (float | None):
        freq_hz (list[float]):
        value (list[float | None]): null where the representation does not define it
        speed_rpm (float | None):
        source_kind (str):
    """

    axis: str
    quantity: str
    unit: str
    delta_f_hz: float | None
    freq_hz: list[float]
    value: list[float | None]
    speed_rpm: float | None
    source_kind: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis

        quantity = self.quantity

        unit = self.unit

        delta_f_hz: float | None
        delta_f_hz = self.delta_f_hz

        freq_hz = self.freq_hz

        value = []
        for value_item_data in self.value:
            value_item: float | None
            value_item = value_item_data
            value.append(value_item)

        speed_rpm: float | None
        speed_rpm = self.speed_rpm

        source_kind = self.source_kind

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axis": axis,
                "quantity": quantity,
                "unit": unit,
                "delta_f_hz": delta_f_hz,
                "freq_hz": freq_hz,
                "value": value,
                "speed_rpm": speed_rpm,
                "source_kind": source_kind,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        axis = d.pop("axis")

        quantity = d.pop("quantity")

        unit = d.pop("unit")

        def _parse_delta_f_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz"))

        freq_hz = cast(list[float], d.pop("freq_hz"))

        value = []
        _value = d.pop("value")
        for value_item_data in _value:

            def _parse_value_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            value_item = _parse_value_item(value_item_data)

            value.append(value_item)

        def _parse_speed_rpm(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm"))

        source_kind = d.pop("source_kind")

        spectrum_read = cls(
            axis=axis,
            quantity=quantity,
            unit=unit,
            delta_f_hz=delta_f_hz,
            freq_hz=freq_hz,
            value=value,
            speed_rpm=speed_rpm,
            source_kind=source_kind,
        )

        spectrum_read.additional_properties = d
        return spectrum_read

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
