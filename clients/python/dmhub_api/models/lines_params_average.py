from enum import StrEnum


class LinesParamsAverage(StrEnum):
    MAX_HOLD = "max-hold"
    MEAN = "mean"
    MEDIAN = "median"

    def __str__(self) -> str:
        return str(self.value)
