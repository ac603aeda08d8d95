from enum import StrEnum


class WheelAnalyticalModelSentSense(StrEnum):
    BACKWARD = "backward"
    FORWARD = "forward"
    PLANAR = "planar"

    def __str__(self) -> str:
        return str(self.value)
