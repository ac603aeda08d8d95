from enum import StrEnum


class ContinuousSpectrumBodyForm(StrEnum):
    AMPLITUDE_PHASE = "amplitude_phase"
    NARROWBAND_RMS = "narrowband_rms"
    PSD = "psd"

    def __str__(self) -> str:
        return str(self.value)
