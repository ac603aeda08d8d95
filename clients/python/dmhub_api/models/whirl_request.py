from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.wheel_structure_body import WheelStructureBody


T = TypeVar("T", bound="WhirlRequest")


@_attrs_define
class WhirlRequest:
    """
    Attributes:
        structure (WheelStructureBody): The App. V structure: radial translation (M, k, c) and rocking (I_rr, I_zz, k_θ,
            c_θ).
        speeds_rpm (list[float]): wheel speeds [rpm] (>= 0: forward is the spin sense)
    """

    structure: WheelStructureBody
    speeds_rpm: list[float]

    def to_dict(self) -> dict[str, Any]:
        structure = self.structure.to_dict()

        speeds_rpm = self.speeds_rpm

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "structure": structure,
                "speeds_rpm": speeds_rpm,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.wheel_structure_body import WheelStructureBody

        d = dict(src_dict)
        structure = WheelStructureBody.from_dict(d.pop("structure"))

        speeds_rpm = cast(list[float], d.pop("speeds_rpm"))

        whirl_request = cls(
            structure=structure,
            speeds_rpm=speeds_rpm,
        )

        return whirl_request
