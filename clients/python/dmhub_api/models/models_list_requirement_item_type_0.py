from enum import StrEnum


class ModelsListRequirementItemType0(StrEnum):
    DISTURBANCE_VIBRATION = "disturbance_vibration"
    IMBALANCE = "imbalance"
    LOSS_TORQUE = "loss_torque"
    OTHER = "other"
    RIPPLE = "ripple"
    TORQUE_VARIATION = "torque_variation"

    def __str__(self) -> str:
        return str(self.value)
