from enum import StrEnum


class ModelsVersionsSpeedFigureColourScale(StrEnum):
    DB = "db"
    LINEAR = "linear"

    def __str__(self) -> str:
        return str(self.value)
