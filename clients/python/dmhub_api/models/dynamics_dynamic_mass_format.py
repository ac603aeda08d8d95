from enum import StrEnum


class DynamicsDynamicMassFormat(StrEnum):
    H5 = "h5"
    JSON = "json"

    def __str__(self) -> str:
        return str(self.value)
