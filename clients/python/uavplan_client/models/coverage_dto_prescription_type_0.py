from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="CoverageDtoPrescriptionType0")


@_attrs_define
class CoverageDtoPrescriptionType0:
    """Rates by zone instead of `rate_l_ha` (which it excludes): a GeoJSON FeatureCollection of
    Polygon/MultiPolygon features, each with a `rate_l_ha` property (L/ha, in [0, 1000]; 0: not
    sprayed there), `[lon, lat]` over a geo-referenced terrain or with `mission.origin`, else
    local `[x, y]` metres. Features may share edges but not overlap. Same vehicle rules as
    `rate_l_ha` (docs/coverage.md).

    """

    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        coverage_dto_prescription_type_0 = cls()

        coverage_dto_prescription_type_0.additional_properties = d
        return coverage_dto_prescription_type_0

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
