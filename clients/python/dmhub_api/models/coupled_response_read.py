from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.complex_read import ComplexRead


T = TypeVar("T", bound="CoupledResponseRead")


@_attrs_define
class CoupledResponseRead:
    """
    Attributes:
        freq_hz (list[float]):
        n_sources (int):
        n_interface_dof (int):
        n_evaluation_dof (int | None):
        interface_force (ComplexRead):
        interface_acceleration (ComplexRead):
        evaluation_acceleration (ComplexRead | None): A₁ = ˢG·A₂ (n_freq, M) [m/s², rad/s²], when ˢG is given
        equations (list[str]):
    """

    freq_hz: list[float]
    n_sources: int
    n_interface_dof: int
    n_evaluation_dof: int | None
    interface_force: ComplexRead
    interface_acceleration: ComplexRead
    evaluation_acceleration: ComplexRead | None
    equations: list[str]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.complex_read import ComplexRead

        freq_hz = self.freq_hz

        n_sources = self.n_sources

        n_interface_dof = self.n_interface_dof

        n_evaluation_dof: int | None
        n_evaluation_dof = self.n_evaluation_dof

        interface_force = self.interface_force.to_dict()

        interface_acceleration = self.interface_acceleration.to_dict()

        evaluation_acceleration: dict[str, Any] | None
        if isinstance(self.evaluation_acceleration, ComplexRead):
            evaluation_acceleration = self.evaluation_acceleration.to_dict()
        else:
            evaluation_acceleration = self.evaluation_acceleration

        equations = self.equations

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "freq_hz": freq_hz,
                "n_sources": n_sources,
                "n_interface_dof": n_interface_dof,
                "n_evaluation_dof": n_evaluation_dof,
                "interface_force": interface_force,
                "interface_acceleration": interface_acceleration,
                "evaluation_acceleration": evaluation_acceleration,
                "equations": equations,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.complex_read import ComplexRead

        d = dict(src_dict)
        freq_hz = cast(list[float], d.pop("freq_hz"))

        n_sources = d.pop("n_sources")

        n_interface_dof = d.pop("n_interface_dof")

        def _parse_n_evaluation_dof(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        n_evaluation_dof = _parse_n_evaluation_dof(d.pop("n_evaluation_dof"))

        interface_force = ComplexRead.from_dict(d.pop("interface_force"))

        interface_acceleration = ComplexRead.from_dict(d.pop("interface_acceleration"))

        def _parse_evaluation_acceleration(data: object) -> ComplexRead | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                evaluation_acceleration_type_0 = ComplexRead.from_dict(data)

                return evaluation_acceleration_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ComplexRead | None, data)

        evaluation_acceleration = _parse_evaluation_acceleration(
            d.pop("evaluation_acceleration")
        )

        equations = cast(list[str], d.pop("equations"))

        coupled_response_read = cls(
            freq_hz=freq_hz,
            n_sources=n_sources,
            n_interface_dof=n_interface_dof,
            n_evaluation_dof=n_evaluation_dof,
            interface_force=interface_force,
            interface_acceleration=interface_acceleration,
            evaluation_acceleration=evaluation_acceleration,
            equations=equations,
        )

        coupled_response_read.additional_properties = d
        return coupled_response_read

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
