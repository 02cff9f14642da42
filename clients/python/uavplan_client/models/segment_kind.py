from enum import StrEnum


class SegmentKind(StrEnum):
    APPROACH = "approach"
    SPRAY = "spray"
    TRANSIT = "transit"
    TURN = "turn"

    def __str__(self) -> str:
        return str(self.value)
