from enum import StrEnum


class InterfaceRequestMethod(StrEnum):
    AIR_BEARING = "air_bearing"
    KISTLER = "kistler"
    PLANE_SHIFT = "plane_shift"
    SENSORS = "sensors"
    SPRING_TABLE = "spring_table"

    def __str__(self) -> str:
        return str(self.value)
