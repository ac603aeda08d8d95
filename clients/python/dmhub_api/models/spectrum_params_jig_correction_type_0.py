from enum import StrEnum


class SpectrumParamsJigCorrectionType0(StrEnum):
    MATRIX = "matrix"
    PER_AXIS_GAIN = "per-axis-gain"

    def __str__(self) -> str:
        return str(self.value)
