from enum import StrEnum


class OperatingConditionDirectionType0(StrEnum):
    CCW = "ccw"
    CW = "cw"

    def __str__(self) -> str:
        return str(self.value)
