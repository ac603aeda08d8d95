from enum import StrEnum


class WheelAnalyticalModelSentSpeedUnit(StrEnum):
    HZ = "Hz"
    RADS = "rad/s"

    def __str__(self) -> str:
        return str(self.value)
