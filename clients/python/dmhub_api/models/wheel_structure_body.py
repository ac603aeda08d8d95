from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="WheelStructureBody")


@_attrs_define
class WheelStructureBody:
    """The App. V structure: radial translation (M, k, c) and rocking (I_rr, I_zz, k_θ, c_θ).

    Attributes:
        rotor_mass_kg (float): rotor mass M_t [kg]
        radial_stiffness_n_m (float): radial stiffness k [N/m]
        i_rr_kg_m2 (float): transverse inertia I_rr [kg m²]
        i_zz_kg_m2 (float): polar inertia I_zz [kg m²]
        rocking_stiffness_n_m_rad (float): rocking stiffness k_θ [N m/rad]
        radial_damping_n_s_m (float | Unset): radial damping c [N s/m] Default: 0.0.
        rocking_damping_n_m_s_rad (float | Unset): rocking damping c_θ [N m s/rad] Default: 0.0.
    """

    rotor_mass_kg: float
    radial_stiffness_n_m: float
    i_rr_kg_m2: float
    i_zz_kg_m2: float
    rocking_stiffness_n_m_rad: float
    radial_damping_n_s_m: float | Unset = 0.0
    rocking_damping_n_m_s_rad: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        rotor_mass_kg = self.rotor_mass_kg

        radial_stiffness_n_m = self.radial_stiffness_n_m

        i_rr_kg_m2 = self.i_rr_kg_m2

        i_zz_kg_m2 = self.i_zz_kg_m2

        rocking_stiffness_n_m_rad = self.rocking_stiffness_n_m_rad

        radial_damping_n_s_m = self.radial_damping_n_s_m

        rocking_damping_n_m_s_rad = self.rocking_damping_n_m_s_rad

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "rotor_mass_kg": rotor_mass_kg,
                "radial_stiffness_n_m": radial_stiffness_n_m,
                "i_rr_kg_m2": i_rr_kg_m2,
                "i_zz_kg_m2": i_zz_kg_m2,
                "rocking_stiffness_n_m_rad": rocking_stiffness_n_m_rad,
            }
        )
        if radial_damping_n_s_m is not UNSET:
            field_dict["radial_damping_n_s_m"] = radial_damping_n_s_m
        if rocking_damping_n_m_s_rad is not UNSET:
            field_dict["rocking_damping_n_m_s_rad"] = rocking_damping_n_m_s_rad

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        rotor_mass_kg = d.pop("rotor_mass_kg")

        radial_stiffness_n_m = d.pop("radial_stiffness_n_m")

        i_rr_kg_m2 = d.pop("i_rr_kg_m2")

        i_zz_kg_m2 = d.pop("i_zz_kg_m2")

        rocking_stiffness_n_m_rad = d.pop("rocking_stiffness_n_m_rad")

        radial_damping_n_s_m = d.pop("radial_damping_n_s_m", UNSET)

        rocking_damping_n_m_s_rad = d.pop("rocking_damping_n_m_s_rad", UNSET)

        wheel_structure_body = cls(
            rotor_mass_kg=rotor_mass_kg,
            radial_stiffness_n_m=radial_stiffness_n_m,
            i_rr_kg_m2=i_rr_kg_m2,
            i_zz_kg_m2=i_zz_kg_m2,
            rocking_stiffness_n_m_rad=rocking_stiffness_n_m_rad,
            radial_damping_n_s_m=radial_damping_n_s_m,
            rocking_damping_n_m_s_rad=rocking_damping_n_m_s_rad,
        )

        return wheel_structure_body
