from enum import StrEnum


class DynamicMassRequestDofType0Item(StrEnum):
    ROTATION = "rotation"
    TRANSLATION = "translation"

    def __str__(self) -> str:
        return str(self.value)
