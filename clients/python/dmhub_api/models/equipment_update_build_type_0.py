from enum import StrEnum


class EquipmentUpdateBuildType0(StrEnum):
    EM = "EM"
    FM = "FM"
    PFM = "PFM"
    QM = "QM"

    def __str__(self) -> str:
        return str(self.value)
