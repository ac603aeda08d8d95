from enum import StrEnum


class EulerAnglesOrder(StrEnum):
    XYZ = "XYZ"
    XZY = "XZY"
    YXZ = "YXZ"
    YZX = "YZX"
    ZXY = "ZXY"
    ZYX = "ZYX"

    def __str__(self) -> str:
        return str(self.value)
