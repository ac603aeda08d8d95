from enum import StrEnum


class ModelsVersionsExportFormat(StrEnum):
    BDF = "bdf"
    CSV = "csv"
    H5 = "h5"
    JSON = "json"
    MAT = "mat"

    def __str__(self) -> str:
        return str(self.value)
