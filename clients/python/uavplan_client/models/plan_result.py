from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.cost_terms import CostTerms
    from ..models.coverage_report import CoverageReport
    from ..models.energy import Energy
    from ..models.plan_result_frame_type_0 import PlanResultFrameType0
    from ..models.plan_result_params import PlanResultParams
    from ..models.segment import Segment
    from ..models.sortie_report import SortieReport
    from ..models.stage_point import StagePoint
    from ..models.stage_report import StageReport
    from ..models.verification import Verification


T = TypeVar("T", bound="PlanResult")


@_attrs_define
class PlanResult:
    """The planned path and everything measured about it.

    Attributes:
        algorithm (str): Algorithm name.
        chosen (str): Which candidate was returned: `polish`, `optimize`, `route_seed` or `route_alt` (per leg, comma-
            separated,
            for a mission with via points).
        control_point_count (int): Intermediate control points of the returned path (more than requested when the polish
            in
            a refined representation, the same curve with more control points, won). For a mission
            with via points: the sum over its legs, whose polygons `control_points` lists in order
            (each with its own two end points, so it holds this count + 2 × legs points).
        control_points (list[list[float]]): The B-spline control polygon (start, intermediates, goal).
        convergence (list[float]): Best cost after initialisation and after each iteration.
        cost (CostTerms): Every term of one evaluation.
        elapsed_ms (float): Wall time of the whole pipeline (ms).
        energy (Energy): The energy estimate of one path.
        evaluations (int): Cost evaluations of all stages.
        feasible (bool): True only when the verifier proved the polyline clear everywhere.
        iterations (int): Iterations completed.
        length_m (float): Length of the waypoint polyline (m).
        min_clearance_m (float): Smallest height above the exact terrain along the polyline (m).
        params (PlanResultParams): Algorithm parameters used.
        population (int): Population size.
        samples (int): Curve samples per evaluation.
        seed (int): Seed used.
        stages (list[StageReport]): Per-stage report.
        stop_reason (str): Why the optimizer stopped: `max_iters`, `max_evals`, `timeout` or `cancelled`.
        straight_line_m (float): Straight-line start–goal distance, a lower bound (m).
        verification (Verification): The verdict on a polyline.
        waypoints (list[list[float]]): The polyline to fly, `[[x, y, z], …]`, verified against the exact terrain.
        coverage (CoverageReport | None | Unset):
        frame (None | PlanResultFrameType0 | Unset): Over a stored terrain: how local x/y/z relate to the DEM (its CRS,
            the plane x/y live in and
            that plane's coordinates of local (0, 0); z is the DEM's height datum).
        infeasible_reason (None | str | Unset): Why the path is not feasible (absent when it is): the first violation
            the verifier found, or
            that the no-fly zones provably wall the goal off (then no search is run).
        segments (list[Segment] | None | Unset): Coverage missions: what each waypoint range is (`transit`, `approach`,
            `spray`, `turn`).
        sorties (None | SortieReport | Unset):
        stage_convergence (list[StagePoint] | Unset): The convergence record's continuation after the optimizer: the
            route seed and polish as
            costed and verified, then the chosen candidate, whose cost is `cost.total`. With via points
            or coverage the route seed and polish points are the legs' (transit legs') summed, like
            `convergence`, and only when every leg has them.
        via_turn_deg (list[float] | Unset): With `mission.via`: the turn of the polyline at each via point (degrees; at
            most
            `MAX_VIA_TURN_DEG` = 45 when feasible).
        waypoints_wgs84 (list[list[float]] | None | Unset): Over a geo-referenced stored terrain: `waypoints` as `[lon,
            lat, alt_m]` (WGS 84 degrees,
            GeoJSON order; `alt_m` = z, the DEM's vertical datum).
    """

    algorithm: str
    chosen: str
    control_point_count: int
    control_points: list[list[float]]
    convergence: list[float]
    cost: CostTerms
    elapsed_ms: float
    energy: Energy
    evaluations: int
    feasible: bool
    iterations: int
    length_m: float
    min_clearance_m: float
    params: PlanResultParams
    population: int
    samples: int
    seed: int
    stages: list[StageReport]
    stop_reason: str
    straight_line_m: float
    verification: Verification
    waypoints: list[list[float]]
    coverage: CoverageReport | None | Unset = UNSET
    frame: None | PlanResultFrameType0 | Unset = UNSET
    infeasible_reason: None | str | Unset = UNSET
    segments: list[Segment] | None | Unset = UNSET
    sorties: None | SortieReport | Unset = UNSET
    stage_convergence: list[StagePoint] | Unset = UNSET
    via_turn_deg: list[float] | Unset = UNSET
    waypoints_wgs84: list[list[float]] | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.coverage_report import CoverageReport
        from ..models.plan_result_frame_type_0 import PlanResultFrameType0
        from ..models.sortie_report import SortieReport

        algorithm = self.algorithm

        chosen = self.chosen

        control_point_count = self.control_point_count

        control_points = []
        for control_points_item_data in self.control_points:
            control_points_item = control_points_item_data

            control_points.append(control_points_item)

        convergence = self.convergence

        cost = self.cost.to_dict()

        elapsed_ms = self.elapsed_ms

        energy = self.energy.to_dict()

        evaluations = self.evaluations

        feasible = self.feasible

        iterations = self.iterations

        length_m = self.length_m

        min_clearance_m = self.min_clearance_m

        params = self.params.to_dict()

        population = self.population

        samples = self.samples

        seed = self.seed

        stages = []
        for stages_item_data in self.stages:
            stages_item = stages_item_data.to_dict()
            stages.append(stages_item)

        stop_reason = self.stop_reason

        straight_line_m = self.straight_line_m

        verification = self.verification.to_dict()

        waypoints = []
        for waypoints_item_data in self.waypoints:
            waypoints_item = waypoints_item_data

            waypoints.append(waypoints_item)

        coverage: dict[str, Any] | None | Unset
        if isinstance(self.coverage, Unset):
            coverage = UNSET
        elif isinstance(self.coverage, CoverageReport):
            coverage = self.coverage.to_dict()
        else:
            coverage = self.coverage

        frame: dict[str, Any] | None | Unset
        if isinstance(self.frame, Unset):
            frame = UNSET
        elif isinstance(self.frame, PlanResultFrameType0):
            frame = self.frame.to_dict()
        else:
            frame = self.frame

        infeasible_reason: None | str | Unset
        if isinstance(self.infeasible_reason, Unset):
            infeasible_reason = UNSET
        else:
            infeasible_reason = self.infeasible_reason

        segments: list[dict[str, Any]] | None | Unset
        if isinstance(self.segments, Unset):
            segments = UNSET
        elif isinstance(self.segments, list):
            segments = []
            for segments_type_0_item_data in self.segments:
                segments_type_0_item = segments_type_0_item_data.to_dict()
                segments.append(segments_type_0_item)

        else:
            segments = self.segments

        sorties: dict[str, Any] | None | Unset
        if isinstance(self.sorties, Unset):
            sorties = UNSET
        elif isinstance(self.sorties, SortieReport):
            sorties = self.sorties.to_dict()
        else:
            sorties = self.sorties

        stage_convergence: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.stage_convergence, Unset):
            stage_convergence = []
            for stage_convergence_item_data in self.stage_convergence:
                stage_convergence_item = stage_convergence_item_data.to_dict()
                stage_convergence.append(stage_convergence_item)

        via_turn_deg: list[float] | Unset = UNSET
        if not isinstance(self.via_turn_deg, Unset):
            via_turn_deg = self.via_turn_deg

        waypoints_wgs84: list[list[float]] | None | Unset
        if isinstance(self.waypoints_wgs84, Unset):
            waypoints_wgs84 = UNSET
        elif isinstance(self.waypoints_wgs84, list):
            waypoints_wgs84 = []
            for waypoints_wgs84_type_0_item_data in self.waypoints_wgs84:
                waypoints_wgs84_type_0_item = waypoints_wgs84_type_0_item_data

                waypoints_wgs84.append(waypoints_wgs84_type_0_item)

        else:
            waypoints_wgs84 = self.waypoints_wgs84

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "algorithm": algorithm,
                "chosen": chosen,
                "control_point_count": control_point_count,
                "control_points": control_points,
                "convergence": convergence,
                "cost": cost,
                "elapsed_ms": elapsed_ms,
                "energy": energy,
                "evaluations": evaluations,
                "feasible": feasible,
                "iterations": iterations,
                "length_m": length_m,
                "min_clearance_m": min_clearance_m,
                "params": params,
                "population": population,
                "samples": samples,
                "seed": seed,
                "stages": stages,
                "stop_reason": stop_reason,
                "straight_line_m": straight_line_m,
                "verification": verification,
                "waypoints": waypoints,
            }
        )
        if coverage is not UNSET:
            field_dict["coverage"] = coverage
        if frame is not UNSET:
            field_dict["frame"] = frame
        if infeasible_reason is not UNSET:
            field_dict["infeasible_reason"] = infeasible_reason
        if segments is not UNSET:
            field_dict["segments"] = segments
        if sorties is not UNSET:
            field_dict["sorties"] = sorties
        if stage_convergence is not UNSET:
            field_dict["stage_convergence"] = stage_convergence
        if via_turn_deg is not UNSET:
            field_dict["via_turn_deg"] = via_turn_deg
        if waypoints_wgs84 is not UNSET:
            field_dict["waypoints_wgs84"] = waypoints_wgs84

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.cost_terms import CostTerms
        from ..models.coverage_report import CoverageReport
        from ..models.energy import Energy
        from ..models.plan_result_frame_type_0 import PlanResultFrameType0
        from ..models.plan_result_params import PlanResultParams
        from ..models.segment import Segment
        from ..models.sortie_report import SortieReport
        from ..models.stage_point import StagePoint
        from ..models.stage_report import StageReport
        from ..models.verification import Verification

        d = dict(src_dict)
        algorithm = d.pop("algorithm")

        chosen = d.pop("chosen")

        control_point_count = d.pop("control_point_count")

        control_points = []
        _control_points = d.pop("control_points")
        for control_points_item_data in _control_points:
            control_points_item = cast(list[float], control_points_item_data)

            control_points.append(control_points_item)

        convergence = cast(list[float], d.pop("convergence"))

        cost = CostTerms.from_dict(d.pop("cost"))

        elapsed_ms = d.pop("elapsed_ms")

        energy = Energy.from_dict(d.pop("energy"))

        evaluations = d.pop("evaluations")

        feasible = d.pop("feasible")

        iterations = d.pop("iterations")

        length_m = d.pop("length_m")

        min_clearance_m = d.pop("min_clearance_m")

        params = PlanResultParams.from_dict(d.pop("params"))

        population = d.pop("population")

        samples = d.pop("samples")

        seed = d.pop("seed")

        stages = []
        _stages = d.pop("stages")
        for stages_item_data in _stages:
            stages_item = StageReport.from_dict(stages_item_data)

            stages.append(stages_item)

        stop_reason = d.pop("stop_reason")

        straight_line_m = d.pop("straight_line_m")

        verification = Verification.from_dict(d.pop("verification"))

        waypoints = []
        _waypoints = d.pop("waypoints")
        for waypoints_item_data in _waypoints:
            waypoints_item = cast(list[float], waypoints_item_data)

            waypoints.append(waypoints_item)

        def _parse_coverage(data: object) -> CoverageReport | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                coverage_type_1 = CoverageReport.from_dict(data)

                return coverage_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CoverageReport | None | Unset, data)

        coverage = _parse_coverage(d.pop("coverage", UNSET))

        def _parse_frame(data: object) -> None | PlanResultFrameType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                frame_type_0 = PlanResultFrameType0.from_dict(data)

                return frame_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlanResultFrameType0 | Unset, data)

        frame = _parse_frame(d.pop("frame", UNSET))

        def _parse_infeasible_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        infeasible_reason = _parse_infeasible_reason(d.pop("infeasible_reason", UNSET))

        def _parse_segments(data: object) -> list[Segment] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                segments_type_0 = []
                _segments_type_0 = data
                for segments_type_0_item_data in _segments_type_0:
                    segments_type_0_item = Segment.from_dict(segments_type_0_item_data)

                    segments_type_0.append(segments_type_0_item)

                return segments_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[Segment] | None | Unset, data)

        segments = _parse_segments(d.pop("segments", UNSET))

        def _parse_sorties(data: object) -> None | SortieReport | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                sorties_type_1 = SortieReport.from_dict(data)

                return sorties_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SortieReport | Unset, data)

        sorties = _parse_sorties(d.pop("sorties", UNSET))

        _stage_convergence = d.pop("stage_convergence", UNSET)
        stage_convergence: list[StagePoint] | Unset = UNSET
        if _stage_convergence is not UNSET:
            stage_convergence = []
            for stage_convergence_item_data in _stage_convergence:
                stage_convergence_item = StagePoint.from_dict(stage_convergence_item_data)

                stage_convergence.append(stage_convergence_item)

        via_turn_deg = cast(list[float], d.pop("via_turn_deg", UNSET))

        def _parse_waypoints_wgs84(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                waypoints_wgs84_type_0 = []
                _waypoints_wgs84_type_0 = data
                for waypoints_wgs84_type_0_item_data in _waypoints_wgs84_type_0:
                    waypoints_wgs84_type_0_item = cast(list[float], waypoints_wgs84_type_0_item_data)

                    waypoints_wgs84_type_0.append(waypoints_wgs84_type_0_item)

                return waypoints_wgs84_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        waypoints_wgs84 = _parse_waypoints_wgs84(d.pop("waypoints_wgs84", UNSET))

        plan_result = cls(
            algorithm=algorithm,
            chosen=chosen,
            control_point_count=control_point_count,
            control_points=control_points,
            convergence=convergence,
            cost=cost,
            elapsed_ms=elapsed_ms,
            energy=energy,
            evaluations=evaluations,
            feasible=feasible,
            iterations=iterations,
            length_m=length_m,
            min_clearance_m=min_clearance_m,
            params=params,
            population=population,
            samples=samples,
            seed=seed,
            stages=stages,
            stop_reason=stop_reason,
            straight_line_m=straight_line_m,
            verification=verification,
            waypoints=waypoints,
            coverage=coverage,
            frame=frame,
            infeasible_reason=infeasible_reason,
            segments=segments,
            sorties=sorties,
            stage_convergence=stage_convergence,
            via_turn_deg=via_turn_deg,
            waypoints_wgs84=waypoints_wgs84,
        )

        plan_result.additional_properties = d
        return plan_result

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
