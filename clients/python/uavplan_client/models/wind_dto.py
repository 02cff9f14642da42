from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="WindDto")


@_attrs_define
class WindDto:
    """`mission.wind`: a constant wind over the field, meteorological (where it blows from).

    Attributes:
        from_deg (float): Where the wind blows from (°, clockwise from north: 0 north, 90 east), in [-360, 360].
        speed_mps (float): Wind speed (m/s), in [0, 100].
    """

    from_deg: float
    speed_mps: float

    def to_dict(self) -> dict[str, Any]:
        from_deg = self.from_deg

        speed_mps = self.speed_mps

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "from_deg": from_deg,
                "speed_mps": speed_mps,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        from_deg = d.pop("from_deg")

        speed_mps = d.pop("speed_mps")

        wind_dto = cls(
            from_deg=from_deg,
            speed_mps=speed_mps,
        )

        return wind_dto
