from enum import StrEnum


class AnchorReadKind(StrEnum):
    AXIS = "axis"
    FIGURE = "figure"
    FREQUENCY_RANGE = "frequency_range"
    LINE = "line"
    SECTION = "section"

    def __str__(self) -> str:
        return str(self.value)
