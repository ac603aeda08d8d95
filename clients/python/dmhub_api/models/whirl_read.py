from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="WhirlRead")


@_attrs_define
class WhirlRead:
    """
    Attributes:
        speeds_rpm (list[float]):
        forward_hz (list[float]):
        backward_hz (list[float]):
        rocking_freq_at_rest_hz (float): ω₀/2π, ω₀ = sqrt(k_θ/I_rr)
        radial_freq_hz (float): ω_r/2π, ω_r = sqrt(k/M_t) (eq. V-2)
        inertia_ratio (float): I_zz/I_rr
        product_rad2_s2 (list[float]): ω_f·ω_b (= k_θ/I_rr)
        difference_rad_s (list[float]): ω_f − ω_b (= Ω·I_zz/I_rr)
        equation (str):
    """

    speeds_rpm: list[float]
    forward_hz: list[float]
    backward_hz: list[float]
    rocking_freq_at_rest_hz: float
    radial_freq_hz: float
    inertia_ratio: float
    product_rad2_s2: list[float]
    difference_rad_s: list[float]
    equation: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        speeds_rpm = self.speeds_rpm

        forward_hz = self.forward_hz

        backward_hz = self.backward_hz

        rocking_freq_at_rest_hz = self.rocking_freq_at_rest_hz

        radial_freq_hz = self.radial_freq_hz

        inertia_ratio = self.inertia_ratio

        product_rad2_s2 = self.product_rad2_s2

        difference_rad_s = self.difference_rad_s

        equation = self.equation

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "speeds_rpm": speeds_rpm,
                "forward_hz": forward_hz,
                "backward_hz": backward_hz,
                "rocking_freq_at_rest_hz": rocking_freq_at_rest_hz,
                "radial_freq_hz": radial_freq_hz,
                "inertia_ratio": inertia_ratio,
                "product_rad2_s2": product_rad2_s2,
                "difference_rad_s": difference_rad_s,
                "equation": equation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        speeds_rpm = cast(list[float], d.pop("speeds_rpm"))

        forward_hz = cast(list[float], d.pop("forward_hz"))

        backward_hz = cast(list[float], d.pop("backward_hz"))

        rocking_freq_at_rest_hz = d.pop("rocking_freq_at_rest_hz")

        radial_freq_hz = d.pop("radial_freq_hz")

        inertia_ratio = d.pop("inertia_ratio")

        product_rad2_s2 = cast(list[float], d.pop("product_rad2_s2"))

        difference_rad_s = cast(list[float], d.pop("difference_rad_s"))

        equation = d.pop("equation")

        whirl_read = cls(
            speeds_rpm=speeds_rpm,
            forward_hz=forward_hz,
            backward_hz=backward_hz,
            rocking_freq_at_rest_hz=rocking_freq_at_rest_hz,
            radial_freq_hz=radial_freq_hz,
            inertia_ratio=inertia_ratio,
            product_rad2_s2=product_rad2_s2,
            difference_rad_s=difference_rad_s,
            equation=equation,
        )

        whirl_read.additional_properties = d
        return whirl_read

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
