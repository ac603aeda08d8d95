from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.cryocooler_request_method import CryocoolerRequestMethod
from ..types import UNSET, Unset

T = TypeVar("T", bound="CryocoolerRequest")


@_attrs_define
class CryocoolerRequest:
    """Two opposed drive mechanisms m_e ẍ + c_e ẋ + k_e x = F sin ωt split by the asymmetries (§10.3).

    Attributes:
        drive_freq_hz (float):
        mass_kg (float):
        damping_n_s_m (float):
        stiffness_n_m (float):
        force_amplitude_n (float):
        axis (str | Unset):  Default: 'Fz'.
        delta_mass_kg (float | Unset):  Default: 0.0.
        delta_damping_n_s_m (float | Unset):  Default: 0.0.
        delta_stiffness_n_m (float | Unset):  Default: 0.0.
        delta_force_n (float | Unset):  Default: 0.0.
        delta_phase_rad (float | Unset):  Default: 0.0.
        quadratic_stiffness_n_m2 (float | Unset):  Default: 0.0.
        cubic_stiffness_n_m3 (float | Unset):  Default: 0.0.
        n_harmonics (int | Unset):  Default: 1.
        method (CryocoolerRequestMethod | Unset):  Default: CryocoolerRequestMethod.HARMONIC_BALANCE.
    """

    drive_freq_hz: float
    mass_kg: float
    damping_n_s_m: float
    stiffness_n_m: float
    force_amplitude_n: float
    axis: str | Unset = "Fz"
    delta_mass_kg: float | Unset = 0.0
    delta_damping_n_s_m: float | Unset = 0.0
    delta_stiffness_n_m: float | Unset = 0.0
    delta_force_n: float | Unset = 0.0
    delta_phase_rad: float | Unset = 0.0
    quadratic_stiffness_n_m2: float | Unset = 0.0
    cubic_stiffness_n_m3: float | Unset = 0.0
    n_harmonics: int | Unset = 1
    method: CryocoolerRequestMethod | Unset = CryocoolerRequestMethod.HARMONIC_BALANCE

    def to_dict(self) -> dict[str, Any]:
        drive_freq_hz = self.drive_freq_hz

        mass_kg = self.mass_kg

        damping_n_s_m = self.damping_n_s_m

        stiffness_n_m = self.stiffness_n_m

        force_amplitude_n = self.force_amplitude_n

        axis = self.axis

        delta_mass_kg = self.delta_mass_kg

        delta_damping_n_s_m = self.delta_damping_n_s_m

        delta_stiffness_n_m = self.delta_stiffness_n_m

        delta_force_n = self.delta_force_n

        delta_phase_rad = self.delta_phase_rad

        quadratic_stiffness_n_m2 = self.quadratic_stiffness_n_m2

        cubic_stiffness_n_m3 = self.cubic_stiffness_n_m3

        n_harmonics = self.n_harmonics

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "drive_freq_hz": drive_freq_hz,
                "mass_kg": mass_kg,
                "damping_n_s_m": damping_n_s_m,
                "stiffness_n_m": stiffness_n_m,
                "force_amplitude_n": force_amplitude_n,
            }
        )
        if axis is not UNSET:
            field_dict["axis"] = axis
        if delta_mass_kg is not UNSET:
            field_dict["delta_mass_kg"] = delta_mass_kg
        if delta_damping_n_s_m is not UNSET:
            field_dict["delta_damping_n_s_m"] = delta_damping_n_s_m
        if delta_stiffness_n_m is not UNSET:
            field_dict["delta_stiffness_n_m"] = delta_stiffness_n_m
        if delta_force_n is not UNSET:
            field_dict["delta_force_n"] = delta_force_n
        if delta_phase_rad is not UNSET:
            field_dict["delta_phase_rad"] = delta_phase_rad
        if quadratic_stiffness_n_m2 is not UNSET:
            field_dict["quadratic_stiffness_n_m2"] = quadratic_stiffness_n_m2
        if cubic_stiffness_n_m3 is not UNSET:
            field_dict["cubic_stiffness_n_m3"] = cubic_stiffness_n_m3
        if n_harmonics is not UNSET:
            field_dict["n_harmonics"] = n_harmonics
        if method is not UNSET:
            field_dict["method"] = method

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        drive_freq_hz = d.pop("drive_freq_hz")

        mass_kg = d.pop("mass_kg")

        damping_n_s_m = d.pop("damping_n_s_m")

        stiffness_n_m = d.pop("stiffness_n_m")

        force_amplitude_n = d.pop("force_amplitude_n")

        axis = d.pop("axis", UNSET)

        delta_mass_kg = d.pop("delta_mass_kg", UNSET)

        delta_damping_n_s_m = d.pop("delta_damping_n_s_m", UNSET)

        delta_stiffness_n_m = d.pop("delta_stiffness_n_m", UNSET)

        delta_force_n = d.pop("delta_force_n", UNSET)

        delta_phase_rad = d.pop("delta_phase_rad", UNSET)

        quadratic_stiffness_n_m2 = d.pop("quadratic_stiffness_n_m2", UNSET)

        cubic_stiffness_n_m3 = d.pop("cubic_stiffness_n_m3", UNSET)

        n_harmonics = d.pop("n_harmonics", UNSET)

        _method = d.pop("method", UNSET)
        method: CryocoolerRequestMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = CryocoolerRequestMethod(_method)

        cryocooler_request = cls(
            drive_freq_hz=drive_freq_hz,
            mass_kg=mass_kg,
            damping_n_s_m=damping_n_s_m,
            stiffness_n_m=stiffness_n_m,
            force_amplitude_n=force_amplitude_n,
            axis=axis,
            delta_mass_kg=delta_mass_kg,
            delta_damping_n_s_m=delta_damping_n_s_m,
            delta_stiffness_n_m=delta_stiffness_n_m,
            delta_force_n=delta_force_n,
            delta_phase_rad=delta_phase_rad,
            quadratic_stiffness_n_m2=quadratic_stiffness_n_m2,
            cubic_stiffness_n_m3=cubic_stiffness_n_m3,
            n_harmonics=n_harmonics,
            method=method,
        )

        return cryocooler_request
