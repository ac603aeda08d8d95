from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DynamicMassModeRead")


@_attrs_define
class DynamicMassModeRead:
    """
    Attributes:
        natural_freq_hz (float):
        damping_ratio (float):
        effective_mass (list[list[float]]): M_ei [kg, kg m, kg m²]
    """

    natural_freq_hz: float
    damping_ratio: float
    effective_mass: list[list[float]]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        natural_freq_hz = self.natural_freq_hz

        damping_ratio = self.damping_ratio

        effective_mass = []
        for effective_mass_item_data in self.effective_mass:
            effective_mass_item = effective_mass_item_data

            effective_mass.append(effective_mass_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "natural_freq_hz": natural_freq_hz,
                "damping_ratio": damping_ratio,
                "effective_mass": effective_mass,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        natural_freq_hz = d.pop("natural_freq_hz")

        damping_ratio = d.pop("damping_ratio")

        effective_mass = []
        _effective_mass = d.pop("effective_mass")
        for effective_mass_item_data in _effective_mass:
            effective_mass_item = cast(list[float], effective_mass_item_data)

            effective_mass.append(effective_mass_item)

        dynamic_mass_mode_read = cls(
            natural_freq_hz=natural_freq_hz,
            damping_ratio=damping_ratio,
            effective_mass=effective_mass,
        )

        dynamic_mass_mode_read.additional_properties = d
        return dynamic_mass_mode_read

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
