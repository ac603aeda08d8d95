from enum import StrEnum


class SpectrumSummaryAmplitudeScalingType0(StrEnum):
    PEAK = "peak"
    PEAK_TO_PEAK = "peak_to_peak"
    RMS = "rms"

    def __str__(self) -> str:
        return str(self.value)
