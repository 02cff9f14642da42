from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.orientation import Orientation
from ..types import UNSET, Unset

T = TypeVar("T", bound="Camera")


@_attrs_define
class Camera:
    """`mission.coverage.camera` as sent.

    Attributes:
        focal_length_mm (float): Focal length (mm), in (0, 1000].
        image_height_px (int): Image height (px), 1–100 000.
        image_width_px (int): Image width (px), 1–100 000.
        sensor_height_mm (float): Sensor height (mm), in (0, 100].
        sensor_width_mm (float): Sensor width (mm), in (0, 100].
        front_overlap (float | None | Unset): Overlap of consecutive images along a line, in [0, 0.95]; default 0.7
            (QGroundControl's).
        gsd_cm (float | None | Unset): Target ground sample distance (cm/px), in [0.01, 1000]; or give `coverage.agl_m`
            instead.
        orientation (None | Orientation | Unset):
        side_overlap (float | None | Unset): Overlap of neighbouring lines, in [0, 0.95]; default 0.7
            (QGroundControl's).
        turnaround_m (float | None | Unset): How far each imaging line is flown on, straight, beyond the field's edge at
            both ends (m),
            in [0, 500]; default 0. QGroundControl's "turnaround distance": the first and last images of
            a line are taken on a straight course, and the turns happen outside the field (clipped to
            the terrain, shortened where they would enter a no-fly zone).
    """

    focal_length_mm: float
    image_height_px: int
    image_width_px: int
    sensor_height_mm: float
    sensor_width_mm: float
    front_overlap: float | None | Unset = UNSET
    gsd_cm: float | None | Unset = UNSET
    orientation: None | Orientation | Unset = UNSET
    side_overlap: float | None | Unset = UNSET
    turnaround_m: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        focal_length_mm = self.focal_length_mm

        image_height_px = self.image_height_px

        image_width_px = self.image_width_px

        sensor_height_mm = self.sensor_height_mm

        sensor_width_mm = self.sensor_width_mm

        front_overlap: float | None | Unset
        if isinstance(self.front_overlap, Unset):
            front_overlap = UNSET
        else:
            front_overlap = self.front_overlap

        gsd_cm: float | None | Unset
        if isinstance(self.gsd_cm, Unset):
            gsd_cm = UNSET
        else:
            gsd_cm = self.gsd_cm

        orientation: None | str | Unset
        if isinstance(self.orientation, Unset):
            orientation = UNSET
        elif isinstance(self.orientation, Orientation):
            orientation = self.orientation.value
        else:
            orientation = self.orientation

        side_overlap: float | None | Unset
        if isinstance(self.side_overlap, Unset):
            side_overlap = UNSET
        else:
            side_overlap = self.side_overlap

        turnaround_m: float | None | Unset
        if isinstance(self.turnaround_m, Unset):
            turnaround_m = UNSET
        else:
            turnaround_m = self.turnaround_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "focal_length_mm": focal_length_mm,
                "image_height_px": image_height_px,
                "image_width_px": image_width_px,
                "sensor_height_mm": sensor_height_mm,
                "sensor_width_mm": sensor_width_mm,
            }
        )
        if front_overlap is not UNSET:
            field_dict["front_overlap"] = front_overlap
        if gsd_cm is not UNSET:
            field_dict["gsd_cm"] = gsd_cm
        if orientation is not UNSET:
            field_dict["orientation"] = orientation
        if side_overlap is not UNSET:
            field_dict["side_overlap"] = side_overlap
        if turnaround_m is not UNSET:
            field_dict["turnaround_m"] = turnaround_m

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        focal_length_mm = d.pop("focal_length_mm")

        image_height_px = d.pop("image_height_px")

        image_width_px = d.pop("image_width_px")

        sensor_height_mm = d.pop("sensor_height_mm")

        sensor_width_mm = d.pop("sensor_width_mm")

        def _parse_front_overlap(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        front_overlap = _parse_front_overlap(d.pop("front_overlap", UNSET))

        def _parse_gsd_cm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        gsd_cm = _parse_gsd_cm(d.pop("gsd_cm", UNSET))

        def _parse_orientation(data: object) -> None | Orientation | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                orientation_type_1 = Orientation(data)

                return orientation_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Orientation | Unset, data)

        orientation = _parse_orientation(d.pop("orientation", UNSET))

        def _parse_side_overlap(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        side_overlap = _parse_side_overlap(d.pop("side_overlap", UNSET))

        def _parse_turnaround_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        turnaround_m = _parse_turnaround_m(d.pop("turnaround_m", UNSET))

        camera = cls(
            focal_length_mm=focal_length_mm,
            image_height_px=image_height_px,
            image_width_px=image_width_px,
            sensor_height_mm=sensor_height_mm,
            sensor_width_mm=sensor_width_mm,
            front_overlap=front_overlap,
            gsd_cm=gsd_cm,
            orientation=orientation,
            side_overlap=side_overlap,
            turnaround_m=turnaround_m,
        )

        return camera
