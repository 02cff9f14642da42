from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.coverage_dto import CoverageDto
    from ..models.geo_point import GeoPoint
    from ..models.origin import Origin
    from ..models.wind_dto import WindDto


T = TypeVar("T", bound="MissionDto")


@_attrs_define
class MissionDto:
    """Start, goal and the safety envelope.

    Attributes:
        start (GeoPoint | list[float]): A mission point: local `[x, y, z]` (m), or WGS 84 longitude/latitude with a
            height — `alt_m` in
            the DEM's vertical datum (AMSL for usual DEMs; with `mission.origin`, above mean sea level) or
            `agl_m` above the ground there. Geo points need a geo-referenced terrain (`terrain.kind =
            "stored"` with a CRS) or `mission.origin`; over one, bare points that look like lon/lat are
            refused (docs/terrain.md, "Points that cannot be misread").
        coverage (CoverageDto | None | Unset):
        end (GeoPoint | list[float] | None | Unset):
        goal (GeoPoint | list[float] | None | Unset):
        max_agl_m (float | None | Unset): Optional ceiling above ground level (m), e.g. 120.
        min_clearance_m (float | None | Unset): Required clearance above terrain along the whole flown polyline (m).
            Default **0**, as in the
            paper: a real operator should set a margin (e.g. 10–30 m).
        origin (None | Origin | Unset):
        via (list[GeoPoint | list[float]] | Unset): Points to pass through in order between start and goal, in the same
            forms: each is a vertex
            of the returned polyline; each leg is its own B-spline, and the turn at a via point is at most
            `MAX_VIA_TURN_DEG` (45°) when the path is feasible.
        wind (None | Unset | WindDto):
    """

    start: GeoPoint | list[float]
    coverage: CoverageDto | None | Unset = UNSET
    end: GeoPoint | list[float] | None | Unset = UNSET
    goal: GeoPoint | list[float] | None | Unset = UNSET
    max_agl_m: float | None | Unset = UNSET
    min_clearance_m: float | None | Unset = UNSET
    origin: None | Origin | Unset = UNSET
    via: list[GeoPoint | list[float]] | Unset = UNSET
    wind: None | Unset | WindDto = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.coverage_dto import CoverageDto
        from ..models.geo_point import GeoPoint
        from ..models.origin import Origin
        from ..models.wind_dto import WindDto

        start: dict[str, Any] | list[float]
        if isinstance(self.start, list):
            start = self.start

        else:
            start = self.start.to_dict()

        coverage: dict[str, Any] | None | Unset
        if isinstance(self.coverage, Unset):
            coverage = UNSET
        elif isinstance(self.coverage, CoverageDto):
            coverage = self.coverage.to_dict()
        else:
            coverage = self.coverage

        end: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.end, Unset):
            end = UNSET
        elif isinstance(self.end, list):
            end = self.end

        elif isinstance(self.end, GeoPoint):
            end = self.end.to_dict()
        else:
            end = self.end

        goal: dict[str, Any] | list[float] | None | Unset
        if isinstance(self.goal, Unset):
            goal = UNSET
        elif isinstance(self.goal, list):
            goal = self.goal

        elif isinstance(self.goal, GeoPoint):
            goal = self.goal.to_dict()
        else:
            goal = self.goal

        max_agl_m: float | None | Unset
        if isinstance(self.max_agl_m, Unset):
            max_agl_m = UNSET
        else:
            max_agl_m = self.max_agl_m

        min_clearance_m: float | None | Unset
        if isinstance(self.min_clearance_m, Unset):
            min_clearance_m = UNSET
        else:
            min_clearance_m = self.min_clearance_m

        origin: dict[str, Any] | None | Unset
        if isinstance(self.origin, Unset):
            origin = UNSET
        elif isinstance(self.origin, Origin):
            origin = self.origin.to_dict()
        else:
            origin = self.origin

        via: list[dict[str, Any] | list[float]] | Unset = UNSET
        if not isinstance(self.via, Unset):
            via = []
            for via_item_data in self.via:
                via_item: dict[str, Any] | list[float]
                if isinstance(via_item_data, list):
                    via_item = via_item_data

                else:
                    via_item = via_item_data.to_dict()

                via.append(via_item)

        wind: dict[str, Any] | None | Unset
        if isinstance(self.wind, Unset):
            wind = UNSET
        elif isinstance(self.wind, WindDto):
            wind = self.wind.to_dict()
        else:
            wind = self.wind

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "start": start,
            }
        )
        if coverage is not UNSET:
            field_dict["coverage"] = coverage
        if end is not UNSET:
            field_dict["end"] = end
        if goal is not UNSET:
            field_dict["goal"] = goal
        if max_agl_m is not UNSET:
            field_dict["max_agl_m"] = max_agl_m
        if min_clearance_m is not UNSET:
            field_dict["min_clearance_m"] = min_clearance_m
        if origin is not UNSET:
            field_dict["origin"] = origin
        if via is not UNSET:
            field_dict["via"] = via
        if wind is not UNSET:
            field_dict["wind"] = wind

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.coverage_dto import CoverageDto
        from ..models.geo_point import GeoPoint
        from ..models.origin import Origin
        from ..models.wind_dto import WindDto

        d = dict(src_dict)

        def _parse_start(data: object) -> GeoPoint | list[float]:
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

        start = _parse_start(d.pop("start"))

        def _parse_coverage(data: object) -> CoverageDto | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                coverage_type_1 = CoverageDto.from_dict(data)

                return coverage_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CoverageDto | None | Unset, data)

        coverage = _parse_coverage(d.pop("coverage", UNSET))

        def _parse_end(data: object) -> GeoPoint | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_mission_point_type_0 = cast(list[float], data)

                return componentsschemas_mission_point_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_mission_point_type_1 = GeoPoint.from_dict(data)

                return componentsschemas_mission_point_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GeoPoint | list[float] | None | Unset, data)

        end = _parse_end(d.pop("end", UNSET))

        def _parse_goal(data: object) -> GeoPoint | list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_mission_point_type_0 = cast(list[float], data)

                return componentsschemas_mission_point_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_mission_point_type_1 = GeoPoint.from_dict(data)

                return componentsschemas_mission_point_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GeoPoint | list[float] | None | Unset, data)

        goal = _parse_goal(d.pop("goal", UNSET))

        def _parse_max_agl_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_agl_m = _parse_max_agl_m(d.pop("max_agl_m", UNSET))

        def _parse_min_clearance_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_clearance_m = _parse_min_clearance_m(d.pop("min_clearance_m", UNSET))

        def _parse_origin(data: object) -> None | Origin | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                origin_type_1 = Origin.from_dict(data)

                return origin_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Origin | Unset, data)

        origin = _parse_origin(d.pop("origin", UNSET))

        _via = d.pop("via", UNSET)
        via: list[GeoPoint | list[float]] | Unset = UNSET
        if _via is not UNSET:
            via = []
            for via_item_data in _via:

                def _parse_via_item(data: object) -> GeoPoint | list[float]:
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

                via_item = _parse_via_item(via_item_data)

                via.append(via_item)

        def _parse_wind(data: object) -> None | Unset | WindDto:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                wind_type_1 = WindDto.from_dict(data)

                return wind_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WindDto, data)

        wind = _parse_wind(d.pop("wind", UNSET))

        mission_dto = cls(
            start=start,
            coverage=coverage,
            end=end,
            goal=goal,
            max_agl_m=max_agl_m,
            min_clearance_m=min_clearance_m,
            origin=origin,
            via=via,
            wind=wind,
        )

        return mission_dto
