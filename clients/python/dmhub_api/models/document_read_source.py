from enum import StrEnum


class DocumentReadSource(StrEnum):
    PREVIOUS_VERSION = "previous_version"
    STORED = "stored"
    TEMPLATE = "template"

    def __str__(self) -> str:
        return str(self.value)
