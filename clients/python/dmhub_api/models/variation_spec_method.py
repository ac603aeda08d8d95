from enum import StrEnum


class VariationSpecMethod(StrEnum):
    MARGIN = "margin"
    MEANK_SIGMA = "mean+k-sigma"
    RMS = "rms"
    WORST_CASE = "worst-case"

    def __str__(self) -> str:
        return str(self.value)
