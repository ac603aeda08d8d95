from enum import StrEnum


class ZeroCrossingReadSpeedUnit(StrEnum):
    RADS = "rad/s"
    RPM = "rpm"

    def __str__(self) -> str:
        return str(self.value)
