from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="GeoJsonPolygon")


@_attrs_define
class GeoJsonPolygon:
    """A GeoJSON Polygon geometry: `coordinates` are rings of `[lon, lat]`, the first the boundary,
    the others holes (taken as exclusions).

        Attributes:
            coordinates (list[list[list[float]]]): Rings of `[lon, lat]` (a closing vertex equal to the first is allowed).
            type_ (str): Must be `"Polygon"`.
    """

    coordinates: list[list[list[float]]]
    type_: str

    def to_dict(self) -> dict[str, Any]:
        coordinates = []
        for coordinates_item_data in self.coordinates:
            coordinates_item = []
            for coordinates_item_item_data in coordinates_item_data:
                coordinates_item_item = coordinates_item_item_data

                coordinates_item.append(coordinates_item_item)

            coordinates.append(coordinates_item)

        type_ = self.type_

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "coordinates": coordinates,
                "type": type_,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        coordinates = []
        _coordinates = d.pop("coordinates")
        for coordinates_item_data in _coordinates:
            coordinates_item = []
            _coordinates_item = coordinates_item_data
            for coordinates_item_item_data in _coordinates_item:
                coordinates_item_item = cast(list[float], coordinates_item_item_data)

                coordinates_item.append(coordinates_item_item)

            coordinates.append(coordinates_item)

        type_ = d.pop("type")

        geo_json_polygon = cls(
            coordinates=coordinates,
            type_=type_,
        )

        return geo_json_polygon
