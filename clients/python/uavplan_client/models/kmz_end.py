from enum import StrEnum


class KmzEnd(StrEnum):
    LAND = "land"
    NONE = "none"
    RTL = "rtl"

    def __str__(self) -> str:
        return str(self.value)
