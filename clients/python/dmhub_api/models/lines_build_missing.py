from enum import StrEnum


class LinesBuildMissing(StrEnum):
    SKIP = "skip"
    ZERO = "zero"

    def __str__(self) -> str:
        return str(self.value)
