from enum import StrEnum


class PenaltyMode(StrEnum):
    GRADED = "graded"
    INDICATOR = "indicator"

    def __str__(self) -> str:
        return str(self.value)
