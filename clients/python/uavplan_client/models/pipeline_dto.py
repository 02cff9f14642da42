from enum import StrEnum


class PipelineDto(StrEnum):
    DEFAULT = "default"
    PAPER = "paper"

    def __str__(self) -> str:
        return str(self.value)
