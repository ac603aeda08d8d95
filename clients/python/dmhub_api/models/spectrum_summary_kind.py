from enum import StrEnum


class SpectrumSummaryKind(StrEnum):
    AUTOSPECTRUM = "autospectrum"
    CROSS_SPECTRUM = "cross_spectrum"
    FRF = "frf"
    PSD = "psd"
    SPECTRUM = "spectrum"

    def __str__(self) -> str:
        return str(self.value)
