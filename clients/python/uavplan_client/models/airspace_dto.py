from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.airspace_dto_geojson_type_0 import AirspaceDtoGeojsonType0
    from ..models.zone_dto import ZoneDto


T = TypeVar("T", bound="AirspaceDto")


@_attrs_define
class AirspaceDto:
    """No-fly zones (`airspace`).

    Attributes:
        buffer_m (float | None | Unset): Horizontal widening of every zone (m, ≥ 0; default 0).
        geojson (AirspaceDtoGeojsonType0 | None | Unset): More zones as a GeoJSON FeatureCollection (WGS 84 lon/lat;
            needs a geo-referenced terrain
            or `mission.origin`):
            `Polygon` / `MultiPolygon` features (outer rings; holes are filled, which is conservative) and
            `Point` features with a `radius_m` property; optional properties `floor_m`, `ceiling_m`, `name`.
        no_fly (list[ZoneDto] | Unset): The zones: cylinders and polygons.
    """

    buffer_m: float | None | Unset = UNSET
    geojson: AirspaceDtoGeojsonType0 | None | Unset = UNSET
    no_fly: list[ZoneDto] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.airspace_dto_geojson_type_0 import AirspaceDtoGeojsonType0

        buffer_m: float | None | Unset
        if isinstance(self.buffer_m, Unset):
            buffer_m = UNSET
        else:
            buffer_m = self.buffer_m

        geojson: dict[str, Any] | None | Unset
        if isinstance(self.geojson, Unset):
            geojson = UNSET
        elif isinstance(self.geojson, AirspaceDtoGeojsonType0):
            geojson = self.geojson.to_dict()
        else:
            geojson = self.geojson

        no_fly: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.no_fly, Unset):
            no_fly = []
            for no_fly_item_data in self.no_fly:
                no_fly_item = no_fly_item_data.to_dict()
                no_fly.append(no_fly_item)

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if buffer_m is not UNSET:
            field_dict["buffer_m"] = buffer_m
        if geojson is not UNSET:
            field_dict["geojson"] = geojson
        if no_fly is not UNSET:
            field_dict["no_fly"] = no_fly

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.airspace_dto_geojson_type_0 import AirspaceDtoGeojsonType0
        from ..models.zone_dto import ZoneDto

        d = dict(src_dict)

        def _parse_buffer_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        buffer_m = _parse_buffer_m(d.pop("buffer_m", UNSET))

        def _parse_geojson(data: object) -> AirspaceDtoGeojsonType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                geojson_type_0 = AirspaceDtoGeojsonType0.from_dict(data)

                return geojson_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AirspaceDtoGeojsonType0 | None | Unset, data)

        geojson = _parse_geojson(d.pop("geojson", UNSET))

        _no_fly = d.pop("no_fly", UNSET)
        no_fly: list[ZoneDto] | Unset = UNSET
        if _no_fly is not UNSET:
            no_fly = []
            for no_fly_item_data in _no_fly:
                no_fly_item = ZoneDto.from_dict(no_fly_item_data)

                no_fly.append(no_fly_item)

        airspace_dto = cls(
            buffer_m=buffer_m,
            geojson=geojson,
            no_fly=no_fly,
        )

        return airspace_dto
