from enum import StrEnum


class DynamicMassRequestRole(StrEnum):
    SOURCE = "source"
    STRUCTURE = "structure"

    def __str__(self) -> str:
        return str(self.value)
