from enum import StrEnum


class GyroValidityParamsReference(StrEnum):
    LAGRANGE = "lagrange"
    MEMO = "memo"

    def __str__(self) -> str:
        return str(self.value)
