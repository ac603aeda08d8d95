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

from ..models.stepper_drive_model_body_direction import StepperDriveModelBodyDirection
from ..models.stepper_drive_model_body_motor_model import (
    StepperDriveModelBodyMotorModel,
)

T = TypeVar("T", bound="StepperDriveModelBody")


@_attrs_define
class StepperDriveModelBody:
    """``stepper_drive``: Stepping-motor paddle / antenna drive (§6.3.3 fig. 6.3.3-2, §10.4): pulse train → gear → torque.

    Attributes:
        kind (Literal['stepper_drive']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component (the drive axis torque, usually Mz)
        unit (str): N m
        pulse_rate_hz (float): drive pulses per second [Hz] (1/15.6 ms = 64.1 Hz in slew)
        pulse_width_s (float): pulse width [s] (<= 1/pulse_rate_hz)
        motor_model (StepperDriveModelBodyMotorModel): 'magnetic_spring', 'torque_pulse' or 'torque_doublet'
        motor_inertia_kg_m2 (float): motor rotor inertia J_m [kg m²]
        load_inertia_kg_m2 (float): load (paddle, antenna) inertia J_L [kg m²]
        gear_stiffness_n_m_rad (float): gear torsional stiffness k_g, output side [N m/rad]
        gear_damping_n_m_s_rad (float): gear damping c_g, output side [N m s/rad]
        gear_ratio (float): N: motor turns per output turn Default: 1.0.
        motor_damping_n_m_s_rad (float): motor damping to the housing [N m s/rad] Default: 0.0.
        load_damping_n_m_s_rad (float): load damping to the housing [N m s/rad] Default: 0.0.
        direction (StepperDriveModelBodyDirection): 'cw' or 'ccw' Default: StepperDriveModelBodyDirection.CW.
        step_angle_rad (float): motor-side step angle [rad] (magnetic_spring) Default: 0.0.
        energized_stiffness_n_m_rad (float): magnetic stiffness while a pulse is applied [N m/rad] Default: 0.0.
        detent_stiffness_n_m_rad (float): detent stiffness between pulses [N m/rad] Default: 0.0.
        pulse_torque_n_m (float): torque of each pulse [N m] (torque_pulse, torque_doublet) Default: 0.0.
        settle_s (float): simulated start-up discarded before the steady-state lines [s] Default: 5.0.
        record_periods (int): pulse periods the lines are computed over Default: 4.
        oversampling (int): simulation rate for lines, as a multiple of the highest line Default: 32.
    """

    kind: Literal["stepper_drive"]
    axis: str
    unit: str
    pulse_rate_hz: float
    pulse_width_s: float
    motor_model: StepperDriveModelBodyMotorModel
    motor_inertia_kg_m2: float
    load_inertia_kg_m2: float
    gear_stiffness_n_m_rad: float
    gear_damping_n_m_s_rad: float
    version: int = 1
    gear_ratio: float = 1.0
    motor_damping_n_m_s_rad: float = 0.0
    load_damping_n_m_s_rad: float = 0.0
    direction: StepperDriveModelBodyDirection = StepperDriveModelBodyDirection.CW
    step_angle_rad: float = 0.0
    energized_stiffness_n_m_rad: float = 0.0
    detent_stiffness_n_m_rad: float = 0.0
    pulse_torque_n_m: float = 0.0
    settle_s: float = 5.0
    record_periods: int = 4
    oversampling: int = 32

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        pulse_rate_hz = self.pulse_rate_hz

        pulse_width_s = self.pulse_width_s

        motor_model = self.motor_model.value

        motor_inertia_kg_m2 = self.motor_inertia_kg_m2

        load_inertia_kg_m2 = self.load_inertia_kg_m2

        gear_stiffness_n_m_rad = self.gear_stiffness_n_m_rad

        gear_damping_n_m_s_rad = self.gear_damping_n_m_s_rad

        gear_ratio = self.gear_ratio

        motor_damping_n_m_s_rad = self.motor_damping_n_m_s_rad

        load_damping_n_m_s_rad = self.load_damping_n_m_s_rad

        direction = self.direction.value

        step_angle_rad = self.step_angle_rad

        energized_stiffness_n_m_rad = self.energized_stiffness_n_m_rad

        detent_stiffness_n_m_rad = self.detent_stiffness_n_m_rad

        pulse_torque_n_m = self.pulse_torque_n_m

        settle_s = self.settle_s

        record_periods = self.record_periods

        oversampling = self.oversampling

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "pulse_rate_hz": pulse_rate_hz,
                "pulse_width_s": pulse_width_s,
                "motor_model": motor_model,
                "motor_inertia_kg_m2": motor_inertia_kg_m2,
                "load_inertia_kg_m2": load_inertia_kg_m2,
                "gear_stiffness_n_m_rad": gear_stiffness_n_m_rad,
                "gear_damping_n_m_s_rad": gear_damping_n_m_s_rad,
                "gear_ratio": gear_ratio,
                "motor_damping_n_m_s_rad": motor_damping_n_m_s_rad,
                "load_damping_n_m_s_rad": load_damping_n_m_s_rad,
                "direction": direction,
                "step_angle_rad": step_angle_rad,
                "energized_stiffness_n_m_rad": energized_stiffness_n_m_rad,
                "detent_stiffness_n_m_rad": detent_stiffness_n_m_rad,
                "pulse_torque_n_m": pulse_torque_n_m,
                "settle_s": settle_s,
                "record_periods": record_periods,
                "oversampling": oversampling,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["stepper_drive"], d.pop("kind"))
        if kind != "stepper_drive":
            raise ValueError(f"kind must match const 'stepper_drive', got '{kind}'")

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        pulse_rate_hz = d.pop("pulse_rate_hz")

        pulse_width_s = d.pop("pulse_width_s")

        motor_model = StepperDriveModelBodyMotorModel(d.pop("motor_model"))

        motor_inertia_kg_m2 = d.pop("motor_inertia_kg_m2")

        load_inertia_kg_m2 = d.pop("load_inertia_kg_m2")

        gear_stiffness_n_m_rad = d.pop("gear_stiffness_n_m_rad")

        gear_damping_n_m_s_rad = d.pop("gear_damping_n_m_s_rad")

        gear_ratio = d.pop("gear_ratio")

        motor_damping_n_m_s_rad = d.pop("motor_damping_n_m_s_rad")

        load_damping_n_m_s_rad = d.pop("load_damping_n_m_s_rad")

        direction = StepperDriveModelBodyDirection(d.pop("direction"))

        step_angle_rad = d.pop("step_angle_rad")

        energized_stiffness_n_m_rad = d.pop("energized_stiffness_n_m_rad")

        detent_stiffness_n_m_rad = d.pop("detent_stiffness_n_m_rad")

        pulse_torque_n_m = d.pop("pulse_torque_n_m")

        settle_s = d.pop("settle_s")

        record_periods = d.pop("record_periods")

        oversampling = d.pop("oversampling")

        stepper_drive_model_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            pulse_rate_hz=pulse_rate_hz,
            pulse_width_s=pulse_width_s,
            motor_model=motor_model,
            motor_inertia_kg_m2=motor_inertia_kg_m2,
            load_inertia_kg_m2=load_inertia_kg_m2,
            gear_stiffness_n_m_rad=gear_stiffness_n_m_rad,
            gear_damping_n_m_s_rad=gear_damping_n_m_s_rad,
            gear_ratio=gear_ratio,
            motor_damping_n_m_s_rad=motor_damping_n_m_s_rad,
            load_damping_n_m_s_rad=load_damping_n_m_s_rad,
            direction=direction,
            step_angle_rad=step_angle_rad,
            energized_stiffness_n_m_rad=energized_stiffness_n_m_rad,
            detent_stiffness_n_m_rad=detent_stiffness_n_m_rad,
            pulse_torque_n_m=pulse_torque_n_m,
            settle_s=settle_s,
            record_periods=record_periods,
            oversampling=oversampling,
        )

        return stepper_drive_model_body
