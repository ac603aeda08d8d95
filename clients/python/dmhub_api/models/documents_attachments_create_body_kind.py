from enum import StrEnum


class DocumentsAttachmentsCreateBodyKind(StrEnum):
    CERTIFICATE = "certificate"
    DRAWING = "drawing"
    OTHER = "other"
    REPORT = "report"

    def __str__(self) -> str:
        return str(self.value)
