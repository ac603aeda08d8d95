from enum import StrEnum


class RunReadRole(StrEnum):
    BACKGROUND = "background"
    OPERATING = "operating"

    def __str__(self) -> str:
        return str(self.value)
