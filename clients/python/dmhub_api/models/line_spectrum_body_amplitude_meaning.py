from enum import StrEnum


class LineSpectrumBodyAmplitudeMeaning(StrEnum):
    RMS = "rms"
    VALUE_0 = "0-p worst window"
    VALUE_1 = "3sigma"

    def __str__(self) -> str:
        return str(self.value)
