from enum import StrEnum


class IdealWaveformModelSentShape(StrEnum):
    IMPULSE = "impulse"
    RAMP = "ramp"
    RECTANGULAR = "rectangular"
    STEP = "step"
    TRAPEZOIDAL = "trapezoidal"

    def __str__(self) -> str:
        return str(self.value)
