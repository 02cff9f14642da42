from enum import StrEnum


class WaypointsEnd(StrEnum):
    LAND = "land"
    NONE = "none"
    RTL = "rtl"

    def __str__(self) -> str:
        return str(self.value)
