from enum import StrEnum


class TerrainDtoType0Kind(StrEnum):
    PEAKS = "peaks"

    def __str__(self) -> str:
        return str(self.value)
