from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.collision import Collision
from ..models.penalty_mode import PenaltyMode
from ..types import UNSET, Unset

T = TypeVar("T", bound="CostDto")


@_attrs_define
class CostDto:
    """Cost weighting.

    Attributes:
        collision (Collision | None | Unset):
        energy_weight (float | None | Unset): Weight of the energy estimate per joule (default 0: the cost of a feasible
            path is its length).
        penalty (None | PenaltyMode | Unset):
    """

    collision: Collision | None | Unset = UNSET
    energy_weight: float | None | Unset = UNSET
    penalty: None | PenaltyMode | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        collision: None | str | Unset
        if isinstance(self.collision, Unset):
            collision = UNSET
        elif isinstance(self.collision, Collision):
            collision = self.collision.value
        else:
            collision = self.collision

        energy_weight: float | None | Unset
        if isinstance(self.energy_weight, Unset):
            energy_weight = UNSET
        else:
            energy_weight = self.energy_weight

        penalty: None | str | Unset
        if isinstance(self.penalty, Unset):
            penalty = UNSET
        elif isinstance(self.penalty, PenaltyMode):
            penalty = self.penalty.value
        else:
            penalty = self.penalty

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if collision is not UNSET:
            field_dict["collision"] = collision
        if energy_weight is not UNSET:
            field_dict["energy_weight"] = energy_weight
        if penalty is not UNSET:
            field_dict["penalty"] = penalty

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)

        def _parse_collision(data: object) -> Collision | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                collision_type_1 = Collision(data)

                return collision_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Collision | None | Unset, data)

        collision = _parse_collision(d.pop("collision", UNSET))

        def _parse_energy_weight(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        energy_weight = _parse_energy_weight(d.pop("energy_weight", UNSET))

        def _parse_penalty(data: object) -> None | PenaltyMode | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                penalty_type_1 = PenaltyMode(data)

                return penalty_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PenaltyMode | Unset, data)

        penalty = _parse_penalty(d.pop("penalty", UNSET))

        cost_dto = cls(
            collision=collision,
            energy_weight=energy_weight,
            penalty=penalty,
        )

        return cost_dto
