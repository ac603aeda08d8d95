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

from ..models.stepper_drive_model_sent_direction import StepperDriveModelSentDirection
from ..models.stepper_drive_model_sent_motor_model import (
    StepperDriveModelSentMotorModel,
)
from ..types import UNSET, Unset

T = TypeVar("T", bound="StepperDriveModelSent")


@_attrs_define
class StepperDriveModelSent:
    """``stepper_drive``: Stepping-motor paddle / antenna drive (§6.3.3 fig. 6.3.3-2, §10.4): pulse train → gear → torque.

    Attributes:
        kind (Literal['stepper_drive']): the representation kind (the discriminator)
        axis (str): component (the drive axis torque, usually Mz)
        unit (str): N m
        pulse_rate_hz (float): drive pulses per second [Hz] (1/15.6 ms = 64.1 Hz in slew)
        pulse_width_s (float): pulse width [s] (<= 1/pulse_rate_hz)
        motor_model (StepperDriveModelSentMotorModel): 'magnetic_spring', 'torque_pulse' or 'torque_doublet'
        motor_inertia_kg_m2 (float): motor rotor inertia J_m [kg m²]
        load_inertia_kg_m2 (float): load (paddle, antenna) inertia J_L [kg m²]
        gear_stiffness_n_m_rad (float): gear torsional stiffness k_g, output side [N m/rad]
        gear_damping_n_m_s_rad (float): gear damping c_g, output side [N m s/rad]
        version (int | Unset): layout of the object Default: 1.
        gear_ratio (float | Unset): N: motor turns per output turn Default: 1.0.
        motor_damping_n_m_s_rad (float | Unset): motor damping to the housing [N m s/rad] Default: 0.0.
        load_damping_n_m_s_rad (float | Unset): load damping to the housing [N m s/rad] Default: 0.0.
        direction (StepperDriveModelSentDirection | Unset): 'cw' or 'ccw' Default: StepperDriveModelSentDirection.CW.
        step_angle_rad (float | Unset): motor-side step angle [rad] (magnetic_spring) Default: 0.0.
        energized_stiffness_n_m_rad (float | Unset): magnetic stiffness while a pulse is applied [N m/rad] Default: 0.0.
        detent_stiffness_n_m_rad (float | Unset): detent stiffness between pulses [N m/rad] Default: 0.0.
        pulse_torque_n_m (float | Unset): torque of each pulse [N m] (torque_pulse, torque_doublet) Default: 0.0.
        settle_s (float | Unset): simulated start-up discarded before the steady-state lines [s] Default: 5.0.
        record_periods (int | Unset): pulse periods the lines are computed over Default: 4.
        oversampling (int | Unset): simulation rate for lines, as a multiple of the highest line Default: 32.
    """

    kind: Literal["stepper_drive"]
    axis: str
    unit: str
    pulse_rate_hz: float
    pulse_width_s: float
    motor_model: StepperDriveModelSentMotorModel
    motor_inertia_kg_m2: float
    load_inertia_kg_m2: float
    gear_stiffness_n_m_rad: float
    gear_damping_n_m_s_rad: float
    version: int | Unset = 1
    gear_ratio: float | Unset = 1.0
    motor_damping_n_m_s_rad: float | Unset = 0.0
    load_damping_n_m_s_rad: float | Unset = 0.0
    direction: StepperDriveModelSentDirection | Unset = (
        StepperDriveModelSentDirection.CW
    )
    step_angle_rad: float | Unset = 0.0
    energized_stiffness_n_m_rad: float | Unset = 0.0
    detent_stiffness_n_m_rad: float | Unset = 0.0
    pulse_torque_n_m: float | Unset = 0.0
    settle_s: float | Unset = 5.0
    record_periods: int | Unset = 4
    oversampling: int | Unset = 32

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        pulse_rate_hz = self.pulse_rate_hz

        pulse_width_s = self.pulse_width_s

        motor_model = self.motor_model.value

        motor_inertia_kg_m2 = self.motor_inertia_kg_m2

        load_inertia_kg_m2 = self.load_inertia_kg_m2

        gear_stiffness_n_m_rad = self.gear_stiffness_n_m_rad

        gear_damping_n_m_s_rad = self.gear_damping_n_m_s_rad

        version = self.version

        gear_ratio = self.gear_ratio

        motor_damping_n_m_s_rad = self.motor_damping_n_m_s_rad

        load_damping_n_m_s_rad = self.load_damping_n_m_s_rad

        direction: str | Unset = UNSET
        if not isinstance(self.direction, Unset):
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
                "axis": axis,
                "unit": unit,
                "pulse_rate_hz": pulse_rate_hz,
                "pulse_width_s": pulse_width_s,
                "motor_model": motor_model,
                "motor_inertia_kg_m2": motor_inertia_kg_m2,
                "load_inertia_kg_m2": load_inertia_kg_m2,
                "gear_stiffness_n_m_rad": gear_stiffness_n_m_rad,
                "gear_damping_n_m_s_rad": gear_damping_n_m_s_rad,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if gear_ratio is not UNSET:
            field_dict["gear_ratio"] = gear_ratio
        if motor_damping_n_m_s_rad is not UNSET:
            field_dict["motor_damping_n_m_s_rad"] = motor_damping_n_m_s_rad
        if load_damping_n_m_s_rad is not UNSET:
            field_dict["load_damping_n_m_s_rad"] = load_damping_n_m_s_rad
        if direction is not UNSET:
            field_dict["direction"] = direction
        if step_angle_rad is not UNSET:
            field_dict["step_angle_rad"] = step_angle_rad
        if energized_stiffness_n_m_rad is not UNSET:
            field_dict["energized_stiffness_n_m_rad"] = energized_stiffness_n_m_rad
        if detent_stiffness_n_m_rad is not UNSET:
            field_dict["detent_stiffness_n_m_rad"] = detent_stiffness_n_m_rad
        if pulse_torque_n_m is not UNSET:
            field_dict["pulse_torque_n_m"] = pulse_torque_n_m
        if settle_s is not UNSET:
            field_dict["settle_s"] = settle_s
        if record_periods is not UNSET:
            field_dict["record_periods"] = record_periods
        if oversampling is not UNSET:
            field_dict["oversampling"] = oversampling

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["stepper_drive"], d.pop("kind"))
        if kind != "stepper_drive":
            raise ValueError(f"kind must match const 'stepper_drive', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        pulse_rate_hz = d.pop("pulse_rate_hz")

        pulse_width_s = d.pop("pulse_width_s")

        motor_model = StepperDriveModelSentMotorModel(d.pop("motor_model"))

        motor_inertia_kg_m2 = d.pop("motor_inertia_kg_m2")

        load_inertia_kg_m2 = d.pop("load_inertia_kg_m2")

        gear_stiffness_n_m_rad = d.pop("gear_stiffness_n_m_rad")

        gear_damping_n_m_s_rad = d.pop("gear_damping_n_m_s_rad")

        version = d.pop("version", UNSET)

        gear_ratio = d.pop("gear_ratio", UNSET)

        motor_damping_n_m_s_rad = d.pop("motor_damping_n_m_s_rad", UNSET)

        load_damping_n_m_s_rad = d.pop("load_damping_n_m_s_rad", UNSET)

        _direction = d.pop("direction", UNSET)
        direction: StepperDriveModelSentDirection | Unset
        if isinstance(_direction, Unset):
            direction = UNSET
        else:
            direction = StepperDriveModelSentDirection(_direction)

        step_angle_rad = d.pop("step_angle_rad", UNSET)

        energized_stiffness_n_m_rad = d.pop("energized_stiffness_n_m_rad", UNSET)

        detent_stiffness_n_m_rad = d.pop("detent_stiffness_n_m_rad", UNSET)

        pulse_torque_n_m = d.pop("pulse_torque_n_m", UNSET)

        settle_s = d.pop("settle_s", UNSET)

        record_periods = d.pop("record_periods", UNSET)

        oversampling = d.pop("oversampling", UNSET)

        stepper_drive_model_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            pulse_rate_hz=pulse_rate_hz,
            pulse_width_s=pulse_width_s,
            motor_model=motor_model,
            motor_inertia_kg_m2=motor_inertia_kg_m2,
            load_inertia_kg_m2=load_inertia_kg_m2,
            gear_stiffness_n_m_rad=gear_stiffness_n_m_rad,
            gear_damping_n_m_s_rad=gear_damping_n_m_s_rad,
            version=version,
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

        return stepper_drive_model_sent
