from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.zero_crossing_read_speed_unit import ZeroCrossingReadSpeedUnit

T = TypeVar("T", bound="ZeroCrossingRead")


@_attrs_define
class ZeroCrossingRead:
    """
    Attributes:
        recording_id (UUID):
        torque_channel (str):
        torque_unit (str):
        speed_channel (str):
        speed_unit (ZeroCrossingReadSpeedUnit):
        crossing_time_s (float): from the first sample of the recording [s]
        step_n_m (float): mean torque after − before the crossing [N m]
        torque_before_n_m (float):
        torque_after_n_m (float):
        ripple_before_p_p_n_m (float):
        ripple_after_p_p_n_m (float):
        max_minus_min_n_m (float): max − min over both sides of the window [N m]
        window_rad_s (float):
        exclude_rad_s (float):
        lowpass_hz (float | None):
        fs_hz (float):
    """

    recording_id: UUID
    torque_channel: str
    torque_unit: str
    speed_channel: str
    speed_unit: ZeroCrossingReadSpeedUnit
    crossing_time_s: float
    step_n_m: float
    torque_before_n_m: float
    torque_after_n_m: float
    ripple_before_p_p_n_m: float
    ripple_after_p_p_n_m: float
    max_minus_min_n_m: float
    window_rad_s: float
    exclude_rad_s: float
    lowpass_hz: float | None
    fs_hz: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        recording_id = str(self.recording_id)

        torque_channel = self.torque_channel

        torque_unit = self.torque_unit

        speed_channel = self.speed_channel

        speed_unit = self.speed_unit.value

        crossing_time_s = self.crossing_time_s

        step_n_m = self.step_n_m

        torque_before_n_m = self.torque_before_n_m

        torque_after_n_m = self.torque_after_n_m

        ripple_before_p_p_n_m = self.ripple_before_p_p_n_m

        ripple_after_p_p_n_m = self.ripple_after_p_p_n_m

        max_minus_min_n_m = self.max_minus_min_n_m

        window_rad_s = self.window_rad_s

        exclude_rad_s = self.exclude_rad_s

        lowpass_hz: float | None
        lowpass_hz = self.lowpass_hz

        fs_hz = self.fs_hz

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "recording_id": recording_id,
                "torque_channel": torque_channel,
                "torque_unit": torque_unit,
                "speed_channel": speed_channel,
                "speed_unit": speed_unit,
                "crossing_time_s": crossing_time_s,
                "step_n_m": step_n_m,
                "torque_before_n_m": torque_before_n_m,
                "torque_after_n_m": torque_after_n_m,
                "ripple_before_p_p_n_m": ripple_before_p_p_n_m,
                "ripple_after_p_p_n_m": ripple_after_p_p_n_m,
                "max_minus_min_n_m": max_minus_min_n_m,
                "window_rad_s": window_rad_s,
                "exclude_rad_s": exclude_rad_s,
                "lowpass_hz": lowpass_hz,
                "fs_hz": fs_hz,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        recording_id = UUID(d.pop("recording_id"))

        torque_channel = d.pop("torque_channel")

        torque_unit = d.pop("torque_unit")

        speed_channel = d.pop("speed_channel")

        speed_unit = ZeroCrossingReadSpeedUnit(d.pop("speed_unit"))

        crossing_time_s = d.pop("crossing_time_s")

        step_n_m = d.pop("step_n_m")

        torque_before_n_m = d.pop("torque_before_n_m")

        torque_after_n_m = d.pop("torque_after_n_m")

        ripple_before_p_p_n_m = d.pop("ripple_before_p_p_n_m")

        ripple_after_p_p_n_m = d.pop("ripple_after_p_p_n_m")

        max_minus_min_n_m = d.pop("max_minus_min_n_m")

        window_rad_s = d.pop("window_rad_s")

        exclude_rad_s = d.pop("exclude_rad_s")

        def _parse_lowpass_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        lowpass_hz = _parse_lowpass_hz(d.pop("lowpass_hz"))

        fs_hz = d.pop("fs_hz")

        zero_crossing_read = cls(
            recording_id=recording_id,
            torque_channel=torque_channel,
            torque_unit=torque_unit,
            speed_channel=speed_channel,
            speed_unit=speed_unit,
            crossing_time_s=crossing_time_s,
            step_n_m=step_n_m,
            torque_before_n_m=torque_before_n_m,
            torque_after_n_m=torque_after_n_m,
            ripple_before_p_p_n_m=ripple_before_p_p_n_m,
            ripple_after_p_p_n_m=ripple_after_p_p_n_m,
            max_minus_min_n_m=max_minus_min_n_m,
            window_rad_s=window_rad_s,
            exclude_rad_s=exclude_rad_s,
            lowpass_hz=lowpass_hz,
            fs_hz=fs_hz,
        )

        zero_crossing_read.additional_properties = d
        return zero_crossing_read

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
