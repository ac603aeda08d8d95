from enum import StrEnum


class CampbellCrossingReadBranch(StrEnum):
    BACKWARD = "backward"
    FORWARD = "forward"
    RADIAL = "radial"

    def __str__(self) -> str:
        return str(self.value)
