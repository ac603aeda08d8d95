from enum import StrEnum


class DynamicsResultsFigureViewType0(StrEnum):
    AMPLIFICATION = "amplification"
    AMPLITUDE = "amplitude"
    LINES = "lines"
    SPECTRUM = "spectrum"
    TIME_SERIES = "time_series"

    def __str__(self) -> str:
        return str(self.value)
