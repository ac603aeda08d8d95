from enum import StrEnum


class DynamicsBearingFrequenciesRotatingRingType0(StrEnum):
    INNER = "inner"
    OUTER = "outer"

    def __str__(self) -> str:
        return str(self.value)
