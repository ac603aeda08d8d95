from enum import StrEnum


class ZeroCrossingRequestSpeedUnitType0(StrEnum):
    RADS = "rad/s"
    RPM = "rpm"

    def __str__(self) -> str:
        return str(self.value)
