from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="Origin")


@_attrs_define
class Origin:
    """A WGS84 position: latitude and longitude in degrees, altitude in metres (AMSL).

    Attributes:
        alt_m (float): Altitude of the local frame's z = 0 (m above mean sea level).
        lat (float): Latitude (°, −90…90).
        lon (float): Longitude (°, −180…180).
    """

    alt_m: float
    lat: float
    lon: float

    def to_dict(self) -> dict[str, Any]:
        alt_m = self.alt_m

        lat = self.lat

        lon = self.lon

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "alt_m": alt_m,
                "lat": lat,
                "lon": lon,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        alt_m = d.pop("alt_m")

        lat = d.pop("lat")

        lon = d.pop("lon")

        origin = cls(
            alt_m=alt_m,
            lat=lat,
            lon=lon,
        )

        return origin
