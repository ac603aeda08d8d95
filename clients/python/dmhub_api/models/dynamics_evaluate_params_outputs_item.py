from enum import StrEnum


class DynamicsEvaluateParamsOutputsItem(StrEnum):
    LINES = "lines"
    SPECTRUM = "spectrum"
    TIME_SERIES = "time_series"

    def __str__(self) -> str:
        return str(self.value)
