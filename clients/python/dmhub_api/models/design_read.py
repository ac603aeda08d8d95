from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DesignRead")


@_attrs_define
class DesignRead:
    """
    Attributes:
        f_high_hz (float):
        accuracy (float):
        effective_bandwidth_hz (float):
        fs_hz (float):
        dt_s (float):
        sampling_margin (float):
        record_s (float): T = 1/(B_e (σ/m)²) (eq. 8.2-4) [s]
        recorded_s (float): N Δt actually recorded [s]
        n_samples (int): N = T/Δt (eq. 8.2-5)
        n_zeros (int): L: zeros to the next power of two
        nfft (int):
        smoothing_n (int): n of eq. 8.2-6 (2n+1 estimates averaged, eq. 8.2-7)
        smoothing_count (int):
        bin_width_hz (float):
        achieved_bandwidth_hz (float):
        achieved_accuracy (float):
        equations (list[str]):
    """

    f_high_hz: float
    accuracy: float
    effective_bandwidth_hz: float
    fs_hz: float
    dt_s: float
    sampling_margin: float
    record_s: float
    recorded_s: float
    n_samples: int
    n_zeros: int
    nfft: int
    smoothing_n: int
    smoothing_count: int
    bin_width_hz: float
    achieved_bandwidth_hz: float
    achieved_accuracy: float
    equations: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        f_high_hz = self.f_high_hz

        accuracy = self.accuracy

        effective_bandwidth_hz = self.effective_bandwidth_hz

        fs_hz = self.fs_hz

        dt_s = self.dt_s

        sampling_margin = self.sampling_margin

        record_s = self.record_s

        recorded_s = self.recorded_s

        n_samples = self.n_samples

        n_zeros = self.n_zeros

        nfft = self.nfft

        smoothing_n = self.smoothing_n

        smoothing_count = self.smoothing_count

        bin_width_hz = self.bin_width_hz

        achieved_bandwidth_hz = self.achieved_bandwidth_hz

        achieved_accuracy = self.achieved_accuracy

        equations = self.equations

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "f_high_hz": f_high_hz,
                "accuracy": accuracy,
                "effective_bandwidth_hz": effective_bandwidth_hz,
                "fs_hz": fs_hz,
                "dt_s": dt_s,
                "sampling_margin": sampling_margin,
                "record_s": record_s,
                "recorded_s": recorded_s,
                "n_samples": n_samples,
                "n_zeros": n_zeros,
                "nfft": nfft,
                "smoothing_n": smoothing_n,
                "smoothing_count": smoothing_count,
                "bin_width_hz": bin_width_hz,
                "achieved_bandwidth_hz": achieved_bandwidth_hz,
                "achieved_accuracy": achieved_accuracy,
                "equations": equations,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        f_high_hz = d.pop("f_high_hz")

        accuracy = d.pop("accuracy")

        effective_bandwidth_hz = d.pop("effective_bandwidth_hz")

        fs_hz = d.pop("fs_hz")

        dt_s = d.pop("dt_s")

        sampling_margin = d.pop("sampling_margin")

        record_s = d.pop("record_s")

        recorded_s = d.pop("recorded_s")

        n_samples = d.pop("n_samples")

        n_zeros = d.pop("n_zeros")

        nfft = d.pop("nfft")

        smoothing_n = d.pop("smoothing_n")

        smoothing_count = d.pop("smoothing_count")

        bin_width_hz = d.pop("bin_width_hz")

        achieved_bandwidth_hz = d.pop("achieved_bandwidth_hz")

        achieved_accuracy = d.pop("achieved_accuracy")

        equations = cast(list[str], d.pop("equations"))

        design_read = cls(
            f_high_hz=f_high_hz,
            accuracy=accuracy,
            effective_bandwidth_hz=effective_bandwidth_hz,
            fs_hz=fs_hz,
            dt_s=dt_s,
            sampling_margin=sampling_margin,
            record_s=record_s,
            recorded_s=recorded_s,
            n_samples=n_samples,
            n_zeros=n_zeros,
            nfft=nfft,
            smoothing_n=smoothing_n,
            smoothing_count=smoothing_count,
            bin_width_hz=bin_width_hz,
            achieved_bandwidth_hz=achieved_bandwidth_hz,
            achieved_accuracy=achieved_accuracy,
            equations=equations,
        )

        design_read.additional_properties = d
        return design_read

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
