from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="StaticMassRead")


@_attrs_define
class StaticMassRead:
    """
    Attributes:
        equipment_id (UUID):
        matrix (list[list[float]]): 6×6 M_S: [Fx Fy Fz Tx Ty Tz] = M_S [a_x a_y a_z α_x α_y α_z]
        row_units (list[str]):
        column_units (list[str]):
        mass_kg (float):
        centre_of_mass_m (list[float]):
        inertia_about_reference_kg_m2 (list[list[float]]):
        inertia_about_centre_of_mass_kg_m2 (list[list[float]]):
        equation (str):
    """

    equipment_id: UUID
    matrix: list[list[float]]
    row_units: list[str]
    column_units: list[str]
    mass_kg: float
    centre_of_mass_m: list[float]
    inertia_about_reference_kg_m2: list[list[float]]
    inertia_about_centre_of_mass_kg_m2: list[list[float]]
    equation: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        equipment_id = str(self.equipment_id)

        matrix = []
        for matrix_item_data in self.matrix:
            matrix_item = matrix_item_data

            matrix.append(matrix_item)

        row_units = self.row_units

        column_units = self.column_units

        mass_kg = self.mass_kg

        centre_of_mass_m = self.centre_of_mass_m

        inertia_about_reference_kg_m2 = []
        for (
            inertia_about_reference_kg_m2_item_data
        ) in self.inertia_about_reference_kg_m2:
            inertia_about_reference_kg_m2_item = inertia_about_reference_kg_m2_item_data

            inertia_about_reference_kg_m2.append(inertia_about_reference_kg_m2_item)

        inertia_about_centre_of_mass_kg_m2 = []
        for (
            inertia_about_centre_of_mass_kg_m2_item_data
        ) in self.inertia_about_centre_of_mass_kg_m2:
            inertia_about_centre_of_mass_kg_m2_item = (
                inertia_about_centre_of_mass_kg_m2_item_data
            )

            inertia_about_centre_of_mass_kg_m2.append(
                inertia_about_centre_of_mass_kg_m2_item
            )

        equation = self.equation

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "equipment_id": equipment_id,
                "matrix": matrix,
                "row_units": row_units,
                "column_units": column_units,
                "mass_kg": mass_kg,
                "centre_of_mass_m": centre_of_mass_m,
                "inertia_about_reference_kg_m2": inertia_about_reference_kg_m2,
                "inertia_about_centre_of_mass_kg_m2": inertia_about_centre_of_mass_kg_m2,
                "equation": equation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        equipment_id = UUID(d.pop("equipment_id"))

        matrix = []
        _matrix = d.pop("matrix")
        for matrix_item_data in _matrix:
            matrix_item = cast(list[float], matrix_item_data)

            matrix.append(matrix_item)

        row_units = cast(list[str], d.pop("row_units"))

        column_units = cast(list[str], d.pop("column_units"))

        mass_kg = d.pop("mass_kg")

        centre_of_mass_m = cast(list[float], d.pop("centre_of_mass_m"))

        inertia_about_reference_kg_m2 = []
        _inertia_about_reference_kg_m2 = d.pop("inertia_about_reference_kg_m2")
        for inertia_about_reference_kg_m2_item_data in _inertia_about_reference_kg_m2:
            inertia_about_reference_kg_m2_item = cast(
                list[float], inertia_about_reference_kg_m2_item_data
            )

            inertia_about_reference_kg_m2.append(inertia_about_reference_kg_m2_item)

        inertia_about_centre_of_mass_kg_m2 = []
        _inertia_about_centre_of_mass_kg_m2 = d.pop(
            "inertia_about_centre_of_mass_kg_m2"
        )
        for (
            inertia_about_centre_of_mass_kg_m2_item_data
        ) in _inertia_about_centre_of_mass_kg_m2:
            inertia_about_centre_of_mass_kg_m2_item = cast(
                list[float], inertia_about_centre_of_mass_kg_m2_item_data
            )

            inertia_about_centre_of_mass_kg_m2.append(
                inertia_about_centre_of_mass_kg_m2_item
            )

        equation = d.pop("equation")

        static_mass_read = cls(
            equipment_id=equipment_id,
            matrix=matrix,
            row_units=row_units,
            column_units=column_units,
            mass_kg=mass_kg,
            centre_of_mass_m=centre_of_mass_m,
            inertia_about_reference_kg_m2=inertia_about_reference_kg_m2,
            inertia_about_centre_of_mass_kg_m2=inertia_about_centre_of_mass_kg_m2,
            equation=equation,
        )

        static_mass_read.additional_properties = d
        return static_mass_read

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
