from enum import StrEnum


class AnalysisDefaultsReadEquipmentKind(StrEnum):
    ANTENNA_DRIVE = "antenna_drive"
    CRYOCOOLER = "cryocooler"
    IRU_GYRO = "iru_gyro"
    MOMENTUM_WHEEL = "momentum_wheel"
    OTHER = "other"
    PADDLE_DRIVE = "paddle_drive"
    REACTION_WHEEL = "reaction_wheel"

    def __str__(self) -> str:
        return str(self.value)
