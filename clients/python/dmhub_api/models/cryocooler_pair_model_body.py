from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..models.cryocooler_pair_model_body_method import CryocoolerPairModelBodyMethod

T = TypeVar("T", bound="CryocoolerPairModelBody")


@_attrs_define
class CryocoolerPairModelBody:
    """``cryocooler_opposed_pair``: Residual axial force of two opposed drive mechanisms (§10.3.1.2, fig. 10.3.1.2-2).

    Attributes:
        kind (Literal['cryocooler_opposed_pair']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component (the drive axis for the residual force)
        unit (str): N
        drive_freq_hz (float): drive frequency [Hz]
        mass_kg (float): nominal moving mass m_e [kg]
        damping_n_s_m (float): nominal damping c_e [N s/m]
        stiffness_n_m (float): nominal stiffness k_e [N/m]
        force_amplitude_n (float): nominal drive force amplitude F [N 0-p]
        delta_mass_kg (float): asymmetry Δm (a − b) [kg] Default: 0.0.
        delta_damping_n_s_m (float): asymmetry Δc [N s/m] Default: 0.0.
        delta_stiffness_n_m (float): asymmetry Δk [N/m] Default: 0.0.
        delta_force_n (float): asymmetry ΔF [N] Default: 0.0.
        delta_phase_rad (float): drive phase difference Δφ [rad] Default: 0.0.
        quadratic_stiffness_n_m2 (float): k₂ of the spring force k₂x² [N/m²] Default: 0.0.
        cubic_stiffness_n_m3 (float): k₃ of the spring force k₃x³ [N/m³] Default: 0.0.
        n_harmonics (int): highest harmonic of the drive frequency computed (nonlinear springs) Default: 1.
        method (CryocoolerPairModelBodyMethod): 'harmonic_balance' or 'time_integration' Default:
            CryocoolerPairModelBodyMethod.HARMONIC_BALANCE.
    """

    kind: Literal["cryocooler_opposed_pair"]
    axis: str
    unit: str
    drive_freq_hz: float
    mass_kg: float
    damping_n_s_m: float
    stiffness_n_m: float
    force_amplitude_n: float
    version: int = 1
    delta_mass_kg: float = 0.0
    delta_damping_n_s_m: float = 0.0
    delta_stiffness_n_m: float = 0.0
    delta_force_n: float = 0.0
    delta_phase_rad: float = 0.0
    quadratic_stiffness_n_m2: float = 0.0
    cubic_stiffness_n_m3: float = 0.0
    n_harmonics: int = 1
    method: CryocoolerPairModelBodyMethod = (
        CryocoolerPairModelBodyMethod.HARMONIC_BALANCE
    )

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        drive_freq_hz = self.drive_freq_hz

        mass_kg = self.mass_kg

        damping_n_s_m = self.damping_n_s_m

        stiffness_n_m = self.stiffness_n_m

        force_amplitude_n = self.force_amplitude_n

        delta_mass_kg = self.delta_mass_kg

        delta_damping_n_s_m = self.delta_damping_n_s_m

        delta_stiffness_n_m = self.delta_stiffness_n_m

        delta_force_n = self.delta_force_n

        delta_phase_rad = self.delta_phase_rad

        quadratic_stiffness_n_m2 = self.quadratic_stiffness_n_m2

        cubic_stiffness_n_m3 = self.cubic_stiffness_n_m3

        n_harmonics = self.n_harmonics

        method = self.method.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "drive_freq_hz": drive_freq_hz,
                "mass_kg": mass_kg,
                "damping_n_s_m": damping_n_s_m,
                "stiffness_n_m": stiffness_n_m,
                "force_amplitude_n": force_amplitude_n,
                "delta_mass_kg": delta_mass_kg,
                "delta_damping_n_s_m": delta_damping_n_s_m,
                "delta_stiffness_n_m": delta_stiffness_n_m,
                "delta_force_n": delta_force_n,
                "delta_phase_rad": delta_phase_rad,
                "quadratic_stiffness_n_m2": quadratic_stiffness_n_m2,
                "cubic_stiffness_n_m3": cubic_stiffness_n_m3,
                "n_harmonics": n_harmonics,
                "method": method,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["cryocooler_opposed_pair"], d.pop("kind"))
        if kind != "cryocooler_opposed_pair":
            raise ValueError(
                f"kind must match const 'cryocooler_opposed_pair', got '{kind}'"
            )

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        drive_freq_hz = d.pop("drive_freq_hz")

        mass_kg = d.pop("mass_kg")

        damping_n_s_m = d.pop("damping_n_s_m")

        stiffness_n_m = d.pop("stiffness_n_m")

        force_amplitude_n = d.pop("force_amplitude_n")

        delta_mass_kg = d.pop("delta_mass_kg")

        delta_damping_n_s_m = d.pop("delta_damping_n_s_m")

        delta_stiffness_n_m = d.pop("delta_stiffness_n_m")

        delta_force_n = d.pop("delta_force_n")

        delta_phase_rad = d.pop("delta_phase_rad")

        quadratic_stiffness_n_m2 = d.pop("quadratic_stiffness_n_m2")

        cubic_stiffness_n_m3 = d.pop("cubic_stiffness_n_m3")

        n_harmonics = d.pop("n_harmonics")

        method = CryocoolerPairModelBodyMethod(d.pop("method"))

        cryocooler_pair_model_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            drive_freq_hz=drive_freq_hz,
            mass_kg=mass_kg,
            damping_n_s_m=damping_n_s_m,
            stiffness_n_m=stiffness_n_m,
            force_amplitude_n=force_amplitude_n,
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

        return cryocooler_pair_model_body
