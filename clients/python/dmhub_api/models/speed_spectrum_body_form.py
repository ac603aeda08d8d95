from enum import StrEnum


class SpeedSpectrumBodyForm(StrEnum):
    NARROWBAND_RMS = "narrowband_rms"
    PSD = "psd"

    def __str__(self) -> str:
        return str(self.value)
