from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.sortie import Sortie


T = TypeVar("T", bound="SortieReport")


@_attrs_define
class SortieReport:
    """The sorties of a coverage mission flown with `vehicle.battery_wh`.

    Attributes:
        battery_wh (float): The battery capacity given (Wh).
        count (int): Number of sorties.
        list_ (list[Sortie]): Each sortie, in flight order.
        reserve_fraction (float): Fraction of it kept in reserve (0.2).
        usable_wh (float): What one sortie may use: `(1 − reserve_fraction) · battery_wh` (Wh).
    """

    battery_wh: float
    count: int
    list_: list[Sortie]
    reserve_fraction: float
    usable_wh: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        battery_wh = self.battery_wh

        count = self.count

        list_ = []
        for list_item_data in self.list_:
            list_item = list_item_data.to_dict()
            list_.append(list_item)

        reserve_fraction = self.reserve_fraction

        usable_wh = self.usable_wh

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "battery_wh": battery_wh,
                "count": count,
                "list": list_,
                "reserve_fraction": reserve_fraction,
                "usable_wh": usable_wh,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.sortie import Sortie

        d = dict(src_dict)
        battery_wh = d.pop("battery_wh")

        count = d.pop("count")

        list_ = []
        _list_ = d.pop("list")
        for list_item_data in _list_:
            list_item = Sortie.from_dict(list_item_data)

            list_.append(list_item)

        reserve_fraction = d.pop("reserve_fraction")

        usable_wh = d.pop("usable_wh")

        sortie_report = cls(
            battery_wh=battery_wh,
            count=count,
            list_=list_,
            reserve_fraction=reserve_fraction,
            usable_wh=usable_wh,
        )

        sortie_report.additional_properties = d
        return sortie_report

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
