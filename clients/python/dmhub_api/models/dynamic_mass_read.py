from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.dynamic_mass_read_dof_item import DynamicMassReadDofItem
from ..models.dynamic_mass_read_role import DynamicMassReadRole

if TYPE_CHECKING:
    from ..models.complex_matrices_read import ComplexMatricesRead
    from ..models.dynamic_mass_mode_read import DynamicMassModeRead


T = TypeVar("T", bound="DynamicMassRead")


@_attrs_define
class DynamicMassRead:
    """
    Attributes:
        freq_hz (list[float]):
        n_dof (int):
        dof (list[DynamicMassReadDofItem]):
        unit (list[list[str]]): unit of each element: kg, kg m or kg m^2
        dynamic_mass (ComplexMatricesRead):
        static_mass (list[list[float]]): M_S = M(0)
        residual_mass (list[list[float]]): M_R = M_S − Σ M_ei = M(∞)
        modes (list[DynamicMassModeRead]):
        role (DynamicMassReadRole):
        equation (str):
    """

    freq_hz: list[float]
    n_dof: int
    dof: list[DynamicMassReadDofItem]
    unit: list[list[str]]
    dynamic_mass: ComplexMatricesRead
    static_mass: list[list[float]]
    residual_mass: list[list[float]]
    modes: list[DynamicMassModeRead]
    role: DynamicMassReadRole
    equation: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        freq_hz = self.freq_hz

        n_dof = self.n_dof

        dof = []
        for dof_item_data in self.dof:
            dof_item = dof_item_data.value
            dof.append(dof_item)

        unit = []
        for unit_item_data in self.unit:
            unit_item = unit_item_data

            unit.append(unit_item)

        dynamic_mass = self.dynamic_mass.to_dict()

        static_mass = []
        for static_mass_item_data in self.static_mass:
            static_mass_item = static_mass_item_data

            static_mass.append(static_mass_item)

        residual_mass = []
        for residual_mass_item_data in self.residual_mass:
            residual_mass_item = residual_mass_item_data

            residual_mass.append(residual_mass_item)

        modes = []
        for modes_item_data in self.modes:
            modes_item = modes_item_data.to_dict()
            modes.append(modes_item)

        role = self.role.value

        equation = self.equation

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "freq_hz": freq_hz,
                "n_dof": n_dof,
                "dof": dof,
                "unit": unit,
                "dynamic_mass": dynamic_mass,
                "static_mass": static_mass,
                "residual_mass": residual_mass,
                "modes": modes,
                "role": role,
                "equation": equation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.complex_matrices_read import ComplexMatricesRead
        from ..models.dynamic_mass_mode_read import DynamicMassModeRead

        d = dict(src_dict)
        freq_hz = cast(list[float], d.pop("freq_hz"))

        n_dof = d.pop("n_dof")

        dof = []
        _dof = d.pop("dof")
        for dof_item_data in _dof:
            dof_item = DynamicMassReadDofItem(dof_item_data)

            dof.append(dof_item)

        unit = []
        _unit = d.pop("unit")
        for unit_item_data in _unit:
            unit_item = cast(list[str], unit_item_data)

            unit.append(unit_item)

        dynamic_mass = ComplexMatricesRead.from_dict(d.pop("dynamic_mass"))

        static_mass = []
        _static_mass = d.pop("static_mass")
        for static_mass_item_data in _static_mass:
            static_mass_item = cast(list[float], static_mass_item_data)

            static_mass.append(static_mass_item)

        residual_mass = []
        _residual_mass = d.pop("residual_mass")
        for residual_mass_item_data in _residual_mass:
            residual_mass_item = cast(list[float], residual_mass_item_data)

            residual_mass.append(residual_mass_item)

        modes = []
        _modes = d.pop("modes")
        for modes_item_data in _modes:
            modes_item = DynamicMassModeRead.from_dict(modes_item_data)

            modes.append(modes_item)

        role = DynamicMassReadRole(d.pop("role"))

        equation = d.pop("equation")

        dynamic_mass_read = cls(
            freq_hz=freq_hz,
            n_dof=n_dof,
            dof=dof,
            unit=unit,
            dynamic_mass=dynamic_mass,
            static_mass=static_mass,
            residual_mass=residual_mass,
            modes=modes,
            role=role,
            equation=equation,
        )

        dynamic_mass_read.additional_properties = d
        return dynamic_mass_read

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
