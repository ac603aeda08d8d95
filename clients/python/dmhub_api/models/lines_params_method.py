from enum import StrEnum


class LinesParamsMethod(StrEnum):
    LSQ = "lsq"
    PSD = "psd"

    def __str__(self) -> str:
        return str(self.value)
