from enum import StrEnum


class IsolatorIdentifyReadMethod(StrEnum):
    HALF_POWER = "half_power"
    LEAST_SQUARES = "least_squares"

    def __str__(self) -> str:
        return str(self.value)
