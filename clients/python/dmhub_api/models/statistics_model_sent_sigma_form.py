from enum import StrEnum


class StatisticsModelSentSigmaForm(StrEnum):
    SET = "set"
    TIME_SERIES = "time-series"

    def __str__(self) -> str:
        return str(self.value)
