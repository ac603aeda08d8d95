from enum import StrEnum


class DynamicMassReadDofItem(StrEnum):
    ROTATION = "rotation"
    TRANSLATION = "translation"

    def __str__(self) -> str:
        return str(self.value)
