from enum import StrEnum


class WheelFitParamsModeModel(StrEnum):
    AUTO = "auto"
    EXCLUDE = "exclude"
    FIT = "fit"

    def __str__(self) -> str:
        return str(self.value)
