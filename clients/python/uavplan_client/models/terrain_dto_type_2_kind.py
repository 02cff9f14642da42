from enum import StrEnum


class TerrainDtoType2Kind(StrEnum):
    STORED = "stored"

    def __str__(self) -> str:
        return str(self.value)
