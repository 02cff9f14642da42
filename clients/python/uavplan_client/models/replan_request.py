from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.airspace_dto import AirspaceDto
    from ..models.geo_point import GeoPoint


T = TypeVar("T", bound="ReplanRequest")


@_attrs_define
class ReplanRequest:
    """Body of `POST /v1/plans/{id}/replan`.

    Attributes:
        from_ (GeoPoint | list[float]): A mission point: local `[x, y, z]` (m), or WGS 84 longitude/latitude with a
            height — `alt_m` in
            the DEM's vertical datum (AMSL for usual DEMs; with `mission.origin`, above mean sea level) or
            `agl_m` above the ground there. Geo points need a geo-referenced terrain (`terrain.kind =
            "stored"` with a CRS) or `mission.origin`; over one, bare points that look like lon/lat are
            refused (docs/terrain.md, "Points that cannot be misread").
        airspace (AirspaceDto | None | Unset):
    """

    from_: GeoPoint | list[float]
    airspace: AirspaceDto | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.airspace_dto import AirspaceDto

        from_: dict[str, Any] | list[float]
        if isinstance(self.from_, list):
            from_ = self.from_

        else:
            from_ = self.from_.to_dict()

        airspace: dict[str, Any] | None | Unset
        if isinstance(self.airspace, Unset):
            airspace = UNSET
        elif isinstance(self.airspace, AirspaceDto):
            airspace = self.airspace.to_dict()
        else:
            airspace = self.airspace

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "from": from_,
            }
        )
        if airspace is not UNSET:
            field_dict["airspace"] = airspace

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.airspace_dto import AirspaceDto
        from ..models.geo_point import GeoPoint

        d = dict(src_dict)

        def _parse_from_(data: object) -> GeoPoint | list[float]:
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_mission_point_type_0 = cast(list[float], data)

                return componentsschemas_mission_point_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_mission_point_type_1 = GeoPoint.from_dict(data)

            return componentsschemas_mission_point_type_1

        from_ = _parse_from_(d.pop("from"))

        def _parse_airspace(data: object) -> AirspaceDto | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                airspace_type_1 = AirspaceDto.from_dict(data)

                return airspace_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AirspaceDto | None | Unset, data)

        airspace = _parse_airspace(d.pop("airspace", UNSET))

        replan_request = cls(
            from_=from_,
            airspace=airspace,
        )

        return replan_request
