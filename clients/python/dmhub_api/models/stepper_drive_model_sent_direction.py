from enum import StrEnum


class StepperDriveModelSentDirection(StrEnum):
    CCW = "ccw"
    CW = "cw"

    def __str__(self) -> str:
        return str(self.value)
