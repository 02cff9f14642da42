from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="GeoPoint")


@_attrs_define
class GeoPoint:
    """A WGS 84 point with one height.

    Attributes:
        lat (float): Latitude (°, WGS 84).
        lon (float): Longitude (°, WGS 84).
        agl_m (float | None | Unset): Height above the DEM at this point (m); give this or `alt_m`.
        alt_m (float | None | Unset): Height in the DEM's vertical datum (m); give this or `agl_m`.
    """

    lat: float
    lon: float
    agl_m: float | None | Unset = UNSET
    alt_m: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        lat = self.lat

        lon = self.lon

        agl_m: float | None | Unset
        if isinstance(self.agl_m, Unset):
            agl_m = UNSET
        else:
            agl_m = self.agl_m

        alt_m: float | None | Unset
        if isinstance(self.alt_m, Unset):
            alt_m = UNSET
        else:
            alt_m = self.alt_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "lat": lat,
                "lon": lon,
            }
        )
        if agl_m is not UNSET:
            field_dict["agl_m"] = agl_m
        if alt_m is not UNSET:
            field_dict["alt_m"] = alt_m

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        lat = d.pop("lat")

        lon = d.pop("lon")

        def _parse_agl_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        agl_m = _parse_agl_m(d.pop("agl_m", UNSET))

        def _parse_alt_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        alt_m = _parse_alt_m(d.pop("alt_m", UNSET))

        geo_point = cls(
            lat=lat,
            lon=lon,
            agl_m=agl_m,
            alt_m=alt_m,
        )

        return geo_point
