from enum import StrEnum


class CryocoolerPairModelBodyMethod(StrEnum):
    HARMONIC_BALANCE = "harmonic_balance"
    TIME_INTEGRATION = "time_integration"

    def __str__(self) -> str:
        return str(self.value)
