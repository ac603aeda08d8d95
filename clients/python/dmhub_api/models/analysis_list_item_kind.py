from enum import StrEnum


class AnalysisListItemKind(StrEnum):
    LINES = "lines"
    SPECTROGRAM = "spectrogram"
    SPECTRUM = "spectrum"
    STATISTICS = "statistics"
    TRANSFER = "transfer"
    WATERFALL = "waterfall"

    def __str__(self) -> str:
        return str(self.value)
