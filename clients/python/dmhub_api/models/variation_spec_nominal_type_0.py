from enum import StrEnum


class VariationSpecNominalType0(StrEnum):
    MEAN = "mean"
    MEDIAN = "median"
    WORST_CASE = "worst-case"

    def __str__(self) -> str:
        return str(self.value)
