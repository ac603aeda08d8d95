from enum import StrEnum


class AnchorInFigureType0(StrEnum):
    LINES = "lines"
    SPECTRUM = "spectrum"
    SPEED = "speed"
    SPEED_MAP = "speed_map"

    def __str__(self) -> str:
        return str(self.value)
