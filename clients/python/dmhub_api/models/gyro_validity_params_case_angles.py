from enum import StrEnum


class GyroValidityParamsCaseAngles(StrEnum):
    EQ_2_23 = "eq_2_23"
    PROJECTION = "projection"
    TILT_VECTOR = "tilt_vector"

    def __str__(self) -> str:
        return str(self.value)
