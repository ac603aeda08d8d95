from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="ModeBody")


@_attrs_define
class ModeBody:
    """One fixed-interface mode: f_i, ζ_i and its effective mass M_ei, given directly or as the coupling
    vector δ_i with the modal mass μ_i (M_ei = δ_i·δ_iᵀ/μ_i, eqs. II.1-22/-23/-28).

        Attributes:
            natural_freq_hz (float): fixed-interface natural frequency f_i [Hz]
            damping_ratio (float): modal damping ratio ζ_i
            effective_mass (list[list[float]] | None | Unset): M_ei (n × n, symmetric) [kg, kg m, kg m²]
            participation (list[float] | None | Unset): coupling vector δ_i (n values) such that δ_i·δ_iᵀ/μ_i is M_ei
            modal_mass_kg (float | None | Unset): modal mass μ_i with participation (default 1: mass-normalised modes)
    """

    natural_freq_hz: float
    damping_ratio: float
    effective_mass: list[list[float]] | None | Unset = UNSET
    participation: list[float] | None | Unset = UNSET
    modal_mass_kg: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        natural_freq_hz = self.natural_freq_hz

        damping_ratio = self.damping_ratio

        effective_mass: list[list[float]] | None | Unset
        if isinstance(self.effective_mass, Unset):
            effective_mass = UNSET
        elif isinstance(self.effective_mass, list):
            effective_mass = []
            for effective_mass_type_0_item_data in self.effective_mass:
                effective_mass_type_0_item = effective_mass_type_0_item_data

                effective_mass.append(effective_mass_type_0_item)

        else:
            effective_mass = self.effective_mass

        participation: list[float] | None | Unset
        if isinstance(self.participation, Unset):
            participation = UNSET
        elif isinstance(self.participation, list):
            participation = self.participation

        else:
            participation = self.participation

        modal_mass_kg: float | None | Unset
        if isinstance(self.modal_mass_kg, Unset):
            modal_mass_kg = UNSET
        else:
            modal_mass_kg = self.modal_mass_kg

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "natural_freq_hz": natural_freq_hz,
                "damping_ratio": damping_ratio,
            }
        )
        if effective_mass is not UNSET:
            field_dict["effective_mass"] = effective_mass
        if participation is not UNSET:
            field_dict["participation"] = participation
        if modal_mass_kg is not UNSET:
            field_dict["modal_mass_kg"] = modal_mass_kg

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        natural_freq_hz = d.pop("natural_freq_hz")

        damping_ratio = d.pop("damping_ratio")

        def _parse_effective_mass(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                effective_mass_type_0 = []
                _effective_mass_type_0 = data
                for effective_mass_type_0_item_data in _effective_mass_type_0:
                    effective_mass_type_0_item = cast(
                        list[float], effective_mass_type_0_item_data
                    )

                    effective_mass_type_0.append(effective_mass_type_0_item)

                return effective_mass_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        effective_mass = _parse_effective_mass(d.pop("effective_mass", UNSET))

        def _parse_participation(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                participation_type_0 = cast(list[float], data)

                return participation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        participation = _parse_participation(d.pop("participation", UNSET))

        def _parse_modal_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        modal_mass_kg = _parse_modal_mass_kg(d.pop("modal_mass_kg", UNSET))

        mode_body = cls(
            natural_freq_hz=natural_freq_hz,
            damping_ratio=damping_ratio,
            effective_mass=effective_mass,
            participation=participation,
            modal_mass_kg=modal_mass_kg,
        )

        return mode_body
