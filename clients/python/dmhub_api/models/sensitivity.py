from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.sensitivity_axis import SensitivityAxis
from ..models.sensitivity_unit import SensitivityUnit

T = TypeVar("T", bound="Sensitivity")


@_attrs_define
class Sensitivity:
    """
    Attributes:
        sensor (str): sensor name, e.g. S1
        axis (SensitivityAxis):
        value (float): finite and non-zero; the sign is the sensor's polarity (e.g. -7.8 pC/N for a piezo sensor whose
            charge is negative under a positive force)
        unit (SensitivityUnit):
    """

    sensor: str
    axis: SensitivityAxis
    value: float
    unit: SensitivityUnit

    def to_dict(self) -> dict[str, Any]:
        sensor = self.sensor

        axis = self.axis.value

        value = self.value

        unit = self.unit.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "sensor": sensor,
                "axis": axis,
                "value": value,
                "unit": unit,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        sensor = d.pop("sensor")

        axis = SensitivityAxis(d.pop("axis"))

        value = d.pop("value")

        unit = SensitivityUnit(d.pop("unit"))

        sensitivity = cls(
            sensor=sensor,
            axis=axis,
            value=value,
            unit=unit,
        )

        return sensitivity
