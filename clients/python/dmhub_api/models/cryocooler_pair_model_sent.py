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

from ..models.cryocooler_pair_model_sent_method import CryocoolerPairModelSentMethod
from ..types import UNSET, Unset

T = TypeVar("T", bound="CryocoolerPairModelSent")


@_attrs_define
class CryocoolerPairModelSent:
    """``cryocooler_opposed_pair``: Residual axial force of two opposed drive mechanisms (§10.3.1.2, fig. 10.3.1.2-2).

    Attributes:
        kind (Literal['cryocooler_opposed_pair']): the representation kind (the discriminator)
        axis (str): component (the drive axis for the residual force)
        unit (str): N
        drive_freq_hz (float): drive frequency [Hz]
        mass_kg (float): nominal moving mass m_e [kg]
        damping_n_s_m (float): nominal damping c_e [N s/m]
        stiffness_n_m (float): nominal stiffness k_e [N/m]
        force_amplitude_n (float): nominal drive force amplitude F [N 0-p]
        version (int | Unset): layout of the object Default: 1.
        delta_mass_kg (float | Unset): asymmetry Δm (a − b) [kg] Default: 0.0.
        delta_damping_n_s_m (float | Unset): asymmetry Δc [N s/m] Default: 0.0.
        delta_stiffness_n_m (float | Unset): asymmetry Δk [N/m] Default: 0.0.
        delta_force_n (float | Unset): asymmetry ΔF [N] Default: 0.0.
        delta_phase_rad (float | Unset): drive phase difference Δφ [rad] Default: 0.0.
        quadratic_stiffness_n_m2 (float | Unset): k₂ of the spring force k₂x² [N/m²] Default: 0.0.
        cubic_stiffness_n_m3 (float | Unset): k₃ of the spring force k₃x³ [N/m³] Default: 0.0.
        n_harmonics (int | Unset): highest harmonic of the drive frequency computed (nonlinear springs) Default: 1.
        method (CryocoolerPairModelSentMethod | Unset): 'harmonic_balance' or 'time_integration' Default:
            CryocoolerPairModelSentMethod.HARMONIC_BALANCE.
    """

    kind: Literal["cryocooler_opposed_pair"]
    axis: str
    unit: str
    drive_freq_hz: float
    mass_kg: float
    damping_n_s_m: float
    stiffness_n_m: float
    force_amplitude_n: float
    version: int | Unset = 1
    delta_mass_kg: float | Unset = 0.0
    delta_damping_n_s_m: float | Unset = 0.0
    delta_stiffness_n_m: float | Unset = 0.0
    delta_force_n: float | Unset = 0.0
    delta_phase_rad: float | Unset = 0.0
    quadratic_stiffness_n_m2: float | Unset = 0.0
    cubic_stiffness_n_m3: float | Unset = 0.0
    n_harmonics: int | Unset = 1
    method: CryocoolerPairModelSentMethod | Unset = (
        CryocoolerPairModelSentMethod.HARMONIC_BALANCE
    )

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        drive_freq_hz = self.drive_freq_hz

        mass_kg = self.mass_kg

        damping_n_s_m = self.damping_n_s_m

        stiffness_n_m = self.stiffness_n_m

        force_amplitude_n = self.force_amplitude_n

        version = self.version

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
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "drive_freq_hz": drive_freq_hz,
                "mass_kg": mass_kg,
                "damping_n_s_m": damping_n_s_m,
                "stiffness_n_m": stiffness_n_m,
                "force_amplitude_n": force_amplitude_n,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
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
        kind = cast(Literal["cryocooler_opposed_pair"], d.pop("kind"))
        if kind != "cryocooler_opposed_pair":
            raise ValueError(
                f"kind must match const 'cryocooler_opposed_pair', got '{kind}'"
            )

        axis = d.pop("axis")

        unit = d.pop("unit")

        drive_freq_hz = d.pop("drive_freq_hz")

        mass_kg = d.pop("mass_kg")

        damping_n_s_m = d.pop("damping_n_s_m")

        stiffness_n_m = d.pop("stiffness_n_m")

        force_amplitude_n = d.pop("force_amplitude_n")

        version = d.pop("version", UNSET)

        delta_mass_kg = d.pop("delta_mass_kg", UNSET)

        delta_damping_n_s_m = d.pop("delta_damping_n_s_m", UNSET)

        delta_stiffness_n_m = d.pop("delta_stiffness_n_m", UNSET)

        delta_force_n = d.pop("delta_force_n", UNSET)

        delta_phase_rad = d.pop("delta_phase_rad", UNSET)

        quadratic_stiffness_n_m2 = d.pop("quadratic_stiffness_n_m2", UNSET)

        cubic_stiffness_n_m3 = d.pop("cubic_stiffness_n_m3", UNSET)

        n_harmonics = d.pop("n_harmonics", UNSET)

        _method = d.pop("method", UNSET)
        method: CryocoolerPairModelSentMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = CryocoolerPairModelSentMethod(_method)

        cryocooler_pair_model_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            drive_freq_hz=drive_freq_hz,
            mass_kg=mass_kg,
            damping_n_s_m=damping_n_s_m,
            stiffness_n_m=stiffness_n_m,
            force_amplitude_n=force_amplitude_n,
            version=version,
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

        return cryocooler_pair_model_sent
