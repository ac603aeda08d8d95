from enum import StrEnum


class CampbellRequestSpeedUnit(StrEnum):
    HZ = "Hz"
    RADS = "rad/s"
    RPM = "rpm"

    def __str__(self) -> str:
        return str(self.value)
