from enum import StrEnum


class IdealWaveformModelBodyShape(StrEnum):
    IMPULSE = "impulse"
    RAMP = "ramp"
    RECTANGULAR = "rectangular"
    STEP = "step"
    TRAPEZOIDAL = "trapezoidal"

    def __str__(self) -> str:
        return str(self.value)
