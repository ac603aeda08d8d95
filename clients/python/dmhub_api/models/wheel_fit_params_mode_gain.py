from enum import StrEnum


class WheelFitParamsModeGain(StrEnum):
    COMPLIANCE = "compliance"
    TRANSMISSIBILITY = "transmissibility"

    def __str__(self) -> str:
        return str(self.value)
