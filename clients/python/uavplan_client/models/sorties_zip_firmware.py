from enum import StrEnum


class SortiesZipFirmware(StrEnum):
    ARDUPILOT = "ardupilot"
    PX4 = "px4"

    def __str__(self) -> str:
        return str(self.value)
