from enum import StrEnum


class JobReadKind(StrEnum):
    COMPLIANCE = "compliance"
    DYNAMICS_EVALUATE = "dynamics_evaluate"
    GYRO_VALIDITY = "gyro_validity"
    LINES = "lines"
    SPECTROGRAM = "spectrogram"
    SPECTRUM = "spectrum"
    STATISTICS = "statistics"
    TRANSFER = "transfer"
    WATERFALL = "waterfall"
    WHEEL_FIT = "wheel_fit"

    def __str__(self) -> str:
        return str(self.value)
