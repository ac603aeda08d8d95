from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.stepper_request_direction import StepperRequestDirection
from ..models.stepper_request_motor_model import StepperRequestMotorModel
from ..types import UNSET, Unset

T = TypeVar("T", bound="StepperRequest")


@_attrs_define
class StepperRequest:
    """A pulse train through a spring–damper gear (§10.4): the torque waveform and its lines.

    Attributes:
        pulse_rate_hz (float):
        pulse_width_s (float):
        motor_model (StepperRequestMotorModel):
        motor_inertia_kg_m2 (float):
        load_inertia_kg_m2 (float):
        gear_stiffness_n_m_rad (float):
        gear_damping_n_m_s_rad (float):
        axis (str | Unset):  Default: 'Mz'.
        gear_ratio (float | Unset):  Default: 1.0.
        motor_damping_n_m_s_rad (float | Unset):  Default: 0.0.
        load_damping_n_m_s_rad (float | Unset):  Default: 0.0.
        direction (StepperRequestDirection | Unset):  Default: StepperRequestDirection.CW.
        step_angle_rad (float | Unset): motor-side step angle [rad] Default: 0.0.
        energized_stiffness_n_m_rad (float | Unset):  Default: 0.0.
        detent_stiffness_n_m_rad (float | Unset):  Default: 0.0.
        pulse_torque_n_m (float | Unset):  Default: 0.0.
        settle_s (float | Unset):  Default: 5.0.
        record_periods (int | Unset):  Default: 4.
        oversampling (int | Unset):  Default: 32.
        fs_hz (float | Unset): sampling of the waveform [Hz] Default: 3000.0.
        duration_s (float | Unset): waveform length from rest [s] Default: 1.0.
        f_max_hz (float | Unset): highest line [Hz] Default: 250.0.
        max_points (int | Unset): waveform points returned Default: 4000.
    """

    pulse_rate_hz: float
    pulse_width_s: float
    motor_model: StepperRequestMotorModel
    motor_inertia_kg_m2: float
    load_inertia_kg_m2: float
    gear_stiffness_n_m_rad: float
    gear_damping_n_m_s_rad: float
    axis: str | Unset = "Mz"
    gear_ratio: float | Unset = 1.0
    motor_damping_n_m_s_rad: float | Unset = 0.0
    load_damping_n_m_s_rad: float | Unset = 0.0
    direction: StepperRequestDirection | Unset = StepperRequestDirection.CW
    step_angle_rad: float | Unset = 0.0
    energized_stiffness_n_m_rad: float | Unset = 0.0
    detent_stiffness_n_m_rad: float | Unset = 0.0
    pulse_torque_n_m: float | Unset = 0.0
    settle_s: float | Unset = 5.0
    record_periods: int | Unset = 4
    oversampling: int | Unset = 32
    fs_hz: float | Unset = 3000.0
    duration_s: float | Unset = 1.0
    f_max_hz: float | Unset = 250.0
    max_points: int | Unset = 4000

    def to_dict(self) -> dict[str, Any]:
        pulse_rate_hz = self.pulse_rate_hz

        pulse_width_s = self.pulse_width_s

        motor_model = self.motor_model.value

        motor_inertia_kg_m2 = self.motor_inertia_kg_m2

        load_inertia_kg_m2 = self.load_inertia_kg_m2

        gear_stiffness_n_m_rad = self.gear_stiffness_n_m_rad

        gear_damping_n_m_s_rad = self.gear_damping_n_m_s_rad

        axis = self.axis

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

        fs_hz = self.fs_hz

        duration_s = self.duration_s

        f_max_hz = self.f_max_hz

        max_points = self.max_points

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pulse_rate_hz": pulse_rate_hz,
                "pulse_width_s": pulse_width_s,
                "motor_model": motor_model,
                "motor_inertia_kg_m2": motor_inertia_kg_m2,
                "load_inertia_kg_m2": load_inertia_kg_m2,
                "gear_stiffness_n_m_rad": gear_stiffness_n_m_rad,
                "gear_damping_n_m_s_rad": gear_damping_n_m_s_rad,
            }
        )
        if axis is not UNSET:
            field_dict["axis"] = axis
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
        if fs_hz is not UNSET:
            field_dict["fs_hz"] = fs_hz
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz
        if max_points is not UNSET:
            field_dict["max_points"] = max_points

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        pulse_rate_hz = d.pop("pulse_rate_hz")

        pulse_width_s = d.pop("pulse_width_s")

        motor_model = StepperRequestMotorModel(d.pop("motor_model"))

        motor_inertia_kg_m2 = d.pop("motor_inertia_kg_m2")

        load_inertia_kg_m2 = d.pop("load_inertia_kg_m2")

        gear_stiffness_n_m_rad = d.pop("gear_stiffness_n_m_rad")

        gear_damping_n_m_s_rad = d.pop("gear_damping_n_m_s_rad")

        axis = d.pop("axis", UNSET)

        gear_ratio = d.pop("gear_ratio", UNSET)

        motor_damping_n_m_s_rad = d.pop("motor_damping_n_m_s_rad", UNSET)

        load_damping_n_m_s_rad = d.pop("load_damping_n_m_s_rad", UNSET)

        _direction = d.pop("direction", UNSET)
        direction: StepperRequestDirection | Unset
        if isinstance(_direction, Unset):
            direction = UNSET
        else:
            direction = StepperRequestDirection(_direction)

        step_angle_rad = d.pop("step_angle_rad", UNSET)

        energized_stiffness_n_m_rad = d.pop("energized_stiffness_n_m_rad", UNSET)

        detent_stiffness_n_m_rad = d.pop("detent_stiffness_n_m_rad", UNSET)

        pulse_torque_n_m = d.pop("pulse_torque_n_m", UNSET)

        settle_s = d.pop("settle_s", UNSET)

        record_periods = d.pop("record_periods", UNSET)

        oversampling = d.pop("oversampling", UNSET)

        fs_hz = d.pop("fs_hz", UNSET)

        duration_s = d.pop("duration_s", UNSET)

        f_max_hz = d.pop("f_max_hz", UNSET)

        max_points = d.pop("max_points", UNSET)

        stepper_request = cls(
            pulse_rate_hz=pulse_rate_hz,
            pulse_width_s=pulse_width_s,
            motor_model=motor_model,
            motor_inertia_kg_m2=motor_inertia_kg_m2,
            load_inertia_kg_m2=load_inertia_kg_m2,
            gear_stiffness_n_m_rad=gear_stiffness_n_m_rad,
            gear_damping_n_m_s_rad=gear_damping_n_m_s_rad,
            axis=axis,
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
            fs_hz=fs_hz,
            duration_s=duration_s,
            f_max_hz=f_max_hz,
            max_points=max_points,
        )

        return stepper_request
