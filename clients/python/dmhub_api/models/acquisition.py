from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Acquisition")


@_attrs_define
class Acquisition:
    """
    Attributes:
        fs_hz (float | None | Unset):
        duration_s (float | None | Unset):
        lowpass_hz (float | None | Unset):
        highpass_hz (float | None | Unset):
    """

    fs_hz: float | None | Unset = UNSET
    duration_s: float | None | Unset = UNSET
    lowpass_hz: float | None | Unset = UNSET
    highpass_hz: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        fs_hz: float | None | Unset
        if isinstance(self.fs_hz, Unset):
            fs_hz = UNSET
        else:
            fs_hz = self.fs_hz

        duration_s: float | None | Unset
        if isinstance(self.duration_s, Unset):
            duration_s = UNSET
        else:
            duration_s = self.duration_s

        lowpass_hz: float | None | Unset
        if isinstance(self.lowpass_hz, Unset):
            lowpass_hz = UNSET
        else:
            lowpass_hz = self.lowpass_hz

        highpass_hz: float | None | Unset
        if isinstance(self.highpass_hz, Unset):
            highpass_hz = UNSET
        else:
            highpass_hz = self.highpass_hz

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if fs_hz is not UNSET:
            field_dict["fs_hz"] = fs_hz
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if lowpass_hz is not UNSET:
            field_dict["lowpass_hz"] = lowpass_hz
        if highpass_hz is not UNSET:
            field_dict["highpass_hz"] = highpass_hz

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)

        def _parse_fs_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fs_hz = _parse_fs_hz(d.pop("fs_hz", UNSET))

        def _parse_duration_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        duration_s = _parse_duration_s(d.pop("duration_s", UNSET))

        def _parse_lowpass_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        lowpass_hz = _parse_lowpass_hz(d.pop("lowpass_hz", UNSET))

        def _parse_highpass_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        highpass_hz = _parse_highpass_hz(d.pop("highpass_hz", UNSET))

        acquisition = cls(
            fs_hz=fs_hz,
            duration_s=duration_s,
            lowpass_hz=lowpass_hz,
            highpass_hz=highpass_hz,
        )

        return acquisition
