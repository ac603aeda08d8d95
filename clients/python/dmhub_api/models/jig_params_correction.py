from enum import StrEnum


class JigParamsCorrection(StrEnum):
    MATRIX = "matrix"
    PER_AXIS_GAIN = "per-axis-gain"

    def __str__(self) -> str:
        return str(self.value)
