from enum import StrEnum


class BearingFrequenciesReadRotatingRing(StrEnum):
    INNER = "inner"
    OUTER = "outer"

    def __str__(self) -> str:
        return str(self.value)
