from enum import StrEnum


class LinesParamsFloorEstimator(StrEnum):
    MEAN = "mean"
    MEDIAN = "median"

    def __str__(self) -> str:
        return str(self.value)
