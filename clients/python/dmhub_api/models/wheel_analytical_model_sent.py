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

from ..models.wheel_analytical_model_sent_sense import WheelAnalyticalModelSentSense
from ..models.wheel_analytical_model_sent_speed_unit import (
    WheelAnalyticalModelSentSpeedUnit,
)
from ..models.wheel_analytical_model_sent_transmitted import (
    WheelAnalyticalModelSentTransmitted,
)
from ..types import UNSET, Unset

T = TypeVar("T", bound="WheelAnalyticalModelSent")


@_attrs_define
class WheelAnalyticalModelSent:
    """``wheel_analytical_model``: The analytical wheel model of App. V: an applied harmonic table through the rotor's
    support.

        Attributes:
            kind (Literal['wheel_analytical_model']): the representation kind (the discriminator)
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
            version (int | Unset): layout of the object Default: 1.
            speed_unit (WheelAnalyticalModelSentSpeedUnit | Unset): 'rad/s' or 'Hz': the unit of Ω in A = C·Ω² Default:
                WheelAnalyticalModelSentSpeedUnit.RADS.
            phase_rad (list[float] | None | Unset): list or null: sine phases of the applied lines [rad]
            labels (list[str] | Unset): list of strings (may be empty)
            sense (WheelAnalyticalModelSentSense | Unset): 'forward' (rotating with the spin), 'backward' or 'planar'
                excitation Default: WheelAnalyticalModelSentSense.FORWARD.
            transmitted (WheelAnalyticalModelSentTransmitted | Unset): 'spring_and_damper' (k x + c ẋ) or 'spring_only'
                (eqs. V-17, V-26) Default: WheelAnalyticalModelSentTransmitted.SPRING_AND_DAMPER.
            speed_min_rad_s (float | None | Unset): lowest speed of use [rad/s] or null
            speed_max_rad_s (float | None | Unset): highest speed of use [rad/s] or null
            coefficient_unit (None | str | Unset): kg m / kg m² for Ω in rad/s, N/Hz² / N m/Hz² for Ω in Hz (derived)
                (ignored when sent)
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
    version: int | Unset = 1
    speed_unit: WheelAnalyticalModelSentSpeedUnit | Unset = (
        WheelAnalyticalModelSentSpeedUnit.RADS
    )
    phase_rad: list[float] | None | Unset = UNSET
    labels: list[str] | Unset = UNSET
    sense: WheelAnalyticalModelSentSense | Unset = WheelAnalyticalModelSentSense.FORWARD
    transmitted: WheelAnalyticalModelSentTransmitted | Unset = (
        WheelAnalyticalModelSentTransmitted.SPRING_AND_DAMPER
    )
    speed_min_rad_s: float | None | Unset = UNSET
    speed_max_rad_s: float | None | Unset = UNSET
    coefficient_unit: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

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

        version = self.version

        speed_unit: str | Unset = UNSET
        if not isinstance(self.speed_unit, Unset):
            speed_unit = self.speed_unit.value

        phase_rad: list[float] | None | Unset
        if isinstance(self.phase_rad, Unset):
            phase_rad = UNSET
        elif isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        labels: list[str] | Unset = UNSET
        if not isinstance(self.labels, Unset):
            labels = self.labels

        sense: str | Unset = UNSET
        if not isinstance(self.sense, Unset):
            sense = self.sense.value

        transmitted: str | Unset = UNSET
        if not isinstance(self.transmitted, Unset):
            transmitted = self.transmitted.value

        speed_min_rad_s: float | None | Unset
        if isinstance(self.speed_min_rad_s, Unset):
            speed_min_rad_s = UNSET
        else:
            speed_min_rad_s = self.speed_min_rad_s

        speed_max_rad_s: float | None | Unset
        if isinstance(self.speed_max_rad_s, Unset):
            speed_max_rad_s = UNSET
        else:
            speed_max_rad_s = self.speed_max_rad_s

        coefficient_unit: None | str | Unset
        if isinstance(self.coefficient_unit, Unset):
            coefficient_unit = UNSET
        else:
            coefficient_unit = self.coefficient_unit

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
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
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if speed_unit is not UNSET:
            field_dict["speed_unit"] = speed_unit
        if phase_rad is not UNSET:
            field_dict["phase_rad"] = phase_rad
        if labels is not UNSET:
            field_dict["labels"] = labels
        if sense is not UNSET:
            field_dict["sense"] = sense
        if transmitted is not UNSET:
            field_dict["transmitted"] = transmitted
        if speed_min_rad_s is not UNSET:
            field_dict["speed_min_rad_s"] = speed_min_rad_s
        if speed_max_rad_s is not UNSET:
            field_dict["speed_max_rad_s"] = speed_max_rad_s
        if coefficient_unit is not UNSET:
            field_dict["coefficient_unit"] = coefficient_unit

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["wheel_analytical_model"], d.pop("kind"))
        if kind != "wheel_analytical_model":
            raise ValueError(
                f"kind must match const 'wheel_analytical_model', got '{kind}'"
            )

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

        version = d.pop("version", UNSET)

        _speed_unit = d.pop("speed_unit", UNSET)
        speed_unit: WheelAnalyticalModelSentSpeedUnit | Unset
        if isinstance(_speed_unit, Unset):
            speed_unit = UNSET
        else:
            speed_unit = WheelAnalyticalModelSentSpeedUnit(_speed_unit)

        def _parse_phase_rad(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad", UNSET))

        labels = cast(list[str], d.pop("labels", UNSET))

        _sense = d.pop("sense", UNSET)
        sense: WheelAnalyticalModelSentSense | Unset
        if isinstance(_sense, Unset):
            sense = UNSET
        else:
            sense = WheelAnalyticalModelSentSense(_sense)

        _transmitted = d.pop("transmitted", UNSET)
        transmitted: WheelAnalyticalModelSentTransmitted | Unset
        if isinstance(_transmitted, Unset):
            transmitted = UNSET
        else:
            transmitted = WheelAnalyticalModelSentTransmitted(_transmitted)

        def _parse_speed_min_rad_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_min_rad_s = _parse_speed_min_rad_s(d.pop("speed_min_rad_s", UNSET))

        def _parse_speed_max_rad_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_max_rad_s = _parse_speed_max_rad_s(d.pop("speed_max_rad_s", UNSET))

        def _parse_coefficient_unit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        coefficient_unit = _parse_coefficient_unit(d.pop("coefficient_unit", UNSET))

        wheel_analytical_model_sent = cls(
            kind=kind,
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
            version=version,
            speed_unit=speed_unit,
            phase_rad=phase_rad,
            labels=labels,
            sense=sense,
            transmitted=transmitted,
            speed_min_rad_s=speed_min_rad_s,
            speed_max_rad_s=speed_max_rad_s,
            coefficient_unit=coefficient_unit,
        )

        return wheel_analytical_model_sent
