from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Energy")


@_attrs_define
class Energy:
    """The energy estimate of one path.

    Attributes:
        climb_j (float): Climb work m·g·Σ max(0, Δz) along the polyline (J).
        cruise_j (float): Energy of the flight along the polyline, without the climb work (J).
        cruise_power_w (float): Power in level flight at the cruise speed (W); a multirotor's at its take-off mass.
        cruise_time_s (float): Time along the polyline (s).
        flight_time_s (float): Total flight time (s).
        total_j (float): Sum of the three terms (J).
        total_wh (float): The total in watt-hours.
        vertical_j (float): Take-off + landing energy (J).
        vertical_power_w (float): Vertical take-off/landing power (W); a multirotor's hover power at its take-off mass.
        vertical_time_s (float): Take-off + landing time (s).
    """

    climb_j: float
    cruise_j: float
    cruise_power_w: float
    cruise_time_s: float
    flight_time_s: float
    total_j: float
    total_wh: float
    vertical_j: float
    vertical_power_w: float
    vertical_time_s: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        climb_j = self.climb_j

        cruise_j = self.cruise_j

        cruise_power_w = self.cruise_power_w

        cruise_time_s = self.cruise_time_s

        flight_time_s = self.flight_time_s

        total_j = self.total_j

        total_wh = self.total_wh

        vertical_j = self.vertical_j

        vertical_power_w = self.vertical_power_w

        vertical_time_s = self.vertical_time_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "climb_j": climb_j,
                "cruise_j": cruise_j,
                "cruise_power_w": cruise_power_w,
                "cruise_time_s": cruise_time_s,
                "flight_time_s": flight_time_s,
                "total_j": total_j,
                "total_wh": total_wh,
                "vertical_j": vertical_j,
                "vertical_power_w": vertical_power_w,
                "vertical_time_s": vertical_time_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        climb_j = d.pop("climb_j")

        cruise_j = d.pop("cruise_j")

        cruise_power_w = d.pop("cruise_power_w")

        cruise_time_s = d.pop("cruise_time_s")

        flight_time_s = d.pop("flight_time_s")

        total_j = d.pop("total_j")

        total_wh = d.pop("total_wh")

        vertical_j = d.pop("vertical_j")

        vertical_power_w = d.pop("vertical_power_w")

        vertical_time_s = d.pop("vertical_time_s")

        energy = cls(
            climb_j=climb_j,
            cruise_j=cruise_j,
            cruise_power_w=cruise_power_w,
            cruise_time_s=cruise_time_s,
            flight_time_s=flight_time_s,
            total_j=total_j,
            total_wh=total_wh,
            vertical_j=vertical_j,
            vertical_power_w=vertical_power_w,
            vertical_time_s=vertical_time_s,
        )

        energy.additional_properties = d
        return energy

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
