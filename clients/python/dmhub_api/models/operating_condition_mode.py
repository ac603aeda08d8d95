from enum import StrEnum


class OperatingConditionMode(StrEnum):
    CLOCK = "clock"
    COAST_DOWN = "coast_down"
    CONSTANT_SPEED = "constant_speed"
    HOLD = "hold"
    OFF = "off"
    OPERATING = "operating"
    RUN_UP = "run_up"
    SLEW = "slew"

    def __str__(self) -> str:
        return str(self.value)
