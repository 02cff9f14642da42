from enum import StrEnum


class VehicleKind(StrEnum):
    FIXED_WING = "fixed_wing"
    MULTIROTOR = "multirotor"

    def __str__(self) -> str:
        return str(self.value)
