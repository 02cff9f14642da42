from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.terrain_metadata import TerrainMetadata


T = TypeVar("T", bound="TerrainList")


@_attrs_define
class TerrainList:
    """The body of `GET /v1/terrains` (its schema: the handler writes the stored metadata as it is).

    Attributes:
        terrains (list[TerrainMetadata]): Oldest first.
    """

    terrains: list[TerrainMetadata]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        terrains = []
        for terrains_item_data in self.terrains:
            terrains_item = terrains_item_data.to_dict()
            terrains.append(terrains_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "terrains": terrains,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.terrain_metadata import TerrainMetadata

        d = dict(src_dict)
        terrains = []
        _terrains = d.pop("terrains")
        for terrains_item_data in _terrains:
            terrains_item = TerrainMetadata.from_dict(terrains_item_data)

            terrains.append(terrains_item)

        terrain_list = cls(
            terrains=terrains,
        )

        terrain_list.additional_properties = d
        return terrain_list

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
