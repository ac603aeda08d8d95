from enum import StrEnum


class CryocoolerPairModelSentMethod(StrEnum):
    HARMONIC_BALANCE = "harmonic_balance"
    TIME_INTEGRATION = "time_integration"

    def __str__(self) -> str:
        return str(self.value)
