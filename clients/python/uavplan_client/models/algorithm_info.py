from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.algorithm_info_params_item import AlgorithmInfoParamsItem


T = TypeVar("T", bound="AlgorithmInfo")


@_attrs_define
class AlgorithmInfo:
    """One algorithm and its parameters.

    Attributes:
        name (str): Registry name, used as `planner.algorithm`.
        params (list[AlgorithmInfoParamsItem]): Parameters for `planner.params`, with type, range and default.
        reconstructed (bool): True when the paper's source could not be found and the algorithm was reconstructed.
        summary (str): What it is.
    """

    name: str
    params: list[AlgorithmInfoParamsItem]
    reconstructed: bool
    summary: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        params = []
        for params_item_data in self.params:
            params_item = params_item_data.to_dict()
            params.append(params_item)

        reconstructed = self.reconstructed

        summary = self.summary

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "params": params,
                "reconstructed": reconstructed,
                "summary": summary,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.algorithm_info_params_item import AlgorithmInfoParamsItem

        d = dict(src_dict)
        name = d.pop("name")

        params = []
        _params = d.pop("params")
        for params_item_data in _params:
            params_item = AlgorithmInfoParamsItem.from_dict(params_item_data)

            params.append(params_item)

        reconstructed = d.pop("reconstructed")

        summary = d.pop("summary")

        algorithm_info = cls(
            name=name,
            params=params,
            reconstructed=reconstructed,
            summary=summary,
        )

        algorithm_info.additional_properties = d
        return algorithm_info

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
