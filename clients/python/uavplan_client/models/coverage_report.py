from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.camera_report import CameraReport
    from ..models.rate_report import RateReport


T = TypeVar("T", bound="CoverageReport")


@_attrs_define
class CoverageReport:
    """What the coverage part of a mission achieves, measured on the result.

    Attributes:
        angle_deg (float): Direction of the lines (°, counter-clockwise from east).
        covered_fraction (float): Fraction of that area under the spray lines widened by `swath_width_m / 2`.
        field_area_m2 (float): Area of the field minus exclusions (m²).
        max_agl_m (float): Largest height above the exact ground along the spray legs (m), as verified.
        min_agl_m (float): Smallest height above the exact ground along the spray legs (m), as verified.
        overlap_fraction (float): Fraction of it under two swaths or more.
        spray_length_m (float): Horizontal length of the spray legs (m).
        turns (int): Changes of line.
        unsprayed_m2 (float): Area of it under no spray band (m²): `field_area_m2 · (1 − covered_fraction)`; beside the
            exclusions and zones (no band overlaps them), under a headland, in a corner no line reaches.
        camera (CameraReport | None | Unset):
        liquid_l (float | None | Unset): A spraying job's litres sprayed (L): rate × line spacing × horizontal spray
            length; absent
            otherwise.
        note (None | str | Unset): Why the mission could not be planned or falls short (`covered_fraction < 0.99`), if
            so.
        operation_time_s (float | None | Unset): A spraying job's operation time (s): the sorties' flight time plus
            `service_time_s` per
            refill and battery swap between two sorties; absent otherwise.
        rates (list[RateReport] | None | Unset): A prescription job's (`mission.coverage.prescription`) numbers per
            feature, in feature
            order; absent otherwise (also with a constant `rate_l_ha`).
    """

    angle_deg: float
    covered_fraction: float
    field_area_m2: float
    max_agl_m: float
    min_agl_m: float
    overlap_fraction: float
    spray_length_m: float
    turns: int
    unsprayed_m2: float
    camera: CameraReport | None | Unset = UNSET
    liquid_l: float | None | Unset = UNSET
    note: None | str | Unset = UNSET
    operation_time_s: float | None | Unset = UNSET
    rates: list[RateReport] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.camera_report import CameraReport

        angle_deg = self.angle_deg

        covered_fraction = self.covered_fraction

        field_area_m2 = self.field_area_m2

        max_agl_m = self.max_agl_m

        min_agl_m = self.min_agl_m

        overlap_fraction = self.overlap_fraction

        spray_length_m = self.spray_length_m

        turns = self.turns

        unsprayed_m2 = self.unsprayed_m2

        camera: dict[str, Any] | None | Unset
        if isinstance(self.camera, Unset):
            camera = UNSET
        elif isinstance(self.camera, CameraReport):
            camera = self.camera.to_dict()
        else:
            camera = self.camera

        liquid_l: float | None | Unset
        if isinstance(self.liquid_l, Unset):
            liquid_l = UNSET
        else:
            liquid_l = self.liquid_l

        note: None | str | Unset
        if isinstance(self.note, Unset):
            note = UNSET
        else:
            note = self.note

        operation_time_s: float | None | Unset
        if isinstance(self.operation_time_s, Unset):
            operation_time_s = UNSET
        else:
            operation_time_s = self.operation_time_s

        rates: list[dict[str, Any]] | None | Unset
        if isinstance(self.rates, Unset):
            rates = UNSET
        elif isinstance(self.rates, list):
            rates = []
            for rates_type_0_item_data in self.rates:
                rates_type_0_item = rates_type_0_item_data.to_dict()
                rates.append(rates_type_0_item)

        else:
            rates = self.rates

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "angle_deg": angle_deg,
                "covered_fraction": covered_fraction,
                "field_area_m2": field_area_m2,
                "max_agl_m": max_agl_m,
                "min_agl_m": min_agl_m,
                "overlap_fraction": overlap_fraction,
                "spray_length_m": spray_length_m,
                "turns": turns,
                "unsprayed_m2": unsprayed_m2,
            }
        )
        if camera is not UNSET:
            field_dict["camera"] = camera
        if liquid_l is not UNSET:
            field_dict["liquid_l"] = liquid_l
        if note is not UNSET:
            field_dict["note"] = note
        if operation_time_s is not UNSET:
            field_dict["operation_time_s"] = operation_time_s
        if rates is not UNSET:
            field_dict["rates"] = rates

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.camera_report import CameraReport
        from ..models.rate_report import RateReport

        d = dict(src_dict)
        angle_deg = d.pop("angle_deg")

        covered_fraction = d.pop("covered_fraction")

        field_area_m2 = d.pop("field_area_m2")

        max_agl_m = d.pop("max_agl_m")

        min_agl_m = d.pop("min_agl_m")

        overlap_fraction = d.pop("overlap_fraction")

        spray_length_m = d.pop("spray_length_m")

        turns = d.pop("turns")

        unsprayed_m2 = d.pop("unsprayed_m2")

        def _parse_camera(data: object) -> CameraReport | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                camera_type_1 = CameraReport.from_dict(data)

                return camera_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CameraReport | None | Unset, data)

        camera = _parse_camera(d.pop("camera", UNSET))

        def _parse_liquid_l(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        liquid_l = _parse_liquid_l(d.pop("liquid_l", UNSET))

        def _parse_note(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        note = _parse_note(d.pop("note", UNSET))

        def _parse_operation_time_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        operation_time_s = _parse_operation_time_s(d.pop("operation_time_s", UNSET))

        def _parse_rates(data: object) -> list[RateReport] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                rates_type_0 = []
                _rates_type_0 = data
                for rates_type_0_item_data in _rates_type_0:
                    rates_type_0_item = RateReport.from_dict(rates_type_0_item_data)

                    rates_type_0.append(rates_type_0_item)

                return rates_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[RateReport] | None | Unset, data)

        rates = _parse_rates(d.pop("rates", UNSET))

        coverage_report = cls(
            angle_deg=angle_deg,
            covered_fraction=covered_fraction,
            field_area_m2=field_area_m2,
            max_agl_m=max_agl_m,
            min_agl_m=min_agl_m,
            overlap_fraction=overlap_fraction,
            spray_length_m=spray_length_m,
            turns=turns,
            unsprayed_m2=unsprayed_m2,
            camera=camera,
            liquid_l=liquid_l,
            note=note,
            operation_time_s=operation_time_s,
            rates=rates,
        )

        coverage_report.additional_properties = d
        return coverage_report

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
