from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="StagePoint")


@_attrs_define
class StagePoint:
    """One point of the convergence record after the optimizer: a later stage's verified path and cost.

    Attributes:
        cost (float): The stage's cost (the same cost model as `convergence` and `cost`).
        feasible (bool): Whether that polyline verified feasible on the exact terrain.
        length_m (float): Length of its waypoint polyline (m).
        stage (str): `route_seed`, `polish`, or `chosen` (last: the returned candidate; its cost is `cost.total`).
    """

    cost: float
    feasible: bool
    length_m: float
    stage: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        cost = self.cost

        feasible = self.feasible

        length_m = self.length_m

        stage = self.stage

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cost": cost,
                "feasible": feasible,
                "length_m": length_m,
                "stage": stage,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        cost = d.pop("cost")

        feasible = d.pop("feasible")

        length_m = d.pop("length_m")

        stage = d.pop("stage")

        stage_point = cls(
            cost=cost,
            feasible=feasible,
            length_m=length_m,
            stage=stage,
        )

        stage_point.additional_properties = d
        return stage_point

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
