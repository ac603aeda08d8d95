from enum import StrEnum


class StatisticsParamsSpikeScope(StrEnum):
    ALL = "all"
    PEAKS = "peaks"

    def __str__(self) -> str:
        return str(self.value)
