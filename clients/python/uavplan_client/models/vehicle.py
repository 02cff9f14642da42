from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.vehicle_kind import VehicleKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pump import Pump


T = TypeVar("T", bound="Vehicle")


@_attrs_define
class Vehicle:
    """The vehicle of the energy model, one flat object for both kinds: the fixed-wing fields, the
    multirotor fields, and `vertical_speed_mps` and `battery_wh`, which both have. A field of the
    other kind is a 422 (docs/energy.md).

        Attributes:
            air_density_kg_m3 (float | None | Unset): Fixed wing: air density ρ (kg/m³). Default 1.39 (the paper).
            battery_wh (float | None | Unset): Both kinds: battery capacity (Wh). A coverage mission is split into sorties
                that each use at
                most 80 % of it. Fixed wing: optional, no default (no sorties). Multirotor: default 1560
                (30 Ah at 52 V, the Agras T40's battery).
            cruise_speed_mps (float | None | Unset): Multirotor: transit speed (m/s), the speed of a plan without coverage
                and of transit legs.
                Default 10.
            drag_coefficient (float | None | Unset): Fixed wing: drag coefficient C_D. Default 0.546 (the paper).
            empty_mass_kg (float | None | Unset): Multirotor: mass without liquid, battery included (kg). Default 50 (Agras
                T40 sheet).
            frontal_area_m2 (float | None | Unset): Fixed wing: frontal (windbreak) area S (m²). Default 1.2 (the paper).
            kind (None | Unset | VehicleKind):
            liquid_density_kg_l (float | None | Unset): Multirotor: density of the liquid (kg/L). Default 1.0 (water).
            mass_kg (float | None | Unset): Fixed wing: mass m (kg). Default 120 (the paper).
            max_flow_l_min (float | None | Unset): Multirotor: largest pump flow (L/min). Default 12 (two sprinklers of the
                class).
            max_spray_speed_mps (float | None | Unset): Multirotor: fastest spraying speed (m/s). Default 7 (the sheet's
                spray width is given at
                7 m/s; spraying speeds are 3–7 m/s).
            max_wind_mps (float | None | Unset): Multirotor: strongest wind it may spray in (m/s). Default 6 (Agras T40
                sheet).
            pump (None | Pump | Unset):
            rotor_area_m2 (float | None | Unset): Fixed wing: rotor disc area s of Eq. 15 (m²). Default 1.2 (the paper's S;
                it gives no s).
            rotor_count (int | None | Unset): Multirotor: number of rotors. Default 8 (Agras T40 sheet: four coaxial pairs).
            rotor_radius_m (float | None | Unset): Multirotor: rotor radius (m). Default 0.686 (Agras T40 sheet: 54 in
                propellers).
            service_time_s (float | None | Unset): Multirotor: time on the ground per refill and battery swap (s), ≥ 0.
                Default 120 (crews
                turn an aircraft around in 1–3 min).
            span_m (float | None | Unset): Fixed wing: width (span) b (m). Default 8.7 (the paper).
            speed_mps (float | None | Unset): Fixed wing: cruise airspeed v (m/s). Default 17 (the paper).
            tank_l (float | None | Unset): Multirotor: tank volume (L). Default 40 (Agras T40 sheet).
            vertical_speed_mps (float | None | Unset): Both kinds: vertical speed of take-off and landing (m/s); a
                multirotor also climbs and
                descends no faster. Default 3.
    """

    air_density_kg_m3: float | None | Unset = UNSET
    battery_wh: float | None | Unset = UNSET
    cruise_speed_mps: float | None | Unset = UNSET
    drag_coefficient: float | None | Unset = UNSET
    empty_mass_kg: float | None | Unset = UNSET
    frontal_area_m2: float | None | Unset = UNSET
    kind: None | Unset | VehicleKind = UNSET
    liquid_density_kg_l: float | None | Unset = UNSET
    mass_kg: float | None | Unset = UNSET
    max_flow_l_min: float | None | Unset = UNSET
    max_spray_speed_mps: float | None | Unset = UNSET
    max_wind_mps: float | None | Unset = UNSET
    pump: None | Pump | Unset = UNSET
    rotor_area_m2: float | None | Unset = UNSET
    rotor_count: int | None | Unset = UNSET
    rotor_radius_m: float | None | Unset = UNSET
    service_time_s: float | None | Unset = UNSET
    span_m: float | None | Unset = UNSET
    speed_mps: float | None | Unset = UNSET
    tank_l: float | None | Unset = UNSET
    vertical_speed_mps: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.pump import Pump

        air_density_kg_m3: float | None | Unset
        if isinstance(self.air_density_kg_m3, Unset):
            air_density_kg_m3 = UNSET
        else:
            air_density_kg_m3 = self.air_density_kg_m3

        battery_wh: float | None | Unset
        if isinstance(self.battery_wh, Unset):
            battery_wh = UNSET
        else:
            battery_wh = self.battery_wh

        cruise_speed_mps: float | None | Unset
        if isinstance(self.cruise_speed_mps, Unset):
            cruise_speed_mps = UNSET
        else:
            cruise_speed_mps = self.cruise_speed_mps

        drag_coefficient: float | None | Unset
        if isinstance(self.drag_coefficient, Unset):
            drag_coefficient = UNSET
        else:
            drag_coefficient = self.drag_coefficient

        empty_mass_kg: float | None | Unset
        if isinstance(self.empty_mass_kg, Unset):
            empty_mass_kg = UNSET
        else:
            empty_mass_kg = self.empty_mass_kg

        frontal_area_m2: float | None | Unset
        if isinstance(self.frontal_area_m2, Unset):
            frontal_area_m2 = UNSET
        else:
            frontal_area_m2 = self.frontal_area_m2

        kind: None | str | Unset
        if isinstance(self.kind, Unset):
            kind = UNSET
        elif isinstance(self.kind, VehicleKind):
            kind = self.kind.value
        else:
            kind = self.kind

        liquid_density_kg_l: float | None | Unset
        if isinstance(self.liquid_density_kg_l, Unset):
            liquid_density_kg_l = UNSET
        else:
            liquid_density_kg_l = self.liquid_density_kg_l

        mass_kg: float | None | Unset
        if isinstance(self.mass_kg, Unset):
            mass_kg = UNSET
        else:
            mass_kg = self.mass_kg

        max_flow_l_min: float | None | Unset
        if isinstance(self.max_flow_l_min, Unset):
            max_flow_l_min = UNSET
        else:
            max_flow_l_min = self.max_flow_l_min

        max_spray_speed_mps: float | None | Unset
        if isinstance(self.max_spray_speed_mps, Unset):
            max_spray_speed_mps = UNSET
        else:
            max_spray_speed_mps = self.max_spray_speed_mps

        max_wind_mps: float | None | Unset
        if isinstance(self.max_wind_mps, Unset):
            max_wind_mps = UNSET
        else:
            max_wind_mps = self.max_wind_mps

        pump: dict[str, Any] | None | Unset
        if isinstance(self.pump, Unset):
            pump = UNSET
        elif isinstance(self.pump, Pump):
            pump = self.pump.to_dict()
        else:
            pump = self.pump

        rotor_area_m2: float | None | Unset
        if isinstance(self.rotor_area_m2, Unset):
            rotor_area_m2 = UNSET
        else:
            rotor_area_m2 = self.rotor_area_m2

        rotor_count: int | None | Unset
        if isinstance(self.rotor_count, Unset):
            rotor_count = UNSET
        else:
            rotor_count = self.rotor_count

        rotor_radius_m: float | None | Unset
        if isinstance(self.rotor_radius_m, Unset):
            rotor_radius_m = UNSET
        else:
            rotor_radius_m = self.rotor_radius_m

        service_time_s: float | None | Unset
        if isinstance(self.service_time_s, Unset):
            service_time_s = UNSET
        else:
            service_time_s = self.service_time_s

        span_m: float | None | Unset
        if isinstance(self.span_m, Unset):
            span_m = UNSET
        else:
            span_m = self.span_m

        speed_mps: float | None | Unset
        if isinstance(self.speed_mps, Unset):
            speed_mps = UNSET
        else:
            speed_mps = self.speed_mps

        tank_l: float | None | Unset
        if isinstance(self.tank_l, Unset):
            tank_l = UNSET
        else:
            tank_l = self.tank_l

        vertical_speed_mps: float | None | Unset
        if isinstance(self.vertical_speed_mps, Unset):
            vertical_speed_mps = UNSET
        else:
            vertical_speed_mps = self.vertical_speed_mps

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if air_density_kg_m3 is not UNSET:
            field_dict["air_density_kg_m3"] = air_density_kg_m3
        if battery_wh is not UNSET:
            field_dict["battery_wh"] = battery_wh
        if cruise_speed_mps is not UNSET:
            field_dict["cruise_speed_mps"] = cruise_speed_mps
        if drag_coefficient is not UNSET:
            field_dict["drag_coefficient"] = drag_coefficient
        if empty_mass_kg is not UNSET:
            field_dict["empty_mass_kg"] = empty_mass_kg
        if frontal_area_m2 is not UNSET:
            field_dict["frontal_area_m2"] = frontal_area_m2
        if kind is not UNSET:
            field_dict["kind"] = kind
        if liquid_density_kg_l is not UNSET:
            field_dict["liquid_density_kg_l"] = liquid_density_kg_l
        if mass_kg is not UNSET:
            field_dict["mass_kg"] = mass_kg
        if max_flow_l_min is not UNSET:
            field_dict["max_flow_l_min"] = max_flow_l_min
        if max_spray_speed_mps is not UNSET:
            field_dict["max_spray_speed_mps"] = max_spray_speed_mps
        if max_wind_mps is not UNSET:
            field_dict["max_wind_mps"] = max_wind_mps
        if pump is not UNSET:
            field_dict["pump"] = pump
        if rotor_area_m2 is not UNSET:
            field_dict["rotor_area_m2"] = rotor_area_m2
        if rotor_count is not UNSET:
            field_dict["rotor_count"] = rotor_count
        if rotor_radius_m is not UNSET:
            field_dict["rotor_radius_m"] = rotor_radius_m
        if service_time_s is not UNSET:
            field_dict["service_time_s"] = service_time_s
        if span_m is not UNSET:
            field_dict["span_m"] = span_m
        if speed_mps is not UNSET:
            field_dict["speed_mps"] = speed_mps
        if tank_l is not UNSET:
            field_dict["tank_l"] = tank_l
        if vertical_speed_mps is not UNSET:
            field_dict["vertical_speed_mps"] = vertical_speed_mps

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.pump import Pump

        d = dict(src_dict)

        def _parse_air_density_kg_m3(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        air_density_kg_m3 = _parse_air_density_kg_m3(d.pop("air_density_kg_m3", UNSET))

        def _parse_battery_wh(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        battery_wh = _parse_battery_wh(d.pop("battery_wh", UNSET))

        def _parse_cruise_speed_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        cruise_speed_mps = _parse_cruise_speed_mps(d.pop("cruise_speed_mps", UNSET))

        def _parse_drag_coefficient(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        drag_coefficient = _parse_drag_coefficient(d.pop("drag_coefficient", UNSET))

        def _parse_empty_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        empty_mass_kg = _parse_empty_mass_kg(d.pop("empty_mass_kg", UNSET))

        def _parse_frontal_area_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        frontal_area_m2 = _parse_frontal_area_m2(d.pop("frontal_area_m2", UNSET))

        def _parse_kind(data: object) -> None | Unset | VehicleKind:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                kind_type_1 = VehicleKind(data)

                return kind_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | VehicleKind, data)

        kind = _parse_kind(d.pop("kind", UNSET))

        def _parse_liquid_density_kg_l(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        liquid_density_kg_l = _parse_liquid_density_kg_l(d.pop("liquid_density_kg_l", UNSET))

        def _parse_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mass_kg = _parse_mass_kg(d.pop("mass_kg", UNSET))

        def _parse_max_flow_l_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_flow_l_min = _parse_max_flow_l_min(d.pop("max_flow_l_min", UNSET))

        def _parse_max_spray_speed_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_spray_speed_mps = _parse_max_spray_speed_mps(d.pop("max_spray_speed_mps", UNSET))

        def _parse_max_wind_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_wind_mps = _parse_max_wind_mps(d.pop("max_wind_mps", UNSET))

        def _parse_pump(data: object) -> None | Pump | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                pump_type_1 = Pump.from_dict(data)

                return pump_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Pump | Unset, data)

        pump = _parse_pump(d.pop("pump", UNSET))

        def _parse_rotor_area_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rotor_area_m2 = _parse_rotor_area_m2(d.pop("rotor_area_m2", UNSET))

        def _parse_rotor_count(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        rotor_count = _parse_rotor_count(d.pop("rotor_count", UNSET))

        def _parse_rotor_radius_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rotor_radius_m = _parse_rotor_radius_m(d.pop("rotor_radius_m", UNSET))

        def _parse_service_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        service_time_s = _parse_service_time_s(d.pop("service_time_s", UNSET))

        def _parse_span_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        span_m = _parse_span_m(d.pop("span_m", UNSET))

        def _parse_speed_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_mps = _parse_speed_mps(d.pop("speed_mps", UNSET))

        def _parse_tank_l(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tank_l = _parse_tank_l(d.pop("tank_l", UNSET))

        def _parse_vertical_speed_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        vertical_speed_mps = _parse_vertical_speed_mps(d.pop("vertical_speed_mps", UNSET))

        vehicle = cls(
            air_density_kg_m3=air_density_kg_m3,
            battery_wh=battery_wh,
            cruise_speed_mps=cruise_speed_mps,
            drag_coefficient=drag_coefficient,
            empty_mass_kg=empty_mass_kg,
            frontal_area_m2=frontal_area_m2,
            kind=kind,
            liquid_density_kg_l=liquid_density_kg_l,
            mass_kg=mass_kg,
            max_flow_l_min=max_flow_l_min,
            max_spray_speed_mps=max_spray_speed_mps,
            max_wind_mps=max_wind_mps,
            pump=pump,
            rotor_area_m2=rotor_area_m2,
            rotor_count=rotor_count,
            rotor_radius_m=rotor_radius_m,
            service_time_s=service_time_s,
            span_m=span_m,
            speed_mps=speed_mps,
            tank_l=tank_l,
            vertical_speed_mps=vertical_speed_mps,
        )

        return vehicle
