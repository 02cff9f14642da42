from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.segment_kind import SegmentKind
from ..types import UNSET, Unset

T = TypeVar("T", bound="Segment")


@_attrs_define
class Segment:
    """A range of waypoints `from..=to` of one kind.

    Attributes:
        from_ (int): Index of its first waypoint.
        kind (SegmentKind): What a range of waypoints is.
        to (int): Index of its last waypoint.
        flow_l_min (float | None | Unset): A spraying job's spray segment: the pump flow, rate × line spacing × speed ×
            0.006 (L/min);
            absent otherwise.
        rate_l_ha (float | None | Unset): A spraying job's spray segment: the application rate (L/ha); absent otherwise.
        speed_mps (float | None | Unset): A spraying job's (`rate_l_ha`) horizontal ground speed along it (m/s); absent
            otherwise.
    """

    from_: int
    kind: SegmentKind
    to: int
    flow_l_min: float | None | Unset = UNSET
    rate_l_ha: float | None | Unset = UNSET
    speed_mps: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from_ = self.from_

        kind = self.kind.value

        to = self.to

        flow_l_min: float | None | Unset
        if isinstance(self.flow_l_min, Unset):
            flow_l_min = UNSET
        else:
            flow_l_min = self.flow_l_min

        rate_l_ha: float | None | Unset
        if isinstance(self.rate_l_ha, Unset):
            rate_l_ha = UNSET
        else:
            rate_l_ha = self.rate_l_ha

        speed_mps: float | None | Unset
        if isinstance(self.speed_mps, Unset):
            speed_mps = UNSET
        else:
            speed_mps = self.speed_mps

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "from": from_,
                "kind": kind,
                "to": to,
            }
        )
        if flow_l_min is not UNSET:
            field_dict["flow_l_min"] = flow_l_min
        if rate_l_ha is not UNSET:
            field_dict["rate_l_ha"] = rate_l_ha
        if speed_mps is not UNSET:
            field_dict["speed_mps"] = speed_mps

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        from_ = d.pop("from")

        kind = SegmentKind(d.pop("kind"))

        to = d.pop("to")

        def _parse_flow_l_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        flow_l_min = _parse_flow_l_min(d.pop("flow_l_min", UNSET))

        def _parse_rate_l_ha(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rate_l_ha = _parse_rate_l_ha(d.pop("rate_l_ha", UNSET))

        def _parse_speed_mps(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_mps = _parse_speed_mps(d.pop("speed_mps", UNSET))

        segment = cls(
            from_=from_,
            kind=kind,
            to=to,
            flow_l_min=flow_l_min,
            rate_l_ha=rate_l_ha,
            speed_mps=speed_mps,
        )

        segment.additional_properties = d
        return segment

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
