from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.geo_position import GeoPosition


T = TypeVar("T", bound="Sortie")


@_attrs_define
class Sortie:
    """One sortie of a mission split by `vehicle.battery_wh`.

    Attributes:
        energy_wh (float): Energy it uses by the energy model (Wh).
        flight_time_s (float): Its flight time (s).
        from_ (int): Index of its first waypoint (the take-off point).
        returns_to (list[float]): Where it lands, `[x, y, z]` (the mission's end: `end`, else `start`).
        spray_length_m (float): Horizontal length of its spray legs (m).
        to (int): Index of its last waypoint (where it lands).
        end_mass_kg (float | None | Unset): A spraying job's all-up mass at landing (kg).
        liquid_l (float | None | Unset): A spraying job's litres this sortie sprays (L), ≤ `vehicle.tank_l`; absent
            otherwise.
        resume_at (int | None | Unset): A spraying job's: the waypoint (index into `waypoints`) where this sortie
            resumes the line
            the previous one left mid-way, the first point it sprays; null when it starts at the start
            of a line; absent without a rate.
        returns_to_wgs84 (GeoPosition | None | Unset):
        sprayed_m2 (float | None | Unset): A spraying job's area under this sortie's spray lines: spray length × line
            spacing (m²).
        start_mass_kg (float | None | Unset): A spraying job's all-up mass at take-off: empty + the liquid it carries
            (kg).
    """

    energy_wh: float
    flight_time_s: float
    from_: int
    returns_to: list[float]
    spray_length_m: float
    to: int
    end_mass_kg: float | None | Unset = UNSET
    liquid_l: float | None | Unset = UNSET
    resume_at: int | None | Unset = UNSET
    returns_to_wgs84: GeoPosition | None | Unset = UNSET
    sprayed_m2: float | None | Unset = UNSET
    start_mass_kg: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.geo_position import GeoPosition

        energy_wh = self.energy_wh

        flight_time_s = self.flight_time_s

        from_ = self.from_

        returns_to = self.returns_to

        spray_length_m = self.spray_length_m

        to = self.to

        end_mass_kg: float | None | Unset
        if isinstance(self.end_mass_kg, Unset):
            end_mass_kg = UNSET
        else:
            end_mass_kg = self.end_mass_kg

        liquid_l: float | None | Unset
        if isinstance(self.liquid_l, Unset):
            liquid_l = UNSET
        else:
            liquid_l = self.liquid_l

        resume_at: int | None | Unset
        if isinstance(self.resume_at, Unset):
            resume_at = UNSET
        else:
            resume_at = self.resume_at

        returns_to_wgs84: dict[str, Any] | None | Unset
        if isinstance(self.returns_to_wgs84, Unset):
            returns_to_wgs84 = UNSET
        elif isinstance(self.returns_to_wgs84, GeoPosition):
            returns_to_wgs84 = self.returns_to_wgs84.to_dict()
        else:
            returns_to_wgs84 = self.returns_to_wgs84

        sprayed_m2: float | None | Unset
        if isinstance(self.sprayed_m2, Unset):
            sprayed_m2 = UNSET
        else:
            sprayed_m2 = self.sprayed_m2

        start_mass_kg: float | None | Unset
        if isinstance(self.start_mass_kg, Unset):
            start_mass_kg = UNSET
        else:
            start_mass_kg = self.start_mass_kg

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "energy_wh": energy_wh,
                "flight_time_s": flight_time_s,
                "from": from_,
                "returns_to": returns_to,
                "spray_length_m": spray_length_m,
                "to": to,
            }
        )
        if end_mass_kg is not UNSET:
            field_dict["end_mass_kg"] = end_mass_kg
        if liquid_l is not UNSET:
            field_dict["liquid_l"] = liquid_l
        if resume_at is not UNSET:
            field_dict["resume_at"] = resume_at
        if returns_to_wgs84 is not UNSET:
            field_dict["returns_to_wgs84"] = returns_to_wgs84
        if sprayed_m2 is not UNSET:
            field_dict["sprayed_m2"] = sprayed_m2
        if start_mass_kg is not UNSET:
            field_dict["start_mass_kg"] = start_mass_kg

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.geo_position import GeoPosition

        d = dict(src_dict)
        energy_wh = d.pop("energy_wh")

        flight_time_s = d.pop("flight_time_s")

        from_ = d.pop("from")

        returns_to = cast(list[float], d.pop("returns_to"))

        spray_length_m = d.pop("spray_length_m")

        to = d.pop("to")

        def _parse_end_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        end_mass_kg = _parse_end_mass_kg(d.pop("end_mass_kg", UNSET))

        def _parse_liquid_l(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        liquid_l = _parse_liquid_l(d.pop("liquid_l", UNSET))

        def _parse_resume_at(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        resume_at = _parse_resume_at(d.pop("resume_at", UNSET))

        def _parse_returns_to_wgs84(data: object) -> GeoPosition | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                returns_to_wgs84_type_1 = GeoPosition.from_dict(data)

                return returns_to_wgs84_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GeoPosition | None | Unset, data)

        returns_to_wgs84 = _parse_returns_to_wgs84(d.pop("returns_to_wgs84", UNSET))

        def _parse_sprayed_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sprayed_m2 = _parse_sprayed_m2(d.pop("sprayed_m2", UNSET))

        def _parse_start_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        start_mass_kg = _parse_start_mass_kg(d.pop("start_mass_kg", UNSET))

        sortie = cls(
            energy_wh=energy_wh,
            flight_time_s=flight_time_s,
            from_=from_,
            returns_to=returns_to,
            spray_length_m=spray_length_m,
            to=to,
            end_mass_kg=end_mass_kg,
            liquid_l=liquid_l,
            resume_at=resume_at,
            returns_to_wgs84=returns_to_wgs84,
            sprayed_m2=sprayed_m2,
            start_mass_kg=start_mass_kg,
        )

        sortie.additional_properties = d
        return sortie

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
