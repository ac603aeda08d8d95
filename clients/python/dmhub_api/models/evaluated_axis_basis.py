from enum import StrEnum


class EvaluatedAxisBasis(StrEnum):
    BINS = "bins"
    LINES = "lines"

    def __str__(self) -> str:
        return str(self.value)
