from enum import StrEnum


class EvaluationOutputUnit(StrEnum):
    MS2 = "m/s^2"
    RAD = "rad"

    def __str__(self) -> str:
        return str(self.value)
