from enum import StrEnum


class ZoneKind(StrEnum):
    CYLINDER = "cylinder"
    POLYGON = "polygon"

    def __str__(self) -> str:
        return str(self.value)
