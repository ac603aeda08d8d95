from enum import StrEnum


class DynamicsResultsDataFormat(StrEnum):
    CSV = "csv"
    H5 = "h5"

    def __str__(self) -> str:
        return str(self.value)
