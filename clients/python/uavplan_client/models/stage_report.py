from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="StageReport")


@_attrs_define
class StageReport:
    """What one stage did.

    Attributes:
        elapsed_ms (float): Wall time (ms).
        evaluations (int): Cost evaluations the stage spent.
        stage (str): `route_seed`, `route_alt` (an alternative corridor of the lattice search, or a curve fitted
            through a corridor whose first seed failed verification), `optimize` or `polish`. A
            coverage mission's transit legs are prefixed `transit_<k>/`, and a leg not planned by the
            pipeline is `transit_<k>/straight` (its straight line verified clear, flown as it is) or
            `transit_<k>/reversed` (an earlier leg flown backwards, verified again).
        feasible (bool | None | Unset): Whether that path verified feasible on the exact terrain.
        length_m (float | None | Unset): Length of the stage's path (m), sampled as waypoints.
    """

    elapsed_ms: float
    evaluations: int
    stage: str
    feasible: bool | None | Unset = UNSET
    length_m: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        elapsed_ms = self.elapsed_ms

        evaluations = self.evaluations

        stage = self.stage

        feasible: bool | None | Unset
        if isinstance(self.feasible, Unset):
            feasible = UNSET
        else:
            feasible = self.feasible

        length_m: float | None | Unset
        if isinstance(self.length_m, Unset):
            length_m = UNSET
        else:
            length_m = self.length_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "elapsed_ms": elapsed_ms,
                "evaluations": evaluations,
                "stage": stage,
            }
        )
        if feasible is not UNSET:
            field_dict["feasible"] = feasible
        if length_m is not UNSET:
            field_dict["length_m"] = length_m

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        elapsed_ms = d.pop("elapsed_ms")

        evaluations = d.pop("evaluations")

        stage = d.pop("stage")

        def _parse_feasible(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        feasible = _parse_feasible(d.pop("feasible", UNSET))

        def _parse_length_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        length_m = _parse_length_m(d.pop("length_m", UNSET))

        stage_report = cls(
            elapsed_ms=elapsed_ms,
            evaluations=evaluations,
            stage=stage,
            feasible=feasible,
            length_m=length_m,
        )

        stage_report.additional_properties = d
        return stage_report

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
