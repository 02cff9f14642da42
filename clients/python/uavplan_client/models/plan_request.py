from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.airspace_dto import AirspaceDto
    from ..models.cost_dto import CostDto
    from ..models.mission_dto import MissionDto
    from ..models.planner_dto import PlannerDto
    from ..models.terrain_dto_type_0 import TerrainDtoType0
    from ..models.terrain_dto_type_1 import TerrainDtoType1
    from ..models.terrain_dto_type_2 import TerrainDtoType2
    from ..models.vehicle import Vehicle


T = TypeVar("T", bound="PlanRequest")


@_attrs_define
class PlanRequest:
    """A planning request: terrain and mission exactly as in the scenario files, plus optional planner,
    vehicle and cost settings.

        Attributes:
            mission (MissionDto): Start, goal and the safety envelope.
            terrain (TerrainDtoType0 | TerrainDtoType1 | TerrainDtoType2): Terrain, tagged by `kind`.
            airspace (AirspaceDto | None | Unset):
            cost (CostDto | None | Unset):
            description (None | str | Unset): Free-form description (ignored).
            name (None | str | Unset): Free-form scenario name (echoed).
            planner (None | PlannerDto | Unset):
            vehicle (None | Unset | Vehicle):
    """

    mission: MissionDto
    terrain: TerrainDtoType0 | TerrainDtoType1 | TerrainDtoType2
    airspace: AirspaceDto | None | Unset = UNSET
    cost: CostDto | None | Unset = UNSET
    description: None | str | Unset = UNSET
    name: None | str | Unset = UNSET
    planner: None | PlannerDto | Unset = UNSET
    vehicle: None | Unset | Vehicle = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.airspace_dto import AirspaceDto
        from ..models.cost_dto import CostDto
        from ..models.planner_dto import PlannerDto
        from ..models.terrain_dto_type_0 import TerrainDtoType0
        from ..models.terrain_dto_type_1 import TerrainDtoType1
        from ..models.vehicle import Vehicle

        mission = self.mission.to_dict()

        terrain: dict[str, Any]
        if isinstance(self.terrain, TerrainDtoType0) or isinstance(self.terrain, TerrainDtoType1):
            terrain = self.terrain.to_dict()
        else:
            terrain = self.terrain.to_dict()

        airspace: dict[str, Any] | None | Unset
        if isinstance(self.airspace, Unset):
            airspace = UNSET
        elif isinstance(self.airspace, AirspaceDto):
            airspace = self.airspace.to_dict()
        else:
            airspace = self.airspace

        cost: dict[str, Any] | None | Unset
        if isinstance(self.cost, Unset):
            cost = UNSET
        elif isinstance(self.cost, CostDto):
            cost = self.cost.to_dict()
        else:
            cost = self.cost

        description: None | str | Unset
        if isinstance(self.description, Unset):
            description = UNSET
        else:
            description = self.description

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        planner: dict[str, Any] | None | Unset
        if isinstance(self.planner, Unset):
            planner = UNSET
        elif isinstance(self.planner, PlannerDto):
            planner = self.planner.to_dict()
        else:
            planner = self.planner

        vehicle: dict[str, Any] | None | Unset
        if isinstance(self.vehicle, Unset):
            vehicle = UNSET
        elif isinstance(self.vehicle, Vehicle):
            vehicle = self.vehicle.to_dict()
        else:
            vehicle = self.vehicle

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "mission": mission,
                "terrain": terrain,
            }
        )
        if airspace is not UNSET:
            field_dict["airspace"] = airspace
        if cost is not UNSET:
            field_dict["cost"] = cost
        if description is not UNSET:
            field_dict["description"] = description
        if name is not UNSET:
            field_dict["name"] = name
        if planner is not UNSET:
            field_dict["planner"] = planner
        if vehicle is not UNSET:
            field_dict["vehicle"] = vehicle

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.airspace_dto import AirspaceDto
        from ..models.cost_dto import CostDto
        from ..models.mission_dto import MissionDto
        from ..models.planner_dto import PlannerDto
        from ..models.terrain_dto_type_0 import TerrainDtoType0
        from ..models.terrain_dto_type_1 import TerrainDtoType1
        from ..models.terrain_dto_type_2 import TerrainDtoType2
        from ..models.vehicle import Vehicle

        d = dict(src_dict)
        mission = MissionDto.from_dict(d.pop("mission"))

        def _parse_terrain(data: object) -> TerrainDtoType0 | TerrainDtoType1 | TerrainDtoType2:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_terrain_dto_type_0 = TerrainDtoType0.from_dict(data)

                return componentsschemas_terrain_dto_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_terrain_dto_type_1 = TerrainDtoType1.from_dict(data)

                return componentsschemas_terrain_dto_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_terrain_dto_type_2 = TerrainDtoType2.from_dict(data)

            return componentsschemas_terrain_dto_type_2

        terrain = _parse_terrain(d.pop("terrain"))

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

        def _parse_cost(data: object) -> CostDto | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                cost_type_1 = CostDto.from_dict(data)

                return cost_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CostDto | None | Unset, data)

        cost = _parse_cost(d.pop("cost", UNSET))

        def _parse_description(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        description = _parse_description(d.pop("description", UNSET))

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        def _parse_planner(data: object) -> None | PlannerDto | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                planner_type_1 = PlannerDto.from_dict(data)

                return planner_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlannerDto | Unset, data)

        planner = _parse_planner(d.pop("planner", UNSET))

        def _parse_vehicle(data: object) -> None | Unset | Vehicle:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                vehicle_type_1 = Vehicle.from_dict(data)

                return vehicle_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | Vehicle, data)

        vehicle = _parse_vehicle(d.pop("vehicle", UNSET))

        plan_request = cls(
            mission=mission,
            terrain=terrain,
            airspace=airspace,
            cost=cost,
            description=description,
            name=name,
            planner=planner,
            vehicle=vehicle,
        )

        return plan_request
