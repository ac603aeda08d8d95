from enum import StrEnum


class WheelAnalyticalModelBodyTransmitted(StrEnum):
    SPRING_AND_DAMPER = "spring_and_damper"
    SPRING_ONLY = "spring_only"

    def __str__(self) -> str:
        return str(self.value)
