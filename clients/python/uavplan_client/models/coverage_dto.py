from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.pattern import Pattern
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.camera import Camera
    from ..models.corridor_dto import CorridorDto
    from ..models.coverage_dto_prescription_type_0 import CoverageDtoPrescriptionType0
    from ..models.geo_json_polygon import GeoJsonPolygon
    from ..models.lon_lat import LonLat


T = TypeVar("T", bound="CoverageDto")


@_attrs_define
class CoverageDto:
    """The coverage part of a mission.

    Attributes:
        agl_m (float | None | Unset): Spray (or imaging) height above the ground (m), > 0; required without a `camera`,
            and with
            one given instead of `camera.gsd_cm`.
        agl_tolerance_m (float | None | Unset): Allowed deviation from `agl_m` along spray lines (m); default 0.5, in
            `(0, agl_m)`.
        angle_deg (float | None | Unset): Line direction (°, counter-clockwise from east); null or absent: chosen to
            minimise the cost.
        camera (Camera | None | Unset):
        corridor (CorridorDto | None | Unset):
        default_rate_l_ha (float | None | Unset): The rate (L/ha) where the field lies outside every prescription
            feature, in [0, 1000];
            default 0 (not sprayed there). Only with `prescription`.
        exclusion_buffer_m (float | None | Unset): How far every spray band (a line widened by `swath_width_m / 2` on
            each side) keeps off the
            exclusions and the no-fly zones (m; zones widened by their buffer and the 5 m standoff
            first); default 0, at most 100. The sprayer is off wherever a band would come closer.
        exclusions (list[GeoJsonPolygon | list[list[float]] | list[LonLat]] | Unset): Polygons inside the field not to
            spray.
        field (GeoJsonPolygon | list[list[float]] | list[LonLat] | None | Unset):
        headland_m (float | None | Unset): Strip along the field's border where no line sprays (m); default 0.
        overlap (float | None | Unset): Fraction of the swath by which neighbouring swaths overlap, in `[0, 0.9]`;
            default 0 (with
            a `camera`: derived, its `side_overlap`).
        pattern (None | Pattern | Unset):
        prescription (CoverageDtoPrescriptionType0 | None | Unset): Rates by zone instead of `rate_l_ha` (which it
            excludes): a GeoJSON FeatureCollection of
            Polygon/MultiPolygon features, each with a `rate_l_ha` property (L/ha, in [0, 1000]; 0: not
            sprayed there), `[lon, lat]` over a geo-referenced terrain or with `mission.origin`, else
            local `[x, y]` metres. Features may share edges but not overlap. Same vehicle rules as
            `rate_l_ha` (docs/coverage.md).
        rate_l_ha (float | None | Unset): A constant application rate (L/ha), in [0.01, 1000]: makes the mission a
            spraying job
            (flow-limited speeds, sorties that end when the tank or the battery runs out, the liquid
            reported). Needs `vehicle.kind = "multirotor"` and `vehicle.tank_l`. Absent: no rate, the
            mission is flown and reported as geometry (docs/coverage.md).
        swath_width_m (float | None | Unset): Swath width (m), in [0.1, 1000]; required without a `camera` (which
            derives it).
    """

    agl_m: float | None | Unset = UNSET
    agl_tolerance_m: float | None | Unset = UNSET
    angle_deg: float | None | Unset = UNSET
    camera: Camera | None | Unset = UNSET
    corridor: CorridorDto | None | Unset = UNSET
    default_rate_l_ha: float | None | Unset = UNSET
    exclusion_buffer_m: float | None | Unset = UNSET
    exclusions: list[GeoJsonPolygon | list[list[float]] | list[LonLat]] | Unset = UNSET
    field: GeoJsonPolygon | list[list[float]] | list[LonLat] | None | Unset = UNSET
    headland_m: float | None | Unset = UNSET
    overlap: float | None | Unset = UNSET
    pattern: None | Pattern | Unset = UNSET
    prescription: CoverageDtoPrescriptionType0 | None | Unset = UNSET
    rate_l_ha: float | None | Unset = UNSET
    swath_width_m: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.camera import Camera
        from ..models.corridor_dto import CorridorDto
        from ..models.coverage_dto_prescription_type_0 import CoverageDtoPrescriptionType0
        from ..models.geo_json_polygon import GeoJsonPolygon

        agl_m: float | None | Unset
        if isinstance(self.agl_m, Unset):
            agl_m = UNSET
        else:
            agl_m = self.agl_m

        agl_tolerance_m: float | None | Unset
        if isinstance(self.agl_tolerance_m, Unset):
            agl_tolerance_m = UNSET
        else:
            agl_tolerance_m = self.agl_tolerance_m

        angle_deg: float | None | Unset
        if isinstance(self.angle_deg, Unset):
            angle_deg = UNSET
        else:
            angle_deg = self.angle_deg

        camera: dict[str, Any] | None | Unset
        if isinstance(self.camera, Unset):
            camera = UNSET
        elif isinstance(self.camera, Camera):
            camera = self.camera.to_dict()
        else:
            camera = self.camera

        corridor: dict[str, Any] | None | Unset
        if isinstance(self.corridor, Unset):
            corridor = UNSET
        elif isinstance(self.corridor, CorridorDto):
            corridor = self.corridor.to_dict()
        else:
            corridor = self.corridor

        default_rate_l_ha: float | None | Unset
        if isinstance(self.default_rate_l_ha, Unset):
            default_rate_l_ha = UNSET
        else:
            default_rate_l_ha = self.default_rate_l_ha

        exclusion_buffer_m: float | None | Unset
        if isinstance(self.exclusion_buffer_m, Unset):
            exclusion_buffer_m = UNSET
        else:
            exclusion_buffer_m = self.exclusion_buffer_m

        exclusions: list[dict[str, Any] | list[dict[str, Any]] | list[list[float]]] | Unset = UNSET
        if not isinstance(self.exclusions, Unset):
            exclusions = []
            for exclusions_item_data in self.exclusions:
                exclusions_item: dict[str, Any] | list[dict[str, Any]] | list[list[float]]
                if isinstance(exclusions_item_data, list):
                    exclusions_item = []
                    for componentsschemas_polygon_dto_type_0_item_data in exclusions_item_data:
                        componentsschemas_polygon_dto_type_0_item = componentsschemas_polygon_dto_type_0_item_data

                        exclusions_item.append(componentsschemas_polygon_dto_type_0_item)

                elif isinstance(exclusions_item_data, list):
                    exclusions_item = []
                    for componentsschemas_polygon_dto_type_1_item_data in exclusions_item_data:
                        componentsschemas_polygon_dto_type_1_item = (
                            componentsschemas_polygon_dto_type_1_item_data.to_dict()
                        )
                        exclusions_item.append(componentsschemas_polygon_dto_type_1_item)

                else:
                    exclusions_item = exclusions_item_data.to_dict()

                exclusions.append(exclusions_item)

        field: dict[str, Any] | list[dict[str, Any]] | list[list[float]] | None | Unset
        if isinstance(self.field, Unset):
            field = UNSET
        elif isinstance(self.field, list):
            field = []
            for componentsschemas_polygon_dto_type_0_item_data in self.field:
                componentsschemas_polygon_dto_type_0_item = componentsschemas_polygon_dto_type_0_item_data

                field.append(componentsschemas_polygon_dto_type_0_item)

        elif isinstance(self.field, list):
            field = []
            for componentsschemas_polygon_dto_type_1_item_data in self.field:
                componentsschemas_polygon_dto_type_1_item = componentsschemas_polygon_dto_type_1_item_data.to_dict()
                field.append(componentsschemas_polygon_dto_type_1_item)

        elif isinstance(self.field, GeoJsonPolygon):
            field = self.field.to_dict()
        else:
            field = self.field

        headland_m: float | None | Unset
        if isinstance(self.headland_m, Unset):
            headland_m = UNSET
        else:
            headland_m = self.headland_m

        overlap: float | None | Unset
        if isinstance(self.overlap, Unset):
            overlap = UNSET
        else:
            overlap = self.overlap

        pattern: None | str | Unset
        if isinstance(self.pattern, Unset):
            pattern = UNSET
        elif isinstance(self.pattern, Pattern):
            pattern = self.pattern.value
        else:
            pattern = self.pattern

        prescription: dict[str, Any] | None | Unset
        if isinstance(self.prescription, Unset):
            prescription = UNSET
        elif isinstance(self.prescription, CoverageDtoPrescriptionType0):
            prescription = self.prescription.to_dict()
        else:
            prescription = self.prescription

        rate_l_ha: float | None | Unset
        if isinstance(self.rate_l_ha, Unset):
            rate_l_ha = UNSET
        else:
            rate_l_ha = self.rate_l_ha

        swath_width_m: float | None | Unset
        if isinstance(self.swath_width_m, Unset):
            swath_width_m = UNSET
        else:
            swath_width_m = self.swath_width_m

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if agl_m is not UNSET:
            field_dict["agl_m"] = agl_m
        if agl_tolerance_m is not UNSET:
            field_dict["agl_tolerance_m"] = agl_tolerance_m
        if angle_deg is not UNSET:
            field_dict["angle_deg"] = angle_deg
        if camera is not UNSET:
            field_dict["camera"] = camera
        if corridor is not UNSET:
            field_dict["corridor"] = corridor
        if default_rate_l_ha is not UNSET:
            field_dict["default_rate_l_ha"] = default_rate_l_ha
        if exclusion_buffer_m is not UNSET:
            field_dict["exclusion_buffer_m"] = exclusion_buffer_m
        if exclusions is not UNSET:
            field_dict["exclusions"] = exclusions
        if field is not UNSET:
            field_dict["field"] = field
        if headland_m is not UNSET:
            field_dict["headland_m"] = headland_m
        if overlap is not UNSET:
            field_dict["overlap"] = overlap
        if pattern is not UNSET:
            field_dict["pattern"] = pattern
        if prescription is not UNSET:
            field_dict["prescription"] = prescription
        if rate_l_ha is not UNSET:
            field_dict["rate_l_ha"] = rate_l_ha
        if swath_width_m is not UNSET:
            field_dict["swath_width_m"] = swath_width_m

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.camera import Camera
        from ..models.corridor_dto import CorridorDto
        from ..models.coverage_dto_prescription_type_0 import CoverageDtoPrescriptionType0
        from ..models.geo_json_polygon import GeoJsonPolygon
        from ..models.lon_lat import LonLat

        d = dict(src_dict)

        def _parse_agl_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        agl_m = _parse_agl_m(d.pop("agl_m", UNSET))

        def _parse_agl_tolerance_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        agl_tolerance_m = _parse_agl_tolerance_m(d.pop("agl_tolerance_m", UNSET))

        def _parse_angle_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        angle_deg = _parse_angle_deg(d.pop("angle_deg", UNSET))

        def _parse_camera(data: object) -> Camera | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                camera_type_1 = Camera.from_dict(data)

                return camera_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Camera | None | Unset, data)

        camera = _parse_camera(d.pop("camera", UNSET))

        def _parse_corridor(data: object) -> CorridorDto | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                corridor_type_1 = CorridorDto.from_dict(data)

                return corridor_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CorridorDto | None | Unset, data)

        corridor = _parse_corridor(d.pop("corridor", UNSET))

        def _parse_default_rate_l_ha(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        default_rate_l_ha = _parse_default_rate_l_ha(d.pop("default_rate_l_ha", UNSET))

        def _parse_exclusion_buffer_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        exclusion_buffer_m = _parse_exclusion_buffer_m(d.pop("exclusion_buffer_m", UNSET))

        _exclusions = d.pop("exclusions", UNSET)
        exclusions: list[GeoJsonPolygon | list[list[float]] | list[LonLat]] | Unset = UNSET
        if _exclusions is not UNSET:
            exclusions = []
            for exclusions_item_data in _exclusions:

                def _parse_exclusions_item(data: object) -> GeoJsonPolygon | list[list[float]] | list[LonLat]:
                    try:
                        if not isinstance(data, list):
                            raise TypeError()
                        componentsschemas_polygon_dto_type_0 = []
                        _componentsschemas_polygon_dto_type_0 = data
                        for componentsschemas_polygon_dto_type_0_item_data in _componentsschemas_polygon_dto_type_0:
                            componentsschemas_polygon_dto_type_0_item = cast(
                                list[float], componentsschemas_polygon_dto_type_0_item_data
                            )

                            componentsschemas_polygon_dto_type_0.append(componentsschemas_polygon_dto_type_0_item)

                        return componentsschemas_polygon_dto_type_0
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    try:
                        if not isinstance(data, list):
                            raise TypeError()
                        componentsschemas_polygon_dto_type_1 = []
                        _componentsschemas_polygon_dto_type_1 = data
                        for componentsschemas_polygon_dto_type_1_item_data in _componentsschemas_polygon_dto_type_1:
                            componentsschemas_polygon_dto_type_1_item = LonLat.from_dict(
                                componentsschemas_polygon_dto_type_1_item_data
                            )

                            componentsschemas_polygon_dto_type_1.append(componentsschemas_polygon_dto_type_1_item)

                        return componentsschemas_polygon_dto_type_1
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    if not isinstance(data, dict):
                        raise TypeError()
                    componentsschemas_polygon_dto_type_2 = GeoJsonPolygon.from_dict(data)

                    return componentsschemas_polygon_dto_type_2

                exclusions_item = _parse_exclusions_item(exclusions_item_data)

                exclusions.append(exclusions_item)

        def _parse_field(data: object) -> GeoJsonPolygon | list[list[float]] | list[LonLat] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_polygon_dto_type_0 = []
                _componentsschemas_polygon_dto_type_0 = data
                for componentsschemas_polygon_dto_type_0_item_data in _componentsschemas_polygon_dto_type_0:
                    componentsschemas_polygon_dto_type_0_item = cast(
                        list[float], componentsschemas_polygon_dto_type_0_item_data
                    )

                    componentsschemas_polygon_dto_type_0.append(componentsschemas_polygon_dto_type_0_item)

                return componentsschemas_polygon_dto_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_polygon_dto_type_1 = []
                _componentsschemas_polygon_dto_type_1 = data
                for componentsschemas_polygon_dto_type_1_item_data in _componentsschemas_polygon_dto_type_1:
                    componentsschemas_polygon_dto_type_1_item = LonLat.from_dict(
                        componentsschemas_polygon_dto_type_1_item_data
                    )

                    componentsschemas_polygon_dto_type_1.append(componentsschemas_polygon_dto_type_1_item)

                return componentsschemas_polygon_dto_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_polygon_dto_type_2 = GeoJsonPolygon.from_dict(data)

                return componentsschemas_polygon_dto_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GeoJsonPolygon | list[list[float]] | list[LonLat] | None | Unset, data)

        field = _parse_field(d.pop("field", UNSET))

        def _parse_headland_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        headland_m = _parse_headland_m(d.pop("headland_m", UNSET))

        def _parse_overlap(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        overlap = _parse_overlap(d.pop("overlap", UNSET))

        def _parse_pattern(data: object) -> None | Pattern | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                pattern_type_1 = Pattern(data)

                return pattern_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Pattern | Unset, data)

        pattern = _parse_pattern(d.pop("pattern", UNSET))

        def _parse_prescription(data: object) -> CoverageDtoPrescriptionType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                prescription_type_0 = CoverageDtoPrescriptionType0.from_dict(data)

                return prescription_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CoverageDtoPrescriptionType0 | None | Unset, data)

        prescription = _parse_prescription(d.pop("prescription", UNSET))

        def _parse_rate_l_ha(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rate_l_ha = _parse_rate_l_ha(d.pop("rate_l_ha", UNSET))

        def _parse_swath_width_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        swath_width_m = _parse_swath_width_m(d.pop("swath_width_m", UNSET))

        coverage_dto = cls(
            agl_m=agl_m,
            agl_tolerance_m=agl_tolerance_m,
            angle_deg=angle_deg,
            camera=camera,
            corridor=corridor,
            default_rate_l_ha=default_rate_l_ha,
            exclusion_buffer_m=exclusion_buffer_m,
            exclusions=exclusions,
            field=field,
            headland_m=headland_m,
            overlap=overlap,
            pattern=pattern,
            prescription=prescription,
            rate_l_ha=rate_l_ha,
            swath_width_m=swath_width_m,
        )

        return coverage_dto
