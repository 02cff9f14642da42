from enum import StrEnum


class Format(StrEnum):
    BIG_TIFF = "big_tiff"
    ESRI_ASCII = "esri_ascii"
    GEO_TIFF = "geo_tiff"

    def __str__(self) -> str:
        return str(self.value)
