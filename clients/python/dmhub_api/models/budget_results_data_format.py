from enum import StrEnum


class BudgetResultsDataFormat(StrEnum):
    CSV = "csv"
    HDF5 = "hdf5"

    def __str__(self) -> str:
        return str(self.value)
