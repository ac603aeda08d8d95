from enum import StrEnum


class OperatingConditionEnvironmentPhase(StrEnum):
    AFTER_ENVIRONMENTAL_TEST = "after_environmental_test"
    INITIAL = "initial"

    def __str__(self) -> str:
        return str(self.value)
