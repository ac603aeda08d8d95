from enum import StrEnum


class StepperDriveModelSentMotorModel(StrEnum):
    MAGNETIC_SPRING = "magnetic_spring"
    TORQUE_DOUBLET = "torque_doublet"
    TORQUE_PULSE = "torque_pulse"

    def __str__(self) -> str:
        return str(self.value)
