from enum import StrEnum


class Pattern(StrEnum):
    BOUSTROPHEDON = "boustrophedon"
    SNAKE = "snake"

    def __str__(self) -> str:
        return str(self.value)
