from enum import StrEnum


class WheelAnalyticalModelBodySense(StrEnum):
    BACKWARD = "backward"
    FORWARD = "forward"
    PLANAR = "planar"

    def __str__(self) -> str:
        return str(self.value)
