from enum import StrEnum


class BudgetParamsCoupling(StrEnum):
    DYNAMIC_MASS = "dynamic_mass"
    NONE = "none"

    def __str__(self) -> str:
        return str(self.value)
