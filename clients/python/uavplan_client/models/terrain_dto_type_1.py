from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.terrain_dto_type_1_kind import TerrainDtoType1Kind

T = TypeVar("T", bound="TerrainDtoType1")


@_attrs_define
class TerrainDtoType1:
    """A heightmap: `heights[r][c]` is the ground at `x = c·cell_size_m`, `y = r·cell_size_m` (row 0 =
    south edge), bilinear in between; the box is `[0, (cols−1)·cell] × [0, (rows−1)·cell] × [0, max_altitude_m]`.

        Attributes:
            cell_size_m (float): Node spacing (m).
            heights (list[list[float]]): Rows of heights (m), all of equal length, at least 2 × 2.
            kind (TerrainDtoType1Kind):
            max_altitude_m (float): Box ceiling (m).
    """

    cell_size_m: float
    heights: list[list[float]]
    kind: TerrainDtoType1Kind
    max_altitude_m: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        cell_size_m = self.cell_size_m

        heights = []
        for heights_item_data in self.heights:
            heights_item = heights_item_data

            heights.append(heights_item)

        kind = self.kind.value

        max_altitude_m = self.max_altitude_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "cell_size_m": cell_size_m,
                "heights": heights,
                "kind": kind,
                "max_altitude_m": max_altitude_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        cell_size_m = d.pop("cell_size_m")

        heights = []
        _heights = d.pop("heights")
        for heights_item_data in _heights:
            heights_item = cast(list[float], heights_item_data)

            heights.append(heights_item)

        kind = TerrainDtoType1Kind(d.pop("kind"))

        max_altitude_m = d.pop("max_altitude_m")

        terrain_dto_type_1 = cls(
            cell_size_m=cell_size_m,
            heights=heights,
            kind=kind,
            max_altitude_m=max_altitude_m,
        )

        terrain_dto_type_1.additional_properties = d
        return terrain_dto_type_1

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
