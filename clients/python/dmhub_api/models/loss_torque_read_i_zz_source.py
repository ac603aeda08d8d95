from enum import StrEnum


class LossTorqueReadIZzSource(StrEnum):
    BODY = "body"
    EQUIPMENT = "equipment"

    def __str__(self) -> str:
        return str(self.value)
