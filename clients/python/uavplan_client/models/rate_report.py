from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="RateReport")


@_attrs_define
class RateReport:
    """One prescription feature in `coverage.rates`.

    Attributes:
        area_m2 (float): Its area inside the field minus exclusions (m²).
        feature (int): The feature's index in `mission.coverage.prescription.features`.
        liquid_l (float): Litres sprayed inside it: rate × `sprayed_m2` / 10 000.
        rate_l_ha (float): Its rate (L/ha).
        sprayed_m2 (float): What the spray segments inside it cover: their horizontal length × line spacing (m²).
    """

    area_m2: float
    feature: int
    liquid_l: float
    rate_l_ha: float
    sprayed_m2: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        area_m2 = self.area_m2

        feature = self.feature

        liquid_l = self.liquid_l

        rate_l_ha = self.rate_l_ha

        sprayed_m2 = self.sprayed_m2

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "area_m2": area_m2,
                "feature": feature,
                "liquid_l": liquid_l,
                "rate_l_ha": rate_l_ha,
                "sprayed_m2": sprayed_m2,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        area_m2 = d.pop("area_m2")

        feature = d.pop("feature")

        liquid_l = d.pop("liquid_l")

        rate_l_ha = d.pop("rate_l_ha")

        sprayed_m2 = d.pop("sprayed_m2")

        rate_report = cls(
            area_m2=area_m2,
            feature=feature,
            liquid_l=liquid_l,
            rate_l_ha=rate_l_ha,
            sprayed_m2=sprayed_m2,
        )

        rate_report.additional_properties = d
        return rate_report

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
