from enum import StrEnum


class ContinuousSpectrumSentForm(StrEnum):
    AMPLITUDE_PHASE = "amplitude_phase"
    NARROWBAND_RMS = "narrowband_rms"
    PSD = "psd"

    def __str__(self) -> str:
        return str(self.value)
