from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.lon_lat import LonLat


T = TypeVar("T", bound="CorridorDto")


@_attrs_define
class CorridorDto:
    """`mission.coverage.corridor` as sent.

    Attributes:
        line (list[list[float]] | list[LonLat]): A polyline: `[[x, y], …]` in the local frame or `[{"lon", "lat"}, …]`
            (WGS 84; needs a
            geo-referenced terrain or `mission.origin`).
        width_m (float): The strip's whole width (m), centred on the line, in [0.1, 5000].
    """

    line: list[list[float]] | list[LonLat]
    width_m: float

    def to_dict(self) -> dict[str, Any]:
        line: list[dict[str, Any]] | list[list[float]]
        if isinstance(self.line, list):
            line = []
            for componentsschemas_line_dto_type_0_item_data in self.line:
                componentsschemas_line_dto_type_0_item = componentsschemas_line_dto_type_0_item_data

                line.append(componentsschemas_line_dto_type_0_item)

        else:
            line = []
            for componentsschemas_line_dto_type_1_item_data in self.line:
                componentsschemas_line_dto_type_1_item = componentsschemas_line_dto_type_1_item_data.to_dict()
                line.append(componentsschemas_line_dto_type_1_item)

        width_m = self.width_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "line": line,
                "width_m": width_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.lon_lat import LonLat

        d = dict(src_dict)

        def _parse_line(data: object) -> list[list[float]] | list[LonLat]:
            try:
                if not isinstance(data, list):
                    raise TypeError()
                componentsschemas_line_dto_type_0 = []
                _componentsschemas_line_dto_type_0 = data
                for componentsschemas_line_dto_type_0_item_data in _componentsschemas_line_dto_type_0:
                    componentsschemas_line_dto_type_0_item = cast(
                        list[float], componentsschemas_line_dto_type_0_item_data
                    )

                    componentsschemas_line_dto_type_0.append(componentsschemas_line_dto_type_0_item)

                return componentsschemas_line_dto_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, list):
                raise TypeError()
            componentsschemas_line_dto_type_1 = []
            _componentsschemas_line_dto_type_1 = data
            for componentsschemas_line_dto_type_1_item_data in _componentsschemas_line_dto_type_1:
                componentsschemas_line_dto_type_1_item = LonLat.from_dict(componentsschemas_line_dto_type_1_item_data)

                componentsschemas_line_dto_type_1.append(componentsschemas_line_dto_type_1_item)

            return componentsschemas_line_dto_type_1

        line = _parse_line(d.pop("line"))

        width_m = d.pop("width_m")

        corridor_dto = cls(
            line=line,
            width_m=width_m,
        )

        return corridor_dto
