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

from ..models.wheel_analytical_model_body_sense import WheelAnalyticalModelBodySense
from ..models.wheel_analytical_model_body_speed_unit import (
    WheelAnalyticalModelBodySpeedUnit,
)
from ..models.wheel_analytical_model_body_transmitted import (
    WheelAnalyticalModelBodyTransmitted,
)

T = TypeVar("T", bound="WheelAnalyticalModelBody")


@_attrs_define
class WheelAnalyticalModelBody:
    """``wheel_analytical_model``: The analytical wheel model of App. V: an applied harmonic table through the rotor's
    support.

        Attributes:
            kind (Literal['wheel_analytical_model']): the representation kind (the discriminator)
            version (int): layout of the object Default: 1.
            axis (str): transmitted component: Fx, Fy (radial mode) or Mx, My (rocking mode)
            unit (str): N for Fx/Fy, N m for Mx/My
            rotor_mass_kg (float): rotor mass M_t [kg] (eq. V-1)
            radial_stiffness_n_m (float): radial support stiffness k [N/m]
            radial_damping_n_s_m (float): radial support damping c [N s/m]
            i_rr_kg_m2 (float): rotor transverse inertia I_rr [kg m²]
            i_zz_kg_m2 (float): rotor polar inertia I_zz [kg m²]
            rocking_stiffness_n_m_rad (float): rocking stiffness k_θ [N m/rad] (eq. V-11)
            rocking_damping_n_m_s_rad (float): rocking damping c_θ [N m s/rad]
            h (list[float]): list: harmonic numbers h_i of the applied lines (x member of the pair)
            coefficient (list[float]): list: C_i of the applied lines, A = C_i·Ω² (unit: coefficient_unit)
            speed_unit (WheelAnalyticalModelBodySpeedUnit): 'rad/s' or 'Hz': the unit of Ω in A = C·Ω² Default:
                WheelAnalyticalModelBodySpeedUnit.RADS.
            phase_rad (list[float] | None): list or null: sine phases of the applied lines [rad]
            labels (list[str]): list of strings (may be empty)
            sense (WheelAnalyticalModelBodySense): 'forward' (rotating with the spin), 'backward' or 'planar' excitation
                Default: WheelAnalyticalModelBodySense.FORWARD.
            transmitted (WheelAnalyticalModelBodyTransmitted): 'spring_and_damper' (k x + c ẋ) or 'spring_only' (eqs. V-17,
                V-26) Default: WheelAnalyticalModelBodyTransmitted.SPRING_AND_DAMPER.
            speed_min_rad_s (float | None): lowest speed of use [rad/s] or null
            speed_max_rad_s (float | None): highest speed of use [rad/s] or null
            coefficient_unit (str): kg m / kg m² for Ω in rad/s, N/Hz² / N m/Hz² for Ω in Hz (derived)
    """

    kind: Literal["wheel_analytical_model"]
    axis: str
    unit: str
    rotor_mass_kg: float
    radial_stiffness_n_m: float
    radial_damping_n_s_m: float
    i_rr_kg_m2: float
    i_zz_kg_m2: float
    rocking_stiffness_n_m_rad: float
    rocking_damping_n_m_s_rad: float
    h: list[float]
    coefficient: list[float]
    phase_rad: list[float] | None
    labels: list[str]
    speed_min_rad_s: float | None
    speed_max_rad_s: float | None
    coefficient_unit: str
    version: int = 1
    speed_unit: WheelAnalyticalModelBodySpeedUnit = (
        WheelAnalyticalModelBodySpeedUnit.RADS
    )
    sense: WheelAnalyticalModelBodySense = WheelAnalyticalModelBodySense.FORWARD
    transmitted: WheelAnalyticalModelBodyTransmitted = (
        WheelAnalyticalModelBodyTransmitted.SPRING_AND_DAMPER
    )

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        rotor_mass_kg = self.rotor_mass_kg

        radial_stiffness_n_m = self.radial_stiffness_n_m

        radial_damping_n_s_m = self.radial_damping_n_s_m

        i_rr_kg_m2 = self.i_rr_kg_m2

        i_zz_kg_m2 = self.i_zz_kg_m2

        rocking_stiffness_n_m_rad = self.rocking_stiffness_n_m_rad

        rocking_damping_n_m_s_rad = self.rocking_damping_n_m_s_rad

        h = self.h

        coefficient = self.coefficient

        speed_unit = self.speed_unit.value

        phase_rad: list[float] | None
        if isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        labels = self.labels

        sense = self.sense.value

        transmitted = self.transmitted.value

        speed_min_rad_s: float | None
        speed_min_rad_s = self.speed_min_rad_s

        speed_max_rad_s: float | None
        speed_max_rad_s = self.speed_max_rad_s

        coefficient_unit = self.coefficient_unit

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "rotor_mass_kg": rotor_mass_kg,
                "radial_stiffness_n_m": radial_stiffness_n_m,
                "radial_damping_n_s_m": radial_damping_n_s_m,
                "i_rr_kg_m2": i_rr_kg_m2,
                "i_zz_kg_m2": i_zz_kg_m2,
                "rocking_stiffness_n_m_rad": rocking_stiffness_n_m_rad,
                "rocking_damping_n_m_s_rad": rocking_damping_n_m_s_rad,
                "h": h,
                "coefficient": coefficient,
                "speed_unit": speed_unit,
                "phase_rad": phase_rad,
                "labels": labels,
                "sense": sense,
                "transmitted": transmitted,
                "speed_min_rad_s": speed_min_rad_s,
                "speed_max_rad_s": speed_max_rad_s,
                "coefficient_unit": coefficient_unit,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["wheel_analytical_model"], d.pop("kind"))
        if kind != "wheel_analytical_model":
            raise ValueError(
                f"kind must match const 'wheel_analytical_model', got '{kind}'"
            )

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        rotor_mass_kg = d.pop("rotor_mass_kg")

        radial_stiffness_n_m = d.pop("radial_stiffness_n_m")

        radial_damping_n_s_m = d.pop("radial_damping_n_s_m")

        i_rr_kg_m2 = d.pop("i_rr_kg_m2")

        i_zz_kg_m2 = d.pop("i_zz_kg_m2")

        rocking_stiffness_n_m_rad = d.pop("rocking_stiffness_n_m_rad")

        rocking_damping_n_m_s_rad = d.pop("rocking_damping_n_m_s_rad")

        h = cast(list[float], d.pop("h"))

        coefficient = cast(list[float], d.pop("coefficient"))

        speed_unit = WheelAnalyticalModelBodySpeedUnit(d.pop("speed_unit"))

        def _parse_phase_rad(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad"))

        labels = cast(list[str], d.pop("labels"))

        sense = WheelAnalyticalModelBodySense(d.pop("sense"))

        transmitted = WheelAnalyticalModelBodyTransmitted(d.pop("transmitted"))

        def _parse_speed_min_rad_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_min_rad_s = _parse_speed_min_rad_s(d.pop("speed_min_rad_s"))

        def _parse_speed_max_rad_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_max_rad_s = _parse_speed_max_rad_s(d.pop("speed_max_rad_s"))

        coefficient_unit = d.pop("coefficient_unit")

        wheel_analytical_model_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            rotor_mass_kg=rotor_mass_kg,
            radial_stiffness_n_m=radial_stiffness_n_m,
            radial_damping_n_s_m=radial_damping_n_s_m,
            i_rr_kg_m2=i_rr_kg_m2,
            i_zz_kg_m2=i_zz_kg_m2,
            rocking_stiffness_n_m_rad=rocking_stiffness_n_m_rad,
            rocking_damping_n_m_s_rad=rocking_damping_n_m_s_rad,
            h=h,
            coefficient=coefficient,
            speed_unit=speed_unit,
            phase_rad=phase_rad,
            labels=labels,
            sense=sense,
            transmitted=transmitted,
            speed_min_rad_s=speed_min_rad_s,
            speed_max_rad_s=speed_max_rad_s,
            coefficient_unit=coefficient_unit,
        )

        return wheel_analytical_model_body
