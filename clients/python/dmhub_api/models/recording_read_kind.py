from enum import StrEnum


class RecordingReadKind(StrEnum):
    FRF = "frf"
    INTERFACE = "interface"
    SPECTRUM = "spectrum"
    UPLOADED = "uploaded"

    def __str__(self) -> str:
        return str(self.value)
