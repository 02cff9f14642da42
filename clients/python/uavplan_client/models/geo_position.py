from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="GeoPosition")


@_attrs_define
class GeoPosition:
    """A position on WGS 84.

    Attributes:
        alt_m (float): Altitude (m above mean sea level, as in the mission files).
        lat (float): Latitude (°).
        lon (float): Longitude (°).
    """

    alt_m: float
    lat: float
    lon: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        alt_m = self.alt_m

        lat = self.lat

        lon = self.lon

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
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

        geo_position = cls(
            alt_m=alt_m,
            lat=lat,
            lon=lon,
        )

        geo_position.additional_properties = d
        return geo_position

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
