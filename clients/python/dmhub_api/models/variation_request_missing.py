from enum import StrEnum


class VariationRequestMissing(StrEnum):
    SKIP = "skip"
    ZERO = "zero"

    def __str__(self) -> str:
        return str(self.value)
