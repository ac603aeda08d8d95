from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="EtgParametersBody")


@_attrs_define
class EtgParametersBody:
    """Constants of a single-gimbal ETG (TM-568 table 1 when omitted).

    Attributes:
        rotor_a_nms2 (float): rotor A about x_r [N m s²]
        rotor_b_nms2 (float): rotor B about y_r [N m s²]
        rotor_c_nms2 (float): rotor C about z_r (spin) [N m s²]
        gimbal_a1_nms2 (float): gimbal A1 [N m s²]
        gimbal_b1_nms2 (float): gimbal B1 [N m s²]
        gimbal_c1_nms2 (float): gimbal C1 [N m s²]
        stiffness_x1_nm_per_rad (float): hinge stiffness K_x1 [N m/rad]
        stiffness_y1_nm_per_rad (float): hinge stiffness K_y1 [N m/rad]
        damping_x1_nms (float | Unset): hinge damping D_x1 [N m s] Default: 0.0.
        damping_y1_nms (float | Unset): hinge damping D_y1 [N m s] Default: 0.0.
        damping_rotor_case_nms (float | Unset): rotor–case damping D_R [N m s] Default: 0.0.
        drag_torque_nm (float | Unset): drag torque T_D along the spin axis [N m] Default: 0.0.
    """

    rotor_a_nms2: float
    rotor_b_nms2: float
    rotor_c_nms2: float
    gimbal_a1_nms2: float
    gimbal_b1_nms2: float
    gimbal_c1_nms2: float
    stiffness_x1_nm_per_rad: float
    stiffness_y1_nm_per_rad: float
    damping_x1_nms: float | Unset = 0.0
    damping_y1_nms: float | Unset = 0.0
    damping_rotor_case_nms: float | Unset = 0.0
    drag_torque_nm: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        rotor_a_nms2 = self.rotor_a_nms2

        rotor_b_nms2 = self.rotor_b_nms2

        rotor_c_nms2 = self.rotor_c_nms2

        gimbal_a1_nms2 = self.gimbal_a1_nms2

        gimbal_b1_nms2 = self.gimbal_b1_nms2

        gimbal_c1_nms2 = self.gimbal_c1_nms2

        stiffness_x1_nm_per_rad = self.stiffness_x1_nm_per_rad

        stiffness_y1_nm_per_rad = self.stiffness_y1_nm_per_rad

        damping_x1_nms = self.damping_x1_nms

        damping_y1_nms = self.damping_y1_nms

        damping_rotor_case_nms = self.damping_rotor_case_nms

        drag_torque_nm = self.drag_torque_nm

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "rotor_a_nms2": rotor_a_nms2,
                "rotor_b_nms2": rotor_b_nms2,
                "rotor_c_nms2": rotor_c_nms2,
                "gimbal_a1_nms2": gimbal_a1_nms2,
                "gimbal_b1_nms2": gimbal_b1_nms2,
                "gimbal_c1_nms2": gimbal_c1_nms2,
                "stiffness_x1_nm_per_rad": stiffness_x1_nm_per_rad,
                "stiffness_y1_nm_per_rad": stiffness_y1_nm_per_rad,
            }
        )
        if damping_x1_nms is not UNSET:
            field_dict["damping_x1_nms"] = damping_x1_nms
        if damping_y1_nms is not UNSET:
            field_dict["damping_y1_nms"] = damping_y1_nms
        if damping_rotor_case_nms is not UNSET:
            field_dict["damping_rotor_case_nms"] = damping_rotor_case_nms
        if drag_torque_nm is not UNSET:
            field_dict["drag_torque_nm"] = drag_torque_nm

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        rotor_a_nms2 = d.pop("rotor_a_nms2")

        rotor_b_nms2 = d.pop("rotor_b_nms2")

        rotor_c_nms2 = d.pop("rotor_c_nms2")

        gimbal_a1_nms2 = d.pop("gimbal_a1_nms2")

        gimbal_b1_nms2 = d.pop("gimbal_b1_nms2")

        gimbal_c1_nms2 = d.pop("gimbal_c1_nms2")

        stiffness_x1_nm_per_rad = d.pop("stiffness_x1_nm_per_rad")

        stiffness_y1_nm_per_rad = d.pop("stiffness_y1_nm_per_rad")

        damping_x1_nms = d.pop("damping_x1_nms", UNSET)

        damping_y1_nms = d.pop("damping_y1_nms", UNSET)

        damping_rotor_case_nms = d.pop("damping_rotor_case_nms", UNSET)

        drag_torque_nm = d.pop("drag_torque_nm", UNSET)

        etg_parameters_body = cls(
            rotor_a_nms2=rotor_a_nms2,
            rotor_b_nms2=rotor_b_nms2,
            rotor_c_nms2=rotor_c_nms2,
            gimbal_a1_nms2=gimbal_a1_nms2,
            gimbal_b1_nms2=gimbal_b1_nms2,
            gimbal_c1_nms2=gimbal_c1_nms2,
            stiffness_x1_nm_per_rad=stiffness_x1_nm_per_rad,
            stiffness_y1_nm_per_rad=stiffness_y1_nm_per_rad,
            damping_x1_nms=damping_x1_nms,
            damping_y1_nms=damping_y1_nms,
            damping_rotor_case_nms=damping_rotor_case_nms,
            drag_torque_nm=drag_torque_nm,
        )

        return etg_parameters_body
