from enum import StrEnum


class ProgressStage(StrEnum):
    CHOSEN = "chosen"
    OPTIMIZE = "optimize"
    POLISH = "polish"
    ROUTE_SEED = "route_seed"

    def __str__(self) -> str:
        return str(self.value)
