from enum import StrEnum


class DynamicMassReadRole(StrEnum):
    SOURCE = "source"
    STRUCTURE = "structure"

    def __str__(self) -> str:
        return str(self.value)
