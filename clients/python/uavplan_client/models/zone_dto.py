from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.zone_kind import ZoneKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.lon_lat import LonLat


T = TypeVar("T", bound="ZoneDto")


@_attrs_define
class ZoneDto:
    """One no-fly zone: `{"kind": "cylinder", "center", "radius_m"}` or `{"kind": "polygon",
    "vertices"}`, with an optional height band and name. A point violates it when it lies strictly
    inside the shape (widened by `buffer_m`) and within `[floor_m, ceiling_m]`.

        Attributes:
            kind (ZoneKind): Zone shape.
            ceiling_m (float | None | Unset): Highest height of the zone (m); absent: unlimited.
            center (list[float] | LonLat | None | Unset):
            floor_m (float | None | Unset): Lowest height of the zone (m, the terrain's vertical frame, like z); absent:
                from the ground.
            name (None | str | Unset): Free-form name, echoed in violations and exports.
            radius_m (float | None | Unset): Cylinder radius (m, > 0).
            vertices (list[list[float] | LonLat] | None | Unset): Polygon vertices (at least 3, not self-intersecting; the
                closing edge is implied), each
                `[x, y]` or `{"lon", "lat"}`.
    """

    kind: ZoneKind
    ceiling_m: float | None | Unset = UNSET
    center: list[float] | LonLat | None | Unset = UNSET
    floor_m: float | None | Unset = UNSET
    name: None | str | Unset = UNSET
    radius_m: float | None | Unset = UNSET
    vertices: list[list[float] | LonLat] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.lon_lat import LonLat

        kind = self.kind.value

        ceiling_m: float | None | Unset
        if isinstance(self.ceiling_m, Unset):
            ceiling_m = UNSET
        else:
            ceiling_m = self.ceiling_m

        center: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.center, Unset):
            center = UNSET
        elif isinstance(self.center, list):
            center = self.center

        elif isinstance(self.center, LonLat):
            center = self.center.to_dict()
        else:
            center = self.center

        floor_m: float | None | Unset
        if isinstance(self.floor_m, Unset):
            floor_m = UNSET
        else:
            floor_m = self.floor_m

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        radius_m: float | None | Unset
        if isinstance(self.radius_m, Unset):
            radius_m = UNSET
        else:
            radius_m = self.radius_m

        vertices: list[dict[str, Any] | list[float]] | None | Unset
        if isinstance(self.vertices, Unset):
            vertices = UNSET
        elif isinstance(self.vertices, list):
            vertices = []
            for vertices_type_0_item_data in self.vertices:
                vertices_type_0_item: dict[str, Any] | list[float]
                if isinstance(vertices_type_0_item_data, list):
                    vertices_type_0_item = vertices_type_0_item_data

                else:
                    vertices_type_0_item = vertices_type_0_item_data.to_dict()

                vertices.append(vertices_type_0_item)

        else:
            vertices = self.vertices

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
            }
        )
        if ceiling_m is not UNSET:
            field_dict["ceiling_m"] = ceiling_m
        if center is not UNSET:
            field_dict["center"] = center
        if floor_m is not UNSET:
            field_dict["floor_m"] = floor_m
        if name is not UNSET:
            field_dict["name"] = name
        if radius_m is not UNSET:
            field_dict["radius_m"] = radius_m
        if vertices is not UNSET:
            field_dict["vertices"] = vertices

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.lon_lat import LonLat

        d = dict(src_dict)
        kind = ZoneKind(d.pop("kind"))

        def _parse_ceiling_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        ceiling_m = _parse_ceiling_m(d.pop("ceiling_m", UNSET))

        def _parse_center(data: object) -> list[float] | LonLat | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_plane_point_type_0 = cast(list[float], data)

                return componentsschemas_plane_point_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_plane_point_type_1 = LonLat.from_dict(data)

                return componentsschemas_plane_point_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | LonLat | None | Unset, data)

        center = _parse_center(d.pop("center", UNSET))

        def _parse_floor_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        floor_m = _parse_floor_m(d.pop("floor_m", UNSET))

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        def _parse_radius_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        radius_m = _parse_radius_m(d.pop("radius_m", UNSET))

        def _parse_vertices(data: object) -> list[list[float] | LonLat] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                vertices_type_0 = []
                _vertices_type_0 = data
                for vertices_type_0_item_data in _vertices_type_0:

                    def _parse_vertices_type_0_item(data: object) -> list[float] | LonLat:
                        try:
                            if not isinstance(data, list):
                                raise TypeError()
                            componentsschemas_plane_point_type_0 = cast(list[float], data)

                            return componentsschemas_plane_point_type_0
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        if not isinstance(data, dict):
                            raise TypeError()
                        componentsschemas_plane_point_type_1 = LonLat.from_dict(data)

                        return componentsschemas_plane_point_type_1

                    vertices_type_0_item = _parse_vertices_type_0_item(vertices_type_0_item_data)

                    vertices_type_0.append(vertices_type_0_item)

                return vertices_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float] | LonLat] | None | Unset, data)

        vertices = _parse_vertices(d.pop("vertices", UNSET))

        zone_dto = cls(
            kind=kind,
            ceiling_m=ceiling_m,
            center=center,
            floor_m=floor_m,
            name=name,
            radius_m=radius_m,
            vertices=vertices,
        )

        return zone_dto
