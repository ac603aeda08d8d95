from enum import StrEnum


class IdealWaveformModelSentOutput(StrEnum):
    ANGULAR_MOMENTUM = "angular_momentum"
    TORQUE = "torque"

    def __str__(self) -> str:
        return str(self.value)
