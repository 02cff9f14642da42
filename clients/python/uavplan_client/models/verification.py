from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.zone_violation import ZoneViolation


T = TypeVar("T", bound="Verification")


@_attrs_define
class Verification:
    """The verdict on a polyline.

    Attributes:
        checks (int): Exact terrain evaluations spent.
        feasible (bool): Proven inside the box and clear of terrain + clearance (and under the ceiling) everywhere.
        inside_box (bool): Every vertex inside the box.
        max_agl_m (float): Largest height above the exact terrain found at those points (m).
        min_clearance_m (float): Smallest height above the exact terrain found at the vertices and the verifier's check
            points (m).
        first_violation (list[float] | None | Unset): The first point found in violation, if any.
        zone_violation (None | Unset | ZoneViolation):
    """

    checks: int
    feasible: bool
    inside_box: bool
    max_agl_m: float
    min_clearance_m: float
    first_violation: list[float] | None | Unset = UNSET
    zone_violation: None | Unset | ZoneViolation = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.zone_violation import ZoneViolation

        checks = self.checks

        feasible = self.feasible

        inside_box = self.inside_box

        max_agl_m = self.max_agl_m

        min_clearance_m = self.min_clearance_m

        first_violation: list[float] | None | Unset
        if isinstance(self.first_violation, Unset):
            first_violation = UNSET
        elif isinstance(self.first_violation, list):
            first_violation = self.first_violation

        else:
            first_violation = self.first_violation

        zone_violation: dict[str, Any] | None | Unset
        if isinstance(self.zone_violation, Unset):
            zone_violation = UNSET
        elif isinstance(self.zone_violation, ZoneViolation):
            zone_violation = self.zone_violation.to_dict()
        else:
            zone_violation = self.zone_violation

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "checks": checks,
                "feasible": feasible,
                "inside_box": inside_box,
                "max_agl_m": max_agl_m,
                "min_clearance_m": min_clearance_m,
            }
        )
        if first_violation is not UNSET:
            field_dict["first_violation"] = first_violation
        if zone_violation is not UNSET:
            field_dict["zone_violation"] = zone_violation

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.zone_violation import ZoneViolation

        d = dict(src_dict)
        checks = d.pop("checks")

        feasible = d.pop("feasible")

        inside_box = d.pop("inside_box")

        max_agl_m = d.pop("max_agl_m")

        min_clearance_m = d.pop("min_clearance_m")

        def _parse_first_violation(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                first_violation_type_0 = cast(list[float], data)

                return first_violation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        first_violation = _parse_first_violation(d.pop("first_violation", UNSET))

        def _parse_zone_violation(data: object) -> None | Unset | ZoneViolation:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                zone_violation_type_1 = ZoneViolation.from_dict(data)

                return zone_violation_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | ZoneViolation, data)

        zone_violation = _parse_zone_violation(d.pop("zone_violation", UNSET))

        verification = cls(
            checks=checks,
            feasible=feasible,
            inside_box=inside_box,
            max_agl_m=max_agl_m,
            min_clearance_m=min_clearance_m,
            first_violation=first_violation,
            zone_violation=zone_violation,
        )

        verification.additional_properties = d
        return verification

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
