from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.zero_crossing_request_speed_unit_type_0 import (
    ZeroCrossingRequestSpeedUnitType0,
)
from ..types import UNSET, Unset

T = TypeVar("T", bound="ZeroCrossingRequest")


@_attrs_define
class ZeroCrossingRequest:
    """Zero-crossing friction step and ripple from a torque channel and a speed channel (§10.1.3.4).

    Attributes:
        torque_channel (str): the torque-ripple-meter channel [N m]
        speed_channel (str): the wheel-speed channel
        window_rad_s (float): |Ω| up to which samples count on each side [rad/s]
        speed_unit (None | Unset | ZeroCrossingRequestSpeedUnitType0): unit of the speed channel's stored values;
            default rad/s for a speed channel (speeds are stored in rad/s at ingest), required for any other channel
        exclude_rad_s (float | Unset): |Ω| up to which samples are left out [rad/s] Default: 0.0.
        lowpass_hz (float | None | Unset): zero-phase low-pass first [Hz]
        filter_order (int | Unset):  Default: 4.
    """

    torque_channel: str
    speed_channel: str
    window_rad_s: float
    speed_unit: None | Unset | ZeroCrossingRequestSpeedUnitType0 = UNSET
    exclude_rad_s: float | Unset = 0.0
    lowpass_hz: float | None | Unset = UNSET
    filter_order: int | Unset = 4

    def to_dict(self) -> dict[str, Any]:
        torque_channel = self.torque_channel

        speed_channel = self.speed_channel

        window_rad_s = self.window_rad_s

        speed_unit: None | str | Unset
        if isinstance(self.speed_unit, Unset):
            speed_unit = UNSET
        elif isinstance(self.speed_unit, ZeroCrossingRequestSpeedUnitType0):
            speed_unit = self.speed_unit.value
        else:
            speed_unit = self.speed_unit

        exclude_rad_s = self.exclude_rad_s

        lowpass_hz: float | None | Unset
        if isinstance(self.lowpass_hz, Unset):
            lowpass_hz = UNSET
        else:
            lowpass_hz = self.lowpass_hz

        filter_order = self.filter_order

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "torque_channel": torque_channel,
                "speed_channel": speed_channel,
                "window_rad_s": window_rad_s,
            }
        )
        if speed_unit is not UNSET:
            field_dict["speed_unit"] = speed_unit
        if exclude_rad_s is not UNSET:
            field_dict["exclude_rad_s"] = exclude_rad_s
        if lowpass_hz is not UNSET:
            field_dict["lowpass_hz"] = lowpass_hz
        if filter_order is not UNSET:
            field_dict["filter_order"] = filter_order

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        torque_channel = d.pop("torque_channel")

        speed_channel = d.pop("speed_channel")

        window_rad_s = d.pop("window_rad_s")

        def _parse_speed_unit(
            data: object,
        ) -> None | Unset | ZeroCrossingRequestSpeedUnitType0:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                speed_unit_type_0 = ZeroCrossingRequestSpeedUnitType0(data)

                return speed_unit_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | ZeroCrossingRequestSpeedUnitType0, data)

        speed_unit = _parse_speed_unit(d.pop("speed_unit", UNSET))

        exclude_rad_s = d.pop("exclude_rad_s", UNSET)

        def _parse_lowpass_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        lowpass_hz = _parse_lowpass_hz(d.pop("lowpass_hz", UNSET))

        filter_order = d.pop("filter_order", UNSET)

        zero_crossing_request = cls(
            torque_channel=torque_channel,
            speed_channel=speed_channel,
            window_rad_s=window_rad_s,
            speed_unit=speed_unit,
            exclude_rad_s=exclude_rad_s,
            lowpass_hz=lowpass_hz,
            filter_order=filter_order,
        )

        return zero_crossing_request
