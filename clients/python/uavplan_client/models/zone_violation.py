from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="ZoneViolation")


@_attrs_define
class ZoneViolation:
    """The first point of the polyline found inside a no-fly zone.

    Attributes:
        position (list[float]): A point of that segment inside the zone.
        segment (int): Index of the waypoint segment (from waypoint `segment` to `segment + 1`).
        zone (int): Index of the zone (`airspace.no_fly` first, then the GeoJSON zones in order).
        name (None | str | Unset): The zone's name, if it has one.
    """

    position: list[float]
    segment: int
    zone: int
    name: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        position = self.position

        segment = self.segment

        zone = self.zone

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "position": position,
                "segment": segment,
                "zone": zone,
            }
        )
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        position = cast(list[float], d.pop("position"))

        segment = d.pop("segment")

        zone = d.pop("zone")

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        zone_violation = cls(
            position=position,
            segment=segment,
            zone=zone,
            name=name,
        )

        zone_violation.additional_properties = d
        return zone_violation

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
