from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Limits")


@_attrs_define
class Limits:
    """Size limits checked before any work is queued. The service reads them from its configuration.

    Attributes:
        max_control_points (int | Unset): Most intermediate control points. Default: 30.
        max_duration_s (float | Unset): Longest optimizer wall-clock budget (s). The service caps it at its
            `job_timeout_s`. Default: 600.0.
        max_grid_cells (int | Unset): Most grid nodes (rows × cols). Default: 4000000.
        max_iterations (int | Unset): Most iterations. Default: 20000.
        max_peaks (int | Unset): Most peaks. Default: 1000.
        max_population (int | Unset): Largest population. Default: 1000.
        max_result_waypoints (int | Unset): Most waypoints in a whole result (every leg, transit and sortie). A request
            whose straight
            legs alone need more is refused; a job whose result has more fails before it is stored. Default: 100000.
        max_via_points (int | Unset): Most via points (`mission.via`) in a request. Default: 100.
        max_waypoints (int | Unset): Most waypoints one optimized leg is sampled into. Default: 20000.
        max_work (int | Unset): Largest `population × iterations × dimension`. Default: 200000000.
    """

    max_control_points: int | Unset = 30
    max_duration_s: float | Unset = 600.0
    max_grid_cells: int | Unset = 4000000
    max_iterations: int | Unset = 20000
    max_peaks: int | Unset = 1000
    max_population: int | Unset = 1000
    max_result_waypoints: int | Unset = 100000
    max_via_points: int | Unset = 100
    max_waypoints: int | Unset = 20000
    max_work: int | Unset = 200000000

    def to_dict(self) -> dict[str, Any]:
        max_control_points = self.max_control_points

        max_duration_s = self.max_duration_s

        max_grid_cells = self.max_grid_cells

        max_iterations = self.max_iterations

        max_peaks = self.max_peaks

        max_population = self.max_population

        max_result_waypoints = self.max_result_waypoints

        max_via_points = self.max_via_points

        max_waypoints = self.max_waypoints

        max_work = self.max_work

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if max_control_points is not UNSET:
            field_dict["max_control_points"] = max_control_points
        if max_duration_s is not UNSET:
            field_dict["max_duration_s"] = max_duration_s
        if max_grid_cells is not UNSET:
            field_dict["max_grid_cells"] = max_grid_cells
        if max_iterations is not UNSET:
            field_dict["max_iterations"] = max_iterations
        if max_peaks is not UNSET:
            field_dict["max_peaks"] = max_peaks
        if max_population is not UNSET:
            field_dict["max_population"] = max_population
        if max_result_waypoints is not UNSET:
            field_dict["max_result_waypoints"] = max_result_waypoints
        if max_via_points is not UNSET:
            field_dict["max_via_points"] = max_via_points
        if max_waypoints is not UNSET:
            field_dict["max_waypoints"] = max_waypoints
        if max_work is not UNSET:
            field_dict["max_work"] = max_work

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        max_control_points = d.pop("max_control_points", UNSET)

        max_duration_s = d.pop("max_duration_s", UNSET)

        max_grid_cells = d.pop("max_grid_cells", UNSET)

        max_iterations = d.pop("max_iterations", UNSET)

        max_peaks = d.pop("max_peaks", UNSET)

        max_population = d.pop("max_population", UNSET)

        max_result_waypoints = d.pop("max_result_waypoints", UNSET)

        max_via_points = d.pop("max_via_points", UNSET)

        max_waypoints = d.pop("max_waypoints", UNSET)

        max_work = d.pop("max_work", UNSET)

        limits = cls(
            max_control_points=max_control_points,
            max_duration_s=max_duration_s,
            max_grid_cells=max_grid_cells,
            max_iterations=max_iterations,
            max_peaks=max_peaks,
            max_population=max_population,
            max_result_waypoints=max_result_waypoints,
            max_via_points=max_via_points,
            max_waypoints=max_waypoints,
            max_work=max_work,
        )

        return limits
