from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="CostTerms")


@_attrs_define
class CostTerms:
    """Every term of one evaluation.

    Attributes:
        boundary (float): Dc: boundary penalty.
        energy (float): Energy term `w_E · E` as added to the total.
        energy_j (float): Energy estimate E of the sampled curve (J), whatever its weight.
        length (float): Vc: length of the sampled curve (m).
        terrain (float): Tc: terrain (clearance and ceiling) penalty.
        total (float): Total cost.
        violations (int): Violating samples.
        joints (float | Unset): Via-point joint penalty (a leg leaving or arriving too far from the joint direction).
        zones (float | Unset): Zc: no-fly zone penalty.
    """

    boundary: float
    energy: float
    energy_j: float
    length: float
    terrain: float
    total: float
    violations: int
    joints: float | Unset = UNSET
    zones: float | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        boundary = self.boundary

        energy = self.energy

        energy_j = self.energy_j

        length = self.length

        terrain = self.terrain

        total = self.total

        violations = self.violations

        joints = self.joints

        zones = self.zones

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "boundary": boundary,
                "energy": energy,
                "energy_j": energy_j,
                "length": length,
                "terrain": terrain,
                "total": total,
                "violations": violations,
            }
        )
        if joints is not UNSET:
            field_dict["joints"] = joints
        if zones is not UNSET:
            field_dict["zones"] = zones

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        boundary = d.pop("boundary")

        energy = d.pop("energy")

        energy_j = d.pop("energy_j")

        length = d.pop("length")

        terrain = d.pop("terrain")

        total = d.pop("total")

        violations = d.pop("violations")

        joints = d.pop("joints", UNSET)

        zones = d.pop("zones", UNSET)

        cost_terms = cls(
            boundary=boundary,
            energy=energy,
            energy_j=energy_j,
            length=length,
            terrain=terrain,
            total=total,
            violations=violations,
            joints=joints,
            zones=zones,
        )

        cost_terms.additional_properties = d
        return cost_terms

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
