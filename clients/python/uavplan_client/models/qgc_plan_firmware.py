from enum import StrEnum


class QgcPlanFirmware(StrEnum):
    ARDUPILOT = "ardupilot"
    PX4 = "px4"

    def __str__(self) -> str:
        return str(self.value)
