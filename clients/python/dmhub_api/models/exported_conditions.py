from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.exported_conditions_units_type_0 import ExportedConditionsUnitsType0


T = TypeVar("T", bound="ExportedConditions")


@_attrs_define
class ExportedConditions:
    """The conditions as exported: the stored fields (rpm, °C) plus the derived ``speed_*_rad_s`` and
    ``units``. Stored are the rpm values when given (exact), else the rad/s ones converted.

        Attributes:
            speed_min_rpm (float | None | Unset): lowest speed the model covers [rpm]
            speed_max_rpm (float | None | Unset): highest speed the model covers [rpm]
            mode (str | Unset): operating mode (constant speed, slew, …) Default: ''.
            temperature_min_c (float | None | Unset): lowest temperature [°C]
            temperature_max_c (float | None | Unset): highest temperature [°C]
            notes (str | Unset):  Default: ''.
            speed_min_rad_s (float | None | Unset): lowest speed [rad/s] (derived)
            speed_max_rad_s (float | None | Unset): highest speed [rad/s] (derived)
            units (ExportedConditionsUnitsType0 | None | Unset): derived: the unit of every field
    """

    speed_min_rpm: float | None | Unset = UNSET
    speed_max_rpm: float | None | Unset = UNSET
    mode: str | Unset = ""
    temperature_min_c: float | None | Unset = UNSET
    temperature_max_c: float | None | Unset = UNSET
    notes: str | Unset = ""
    speed_min_rad_s: float | None | Unset = UNSET
    speed_max_rad_s: float | None | Unset = UNSET
    units: ExportedConditionsUnitsType0 | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.exported_conditions_units_type_0 import (
            ExportedConditionsUnitsType0,
        )

        speed_min_rpm: float | None | Unset
        if isinstance(self.speed_min_rpm, Unset):
            speed_min_rpm = UNSET
        else:
            speed_min_rpm = self.speed_min_rpm

        speed_max_rpm: float | None | Unset
        if isinstance(self.speed_max_rpm, Unset):
            speed_max_rpm = UNSET
        else:
            speed_max_rpm = self.speed_max_rpm

        mode = self.mode

        temperature_min_c: float | None | Unset
        if isinstance(self.temperature_min_c, Unset):
            temperature_min_c = UNSET
        else:
            temperature_min_c = self.temperature_min_c

        temperature_max_c: float | None | Unset
        if isinstance(self.temperature_max_c, Unset):
            temperature_max_c = UNSET
        else:
            temperature_max_c = self.temperature_max_c

        notes = self.notes

        speed_min_rad_s: float | None | Unset
        if isinstance(self.speed_min_rad_s, Unset):
            speed_min_rad_s = UNSET
        else:
            speed_min_rad_s = self.speed_min_rad_s

        speed_max_rad_s: float | None | Unset
        if isinstance(self.speed_max_rad_s, Unset):
            speed_max_rad_s = UNSET
        else:
            speed_max_rad_s = self.speed_max_rad_s

        units: dict[str, Any] | None | Unset
        if isinstance(self.units, Unset):
            units = UNSET
        elif isinstance(self.units, ExportedConditionsUnitsType0):
            units = self.units.to_dict()
        else:
            units = self.units

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if speed_min_rpm is not UNSET:
            field_dict["speed_min_rpm"] = speed_min_rpm
        if speed_max_rpm is not UNSET:
            field_dict["speed_max_rpm"] = speed_max_rpm
        if mode is not UNSET:
            field_dict["mode"] = mode
        if temperature_min_c is not UNSET:
            field_dict["temperature_min_c"] = temperature_min_c
        if temperature_max_c is not UNSET:
            field_dict["temperature_max_c"] = temperature_max_c
        if notes is not UNSET:
            field_dict["notes"] = notes
        if speed_min_rad_s is not UNSET:
            field_dict["speed_min_rad_s"] = speed_min_rad_s
        if speed_max_rad_s is not UNSET:
            field_dict["speed_max_rad_s"] = speed_max_rad_s
        if units is not UNSET:
            field_dict["units"] = units

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.exported_conditions_units_type_0 import (
            ExportedConditionsUnitsType0,
        )

        d = dict(src_dict)

        def _parse_speed_min_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_min_rpm = _parse_speed_min_rpm(d.pop("speed_min_rpm", UNSET))

        def _parse_speed_max_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_max_rpm = _parse_speed_max_rpm(d.pop("speed_max_rpm", UNSET))

        mode = d.pop("mode", UNSET)

        def _parse_temperature_min_c(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        temperature_min_c = _parse_temperature_min_c(d.pop("temperature_min_c", UNSET))

        def _parse_temperature_max_c(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        temperature_max_c = _parse_temperature_max_c(d.pop("temperature_max_c", UNSET))

        notes = d.pop("notes", UNSET)

        def _parse_speed_min_rad_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_min_rad_s = _parse_speed_min_rad_s(d.pop("speed_min_rad_s", UNSET))

        def _parse_speed_max_rad_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_max_rad_s = _parse_speed_max_rad_s(d.pop("speed_max_rad_s", UNSET))

        def _parse_units(data: object) -> ExportedConditionsUnitsType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                units_type_0 = ExportedConditionsUnitsType0.from_dict(data)

                return units_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ExportedConditionsUnitsType0 | None | Unset, data)

        units = _parse_units(d.pop("units", UNSET))

        exported_conditions = cls(
            speed_min_rpm=speed_min_rpm,
            speed_max_rpm=speed_max_rpm,
            mode=mode,
            temperature_min_c=temperature_min_c,
            temperature_max_c=temperature_max_c,
            notes=notes,
            speed_min_rad_s=speed_min_rad_s,
            speed_max_rad_s=speed_max_rad_s,
            units=units,
        )

        return exported_conditions
