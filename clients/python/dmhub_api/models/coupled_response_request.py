from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.complex_matrices import ComplexMatrices
    from ..models.complex_vectors import ComplexVectors


T = TypeVar("T", bound="CoupledResponseRequest")


@_attrs_define
class CoupledResponseRequest:
    """N sources on a structure at the interface (eqs. 6.4-1, I.4-1), per frequency; n = dof_per_source·N.

    Attributes:
        freq_hz (list[float]):
        structure_dynamic_mass (ComplexMatrices): Complex (n_freq, rows, cols) arrays as real and imaginary parts (im
            omitted: real).
        source_dynamic_mass (ComplexMatrices): Complex (n_freq, rows, cols) arrays as real and imaginary parts (im
            omitted: real).
        blocked_force (ComplexVectors): Complex (n_freq, n) arrays as real and imaginary parts (im omitted: real).
        structure_transfer (ComplexMatrices | None | Unset): ˢG (n_freq, M, n): interface → evaluation-point
            accelerations
        dof_per_source (int | Unset): interface DOF of one source Default: 6.
    """

    freq_hz: list[float]
    structure_dynamic_mass: ComplexMatrices
    source_dynamic_mass: ComplexMatrices
    blocked_force: ComplexVectors
    structure_transfer: ComplexMatrices | None | Unset = UNSET
    dof_per_source: int | Unset = 6

    def to_dict(self) -> dict[str, Any]:
        from ..models.complex_matrices import ComplexMatrices

        freq_hz = self.freq_hz

        structure_dynamic_mass = self.structure_dynamic_mass.to_dict()

        source_dynamic_mass = self.source_dynamic_mass.to_dict()

        blocked_force = self.blocked_force.to_dict()

        structure_transfer: dict[str, Any] | None | Unset
        if isinstance(self.structure_transfer, Unset):
            structure_transfer = UNSET
        elif isinstance(self.structure_transfer, ComplexMatrices):
            structure_transfer = self.structure_transfer.to_dict()
        else:
            structure_transfer = self.structure_transfer

        dof_per_source = self.dof_per_source

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "freq_hz": freq_hz,
                "structure_dynamic_mass": structure_dynamic_mass,
                "source_dynamic_mass": source_dynamic_mass,
                "blocked_force": blocked_force,
            }
        )
        if structure_transfer is not UNSET:
            field_dict["structure_transfer"] = structure_transfer
        if dof_per_source is not UNSET:
            field_dict["dof_per_source"] = dof_per_source

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.complex_matrices import ComplexMatrices
        from ..models.complex_vectors import ComplexVectors

        d = dict(src_dict)
        freq_hz = cast(list[float], d.pop("freq_hz"))

        structure_dynamic_mass = ComplexMatrices.from_dict(
            d.pop("structure_dynamic_mass")
        )

        source_dynamic_mass = ComplexMatrices.from_dict(d.pop("source_dynamic_mass"))

        blocked_force = ComplexVectors.from_dict(d.pop("blocked_force"))

        def _parse_structure_transfer(data: object) -> ComplexMatrices | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                structure_transfer_type_0 = ComplexMatrices.from_dict(data)

                return structure_transfer_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ComplexMatrices | None | Unset, data)

        structure_transfer = _parse_structure_transfer(
            d.pop("structure_transfer", UNSET)
        )

        dof_per_source = d.pop("dof_per_source", UNSET)

        coupled_response_request = cls(
            freq_hz=freq_hz,
            structure_dynamic_mass=structure_dynamic_mass,
            source_dynamic_mass=source_dynamic_mass,
            blocked_force=blocked_force,
            structure_transfer=structure_transfer,
            dof_per_source=dof_per_source,
        )

        return coupled_response_request
