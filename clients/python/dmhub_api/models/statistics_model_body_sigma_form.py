from enum import StrEnum


class StatisticsModelBodySigmaForm(StrEnum):
    SET = "set"
    TIME_SERIES = "time-series"

    def __str__(self) -> str:
        return str(self.value)
