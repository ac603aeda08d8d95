from enum import StrEnum


class CryocoolerPropertiesUnit(StrEnum):
    BOTH = "both"
    COMPRESSOR = "compressor"
    EXPANDER = "expander"

    def __str__(self) -> str:
        return str(self.value)
