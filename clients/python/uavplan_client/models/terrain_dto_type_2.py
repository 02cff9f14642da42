from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.terrain_dto_type_2_kind import TerrainDtoType2Kind
from ..types import UNSET, Unset

T = TypeVar("T", bound="TerrainDtoType2")


@_attrs_define
class TerrainDtoType2:
    """A DEM uploaded with `POST /v1/terrains` (GeoTIFF or Esri ASCII grid), by its `id`. Its ground is
    bilinear between pixel centres in the raster's own CRS; nodata is not flyable. A geo-referenced
    DEM lets mission points be `{"lon", "lat", "alt_m" | "agl_m"}` and adds `waypoints_wgs84`.

        Attributes:
            id (str): The terrain's id (from `POST /v1/terrains`).
            kind (TerrainDtoType2Kind):
            max_altitude_m (float | None | Unset): Box ceiling (m, the DEM's vertical datum); default: 1000 m above its
                highest point.
    """

    id: str
    kind: TerrainDtoType2Kind
    max_altitude_m: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = self.id

        kind = self.kind.value

        max_altitude_m: float | None | Unset
        if isinstance(self.max_altitude_m, Unset):
            max_altitude_m = UNSET
        else:
            max_altitude_m = self.max_altitude_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "kind": kind,
            }
        )
        if max_altitude_m is not UNSET:
            field_dict["max_altitude_m"] = max_altitude_m

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        id = d.pop("id")

        kind = TerrainDtoType2Kind(d.pop("kind"))

        def _parse_max_altitude_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_altitude_m = _parse_max_altitude_m(d.pop("max_altitude_m", UNSET))

        terrain_dto_type_2 = cls(
            id=id,
            kind=kind,
            max_altitude_m=max_altitude_m,
        )

        terrain_dto_type_2.additional_properties = d
        return terrain_dto_type_2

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
