from enum import StrEnum


class StabilityRequirementMetric(StrEnum):
    JITTER = "jitter"
    RMS = "rms"
    STABILITY = "stability"
    WINDOWED_MEAN = "windowed_mean"
    WINDOWED_STABILITY = "windowed_stability"

    def __str__(self) -> str:
        return str(self.value)
