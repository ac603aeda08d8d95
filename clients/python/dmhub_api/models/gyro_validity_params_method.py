from enum import StrEnum


class GyroValidityParamsMethod(StrEnum):
    DOP853 = "DOP853"
    RADAU = "Radau"

    def __str__(self) -> str:
        return str(self.value)
