from enum import StrEnum


class LinesParamsRefine(StrEnum):
    CENTROID = "centroid"
    PARABOLIC_LOG = "parabolic-log"

    def __str__(self) -> str:
        return str(self.value)
