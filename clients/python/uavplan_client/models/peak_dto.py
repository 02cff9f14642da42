from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

T = TypeVar("T", bound="PeakDto")


@_attrs_define
class PeakDto:
    """One peak of Eq. 1.

    Attributes:
        center (list[float]): Centre `[x_i, y_i]` (m).
        height (float): Height `h_i` (m).
        spread (list[float]): Spread `[xs_i, ys_i]` (m).
    """

    center: list[float]
    height: float
    spread: list[float]

    def to_dict(self) -> dict[str, Any]:
        center = self.center

        height = self.height

        spread = self.spread

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "center": center,
                "height": height,
                "spread": spread,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        center = cast(list[float], d.pop("center"))

        height = d.pop("height")

        spread = cast(list[float], d.pop("spread"))

        peak_dto = cls(
            center=center,
            height=height,
            spread=spread,
        )

        return peak_dto
