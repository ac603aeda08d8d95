from enum import StrEnum


class UploadReadState(StrEnum):
    FAILED = "failed"
    INGESTED = "ingested"
    NEEDS_MAPPING = "needs_mapping"
    RECEIVING = "receiving"

    def __str__(self) -> str:
        return str(self.value)
