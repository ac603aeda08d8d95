from enum import StrEnum


class AirBearingAxisAxis(StrEnum):
    RX = "rx"
    RY = "ry"
    RZ = "rz"
    X = "x"
    Y = "y"
    Z = "z"

    def __str__(self) -> str:
        return str(self.value)
