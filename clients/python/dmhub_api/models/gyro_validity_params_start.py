from enum import StrEnum


class GyroValidityParamsStart(StrEnum):
    AT_REST = "at_rest"
    INERTIALLY_FIXED = "inertially_fixed"

    def __str__(self) -> str:
        return str(self.value)
