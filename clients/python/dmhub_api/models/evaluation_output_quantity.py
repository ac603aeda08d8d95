from enum import StrEnum


class EvaluationOutputQuantity(StrEnum):
    ACCELERATION = "acceleration"
    LOS_ANGLE = "los_angle"

    def __str__(self) -> str:
        return str(self.value)
