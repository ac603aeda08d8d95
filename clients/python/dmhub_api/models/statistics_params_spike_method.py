from enum import StrEnum


class StatisticsParamsSpikeMethod(StrEnum):
    HAMPEL = "hampel"
    MAD = "mad"
    NONE = "none"

    def __str__(self) -> str:
        return str(self.value)
