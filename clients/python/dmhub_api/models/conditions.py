from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Conditions")


@_attrs_define
class Conditions:
    """Conditions of use (§9.1 ④): the model is valid in these conditions only.

    Attributes:
        speed_min_rpm (float | None | Unset): lowest speed the model covers [rpm]
        speed_max_rpm (float | None | Unset): highest speed the model covers [rpm]
        mode (str | Unset): operating mode (constant speed, slew, …) Default: ''.
        temperature_min_c (float | None | Unset): lowest temperature [°C]
        temperature_max_c (float | None | Unset): highest temperature [°C]
        notes (str | Unset):  Default: ''.
    """

    speed_min_rpm: float | None | Unset = UNSET
    speed_max_rpm: float | None | Unset = UNSET
    mode: str | Unset = ""
    temperature_min_c: float | None | Unset = UNSET
    temperature_max_c: float | None | Unset = UNSET
    notes: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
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

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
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

        conditions = cls(
            speed_min_rpm=speed_min_rpm,
            speed_max_rpm=speed_max_rpm,
            mode=mode,
            temperature_min_c=temperature_min_c,
            temperature_max_c=temperature_max_c,
            notes=notes,
        )

        return conditions
