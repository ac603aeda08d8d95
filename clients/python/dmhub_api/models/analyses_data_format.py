from enum import StrEnum


class AnalysesDataFormat(StrEnum):
    CSV = "csv"
    H5 = "h5"

    def __str__(self) -> str:
        return str(self.value)
