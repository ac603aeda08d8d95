from enum import StrEnum


class AnalysisDefaultsReadMethodType0(StrEnum):
    AIR_BEARING_1D = "air_bearing_1d"
    AIR_BEARING_2D = "air_bearing_2d"
    CROSS_SPRING_TABLE = "cross_spring_table"
    DYNAMOMETER_6AXIS = "dynamometer_6axis"
    FORCE_LINKS = "force_links"
    SPRING_TABLE = "spring_table"
    TACH_PERIOD = "tach_period"
    TORQUE_RIPPLE_METER = "torque_ripple_meter"

    def __str__(self) -> str:
        return str(self.value)
