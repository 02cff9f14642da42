from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="CameraReport")


@_attrs_define
class CameraReport:
    """`coverage.camera` of a mapping survey.

    Attributes:
        footprint_m (list[float]): One image's ground footprint `[side, front]` at the planned height (m): across and
            along
            the line.
        gsd_cm (float): GSD at the planned height `agl_m` (cm/px).
        gsd_cm_max (float): GSD at the highest verified height along them (cm/px).
        gsd_cm_min (float): GSD at the lowest verified height along the imaging segments (cm/px).
        images (int): Images the trigger takes along the imaging runs (imaging segments that meet at their ends
            are one run: the files start the trigger once for it): on each, one where it starts and one
            per trigger distance of its horizontal length.
        line_spacing_m (float): Distance between neighbouring lines (m): side footprint × (1 − side overlap).
        trigger_distance_m (float): Distance between images along a line (m): front footprint × (1 − front overlap), the
            `MAV_CMD_DO_SET_CAM_TRIGG_DIST` of the mission files.
    """

    footprint_m: list[float]
    gsd_cm: float
    gsd_cm_max: float
    gsd_cm_min: float
    images: int
    line_spacing_m: float
    trigger_distance_m: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        footprint_m = self.footprint_m

        gsd_cm = self.gsd_cm

        gsd_cm_max = self.gsd_cm_max

        gsd_cm_min = self.gsd_cm_min

        images = self.images

        line_spacing_m = self.line_spacing_m

        trigger_distance_m = self.trigger_distance_m

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "footprint_m": footprint_m,
                "gsd_cm": gsd_cm,
                "gsd_cm_max": gsd_cm_max,
                "gsd_cm_min": gsd_cm_min,
                "images": images,
                "line_spacing_m": line_spacing_m,
                "trigger_distance_m": trigger_distance_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        footprint_m = cast(list[float], d.pop("footprint_m"))

        gsd_cm = d.pop("gsd_cm")

        gsd_cm_max = d.pop("gsd_cm_max")

        gsd_cm_min = d.pop("gsd_cm_min")

        images = d.pop("images")

        line_spacing_m = d.pop("line_spacing_m")

        trigger_distance_m = d.pop("trigger_distance_m")

        camera_report = cls(
            footprint_m=footprint_m,
            gsd_cm=gsd_cm,
            gsd_cm_max=gsd_cm_max,
            gsd_cm_min=gsd_cm_min,
            images=images,
            line_spacing_m=line_spacing_m,
            trigger_distance_m=trigger_distance_m,
        )

        camera_report.additional_properties = d
        return camera_report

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
