from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="DesignRequest")


@_attrs_define
class DesignRequest:
    """Processing design of §8.2 [1] (eqs. 8.2-1 … 8.2-6).

    Attributes:
        f_high_hz (float): highest frequency of interest f_h [Hz]
        accuracy (float): required normalised random error σ/m (0.1 = 10 %)
        effective_bandwidth_hz (float): effective bandwidth B_e [Hz]
        fs_hz (float | None | Unset): sampling frequency [Hz] (> 2 f_h)
        sampling_margin (float | None | Unset): fs / f_h when fs_hz is not given
    """

    f_high_hz: float
    accuracy: float
    effective_bandwidth_hz: float
    fs_hz: float | None | Unset = UNSET
    sampling_margin: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        f_high_hz = self.f_high_hz

        accuracy = self.accuracy

        effective_bandwidth_hz = self.effective_bandwidth_hz

        fs_hz: float | None | Unset
        if isinstance(self.fs_hz, Unset):
            fs_hz = UNSET
        else:
            fs_hz = self.fs_hz

        sampling_margin: float | None | Unset
        if isinstance(self.sampling_margin, Unset):
            sampling_margin = UNSET
        else:
            sampling_margin = self.sampling_margin

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "f_high_hz": f_high_hz,
                "accuracy": accuracy,
                "effective_bandwidth_hz": effective_bandwidth_hz,
            }
        )
        if fs_hz is not UNSET:
            field_dict["fs_hz"] = fs_hz
        if sampling_margin is not UNSET:
            field_dict["sampling_margin"] = sampling_margin

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        f_high_hz = d.pop("f_high_hz")

        accuracy = d.pop("accuracy")

        effective_bandwidth_hz = d.pop("effective_bandwidth_hz")

        def _parse_fs_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fs_hz = _parse_fs_hz(d.pop("fs_hz", UNSET))

        def _parse_sampling_margin(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sampling_margin = _parse_sampling_margin(d.pop("sampling_margin", UNSET))

        design_request = cls(
            f_high_hz=f_high_hz,
            accuracy=accuracy,
            effective_bandwidth_hz=effective_bandwidth_hz,
            fs_hz=fs_hz,
            sampling_margin=sampling_margin,
        )

        return design_request
