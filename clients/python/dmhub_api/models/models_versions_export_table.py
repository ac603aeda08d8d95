from enum import StrEnum


class ModelsVersionsExportTable(StrEnum):
    CROSS_SPECTRA = "cross_spectra"
    REPRESENTATION = "representation"

    def __str__(self) -> str:
        return str(self.value)
