from enum import StrEnum


class DynamicsResultListItemKind(StrEnum):
    DYNAMICS_EVALUATE = "dynamics_evaluate"
    GYRO_VALIDITY = "gyro_validity"
    WHEEL_FIT = "wheel_fit"

    def __str__(self) -> str:
        return str(self.value)
