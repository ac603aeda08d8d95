from enum import StrEnum


class IsolatorIdentifyReadKind(StrEnum):
    COMPLEX = "complex"
    MAGNITUDE = "magnitude"

    def __str__(self) -> str:
        return str(self.value)
