from enum import StrEnum


class WaterfallBuildMode(StrEnum):
    PER_ORDER = "per_order"
    PER_SPEED = "per_speed"

    def __str__(self) -> str:
        return str(self.value)
