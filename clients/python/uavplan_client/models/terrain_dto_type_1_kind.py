from enum import StrEnum


class TerrainDtoType1Kind(StrEnum):
    GRID = "grid"

    def __str__(self) -> str:
        return str(self.value)
