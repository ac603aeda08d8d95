from enum import StrEnum


class BudgetParamsSummation(StrEnum):
    COHERENT_WORST = "coherent_worst"
    POWER = "power"

    def __str__(self) -> str:
        return str(self.value)
