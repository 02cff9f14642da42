from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.terrain_dto_type_0_kind import TerrainDtoType0Kind

if TYPE_CHECKING:
    from ..models.peak_dto import PeakDto


T = TypeVar("T", bound="TerrainDtoType0")


@_attrs_define
class TerrainDtoType0:
    """Sum of Gaussian peaks (paper Eq. 1) on the box `[0, size[0]] × [0, size[1]] × [0, size[2]]`.

    Attributes:
        kind (TerrainDtoType0Kind):
        peaks (list[PeakDto]): The peaks (at least one).
        size (list[float]): Box size `[X, Y, Z]` in metres.
    """

    kind: TerrainDtoType0Kind
    peaks: list[PeakDto]
    size: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        peaks = []
        for peaks_item_data in self.peaks:
            peaks_item = peaks_item_data.to_dict()
            peaks.append(peaks_item)

        size = self.size

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "kind": kind,
                "peaks": peaks,
                "size": size,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.peak_dto import PeakDto

        d = dict(src_dict)
        kind = TerrainDtoType0Kind(d.pop("kind"))

        peaks = []
        _peaks = d.pop("peaks")
        for peaks_item_data in _peaks:
            peaks_item = PeakDto.from_dict(peaks_item_data)

            peaks.append(peaks_item)

        size = cast(list[float], d.pop("size"))

        terrain_dto_type_0 = cls(
            kind=kind,
            peaks=peaks,
            size=size,
        )

        terrain_dto_type_0.additional_properties = d
        return terrain_dto_type_0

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
