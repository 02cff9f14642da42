from enum import StrEnum


class Collision(StrEnum):
    SAMPLES = "samples"
    SEGMENTS = "segments"

    def __str__(self) -> str:
        return str(self.value)
