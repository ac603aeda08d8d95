from enum import StrEnum


class ModelsVersionsFigureQuantity(StrEnum):
    LINE_0P = "line_0p"
    LINE_RMS = "line_rms"
    NARROWBAND_RMS = "narrowband_rms"
    PSD = "psd"

    def __str__(self) -> str:
        return str(self.value)
