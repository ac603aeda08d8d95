from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.operating_condition_direction_type_0 import (
    OperatingConditionDirectionType0,
)
from ..models.operating_condition_environment_phase import (
    OperatingConditionEnvironmentPhase,
)
from ..models.operating_condition_mode import OperatingConditionMode
from ..types import UNSET, Unset

T = TypeVar("T", bound="OperatingCondition")


@_attrs_define
class OperatingCondition:
    """What the device was doing. Speeds in rpm at the API, rad/s inside.

    Attributes:
        speed_rpm (float | None | Unset): constant speed [rpm]; sign gives the direction
        direction (None | OperatingConditionDirectionType0 | Unset):
        mode (OperatingConditionMode | Unset):  Default: OperatingConditionMode.OPERATING.
        pulse_width_ms (float | None | Unset):
        pulse_rate_hz (float | None | Unset):
        drive_power_w (float | None | Unset):
        temperature_c (float | None | Unset):
        environment_phase (OperatingConditionEnvironmentPhase | Unset):  Default:
            OperatingConditionEnvironmentPhase.INITIAL.
    """

    speed_rpm: float | None | Unset = UNSET
    direction: None | OperatingConditionDirectionType0 | Unset = UNSET
    mode: OperatingConditionMode | Unset = OperatingConditionMode.OPERATING
    pulse_width_ms: float | None | Unset = UNSET
    pulse_rate_hz: float | None | Unset = UNSET
    drive_power_w: float | None | Unset = UNSET
    temperature_c: float | None | Unset = UNSET
    environment_phase: OperatingConditionEnvironmentPhase | Unset = (
        OperatingConditionEnvironmentPhase.INITIAL
    )

    def to_dict(self) -> dict[str, Any]:
        speed_rpm: float | None | Unset
        if isinstance(self.speed_rpm, Unset):
            speed_rpm = UNSET
        else:
            speed_rpm = self.speed_rpm

        direction: None | str | Unset
        if isinstance(self.direction, Unset):
            direction = UNSET
        elif isinstance(self.direction, OperatingConditionDirectionType0):
            direction = self.direction.value
        else:
            direction = self.direction

        mode: str | Unset = UNSET
        if not isinstance(self.mode, Unset):
            mode = self.mode.value

        pulse_width_ms: float | None | Unset
        if isinstance(self.pulse_width_ms, Unset):
            pulse_width_ms = UNSET
        else:
            pulse_width_ms = self.pulse_width_ms

        pulse_rate_hz: float | None | Unset
        if isinstance(self.pulse_rate_hz, Unset):
            pulse_rate_hz = UNSET
        else:
            pulse_rate_hz = self.pulse_rate_hz

        drive_power_w: float | None | Unset
        if isinstance(self.drive_power_w, Unset):
            drive_power_w = UNSET
        else:
            drive_power_w = self.drive_power_w

        temperature_c: float | None | Unset
        if isinstance(self.temperature_c, Unset):
            temperature_c = UNSET
        else:
            temperature_c = self.temperature_c

        environment_phase: str | Unset = UNSET
        if not isinstance(self.environment_phase, Unset):
            environment_phase = self.environment_phase.value

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if speed_rpm is not UNSET:
            field_dict["speed_rpm"] = speed_rpm
        if direction is not UNSET:
            field_dict["direction"] = direction
        if mode is not UNSET:
            field_dict["mode"] = mode
        if pulse_width_ms is not UNSET:
            field_dict["pulse_width_ms"] = pulse_width_ms
        if pulse_rate_hz is not UNSET:
            field_dict["pulse_rate_hz"] = pulse_rate_hz
        if drive_power_w is not UNSET:
            field_dict["drive_power_w"] = drive_power_w
        if temperature_c is not UNSET:
            field_dict["temperature_c"] = temperature_c
        if environment_phase is not UNSET:
            field_dict["environment_phase"] = environment_phase

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)

        def _parse_speed_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm", UNSET))

        def _parse_direction(
            data: object,
        ) -> None | OperatingConditionDirectionType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                direction_type_0 = OperatingConditionDirectionType0(data)

                return direction_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OperatingConditionDirectionType0 | Unset, data)

        direction = _parse_direction(d.pop("direction", UNSET))

        _mode = d.pop("mode", UNSET)
        mode: OperatingConditionMode | Unset
        if isinstance(_mode, Unset):
            mode = UNSET
        else:
            mode = OperatingConditionMode(_mode)

        def _parse_pulse_width_ms(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        pulse_width_ms = _parse_pulse_width_ms(d.pop("pulse_width_ms", UNSET))

        def _parse_pulse_rate_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        pulse_rate_hz = _parse_pulse_rate_hz(d.pop("pulse_rate_hz", UNSET))

        def _parse_drive_power_w(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        drive_power_w = _parse_drive_power_w(d.pop("drive_power_w", UNSET))

        def _parse_temperature_c(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        temperature_c = _parse_temperature_c(d.pop("temperature_c", UNSET))

        _environment_phase = d.pop("environment_phase", UNSET)
        environment_phase: OperatingConditionEnvironmentPhase | Unset
        if isinstance(_environment_phase, Unset):
            environment_phase = UNSET
        else:
            environment_phase = OperatingConditionEnvironmentPhase(_environment_phase)

        operating_condition = cls(
            speed_rpm=speed_rpm,
            direction=direction,
            mode=mode,
            pulse_width_ms=pulse_width_ms,
            pulse_rate_hz=pulse_rate_hz,
            drive_power_w=drive_power_w,
            temperature_c=temperature_c,
            environment_phase=environment_phase,
        )

        return operating_condition
