from enum import StrEnum


class Role(StrEnum):
    ADMIN = "admin"
    REVIEWER = "reviewer"
    SUPPLIER = "supplier"
    VIEWER = "viewer"

    def __str__(self) -> str:
        return str(self.value)
