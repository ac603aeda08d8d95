from enum import StrEnum


class MassPropertiesInertiaAbout(StrEnum):
    CG = "cg"
    REFERENCE_POINT = "reference_point"

    def __str__(self) -> str:
        return str(self.value)
