from enum import StrEnum


class DynamicsEvaluateParamsLineQuantity(StrEnum):
    LINE_0P = "line_0p"
    LINE_RMS = "line_rms"

    def __str__(self) -> str:
        return str(self.value)
