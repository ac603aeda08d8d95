from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.mass_properties_inertia_about import MassPropertiesInertiaAbout
from ..types import UNSET, Unset

T = TypeVar("T", bound="MassProperties")


@_attrs_define
class MassProperties:
    """Mass, centre of mass and inertia tensor about a stated point (eq. II.1-38 needs all three).

    Attributes:
        mass_kg (float): mass [kg]
        cg_m (list[float]): centre of mass [m] in the interface axes, from the reference point
        inertia_kgm2 (list[list[float]]): inertia tensor [kg m²] as a symmetric 3×3 matrix (Ixx, Ixy, Ixz; Iyx, Iyy,
            Iyz; …)
        inertia_about (MassPropertiesInertiaAbout | Unset): point the inertia tensor is given about Default:
            MassPropertiesInertiaAbout.CG.
    """

    mass_kg: float
    cg_m: list[float]
    inertia_kgm2: list[list[float]]
    inertia_about: MassPropertiesInertiaAbout | Unset = MassPropertiesInertiaAbout.CG

    def to_dict(self) -> dict[str, Any]:
        mass_kg = self.mass_kg

        cg_m = self.cg_m

        inertia_kgm2 = []
        for inertia_kgm2_item_data in self.inertia_kgm2:
            inertia_kgm2_item = inertia_kgm2_item_data

            inertia_kgm2.append(inertia_kgm2_item)

        inertia_about: str | Unset = UNSET
        if not isinstance(self.inertia_about, Unset):
            inertia_about = self.inertia_about.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mass_kg": mass_kg,
                "cg_m": cg_m,
                "inertia_kgm2": inertia_kgm2,
            }
        )
        if inertia_about is not UNSET:
            field_dict["inertia_about"] = inertia_about

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        mass_kg = d.pop("mass_kg")

        cg_m = cast(list[float], d.pop("cg_m"))

        inertia_kgm2 = []
        _inertia_kgm2 = d.pop("inertia_kgm2")
        for inertia_kgm2_item_data in _inertia_kgm2:
            inertia_kgm2_item = cast(list[float], inertia_kgm2_item_data)

            inertia_kgm2.append(inertia_kgm2_item)

        _inertia_about = d.pop("inertia_about", UNSET)
        inertia_about: MassPropertiesInertiaAbout | Unset
        if isinstance(_inertia_about, Unset):
            inertia_about = UNSET
        else:
            inertia_about = MassPropertiesInertiaAbout(_inertia_about)

        mass_properties = cls(
            mass_kg=mass_kg,
            cg_m=cg_m,
            inertia_kgm2=inertia_kgm2,
            inertia_about=inertia_about,
        )

        return mass_properties
