from enum import StrEnum


class AnalysesFigureViewType0(StrEnum):
    MOVING = "moving"
    SERIES = "series"

    def __str__(self) -> str:
        return str(self.value)
