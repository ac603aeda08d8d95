from enum import StrEnum


class ContinuousSpectrumBodyInterpolation(StrEnum):
    LINEAR = "linear"
    LOG_LOG = "log-log"

    def __str__(self) -> str:
        return str(self.value)
