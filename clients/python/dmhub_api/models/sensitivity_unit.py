from enum import StrEnum


class SensitivityUnit(StrEnum):
    MVN = "mV/N"
    MVN_M = "mV/(N m)"
    PCN = "pC/N"
    PCN_M = "pC/(N m)"
    VN = "V/N"

    def __str__(self) -> str:
        return str(self.value)
