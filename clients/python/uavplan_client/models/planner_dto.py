from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.pipeline_dto import PipelineDto
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.planner_dto_params_type_0 import PlannerDtoParamsType0


T = TypeVar("T", bound="PlannerDto")


@_attrs_define
class PlannerDto:
    """Planner settings.

    Attributes:
        algorithm (None | str | Unset): Algorithm name (see `GET /v1/algorithms`); default `hmsdbo`.
        control_points (int | None | Unset): Intermediate control points n (default 5 with the default pipeline, 3 with
            `paper`).
        iterations (int | None | Unset): Iterations T (default 200).
        max_duration_s (float | None | Unset): Wall-clock budget of the optimizer (s); when it binds, results depend on
            machine speed.
        max_evaluations (int | None | Unset): Evaluation budget of the optimizer.
        params (None | PlannerDtoParamsType0 | Unset): Algorithm parameters by name (see `GET /v1/algorithms`).
        pipeline (None | PipelineDto | Unset):
        polish (bool | None | Unset): Switch the polish stage on or off (overrides the preset).
        population (int | None | Unset): Population size N (default 30).
        route_seed (bool | None | Unset): Switch the route-seeding stage on or off (overrides the preset).
        samples (int | None | Unset): Curve samples per cost evaluation (default: about four per narrowest terrain
            feature, 64–512).
        seed (int | None | Unset): RNG seed (default 1): the same request and seed give the same path, bit for bit.
        warm_start (list[list[float]] | None | Unset): A polyline from start to goal to start the search from (local
            `[x, y, z]`, 2 to
            `max_waypoints` points; e.g. the rest of a previous path): with route seeding on (the default
            pipeline) it joins the initial population and is a polish start. A replan fills it in with the rest of the old
            path from `from`. It is only a seed: the result is verified like any other.
        waypoint_spacing_m (float | None | Unset): Spacing of the returned waypoints along the curve (m, default 2).
    """

    algorithm: None | str | Unset = UNSET
    control_points: int | None | Unset = UNSET
    iterations: int | None | Unset = UNSET
    max_duration_s: float | None | Unset = UNSET
    max_evaluations: int | None | Unset = UNSET
    params: None | PlannerDtoParamsType0 | Unset = UNSET
    pipeline: None | PipelineDto | Unset = UNSET
    polish: bool | None | Unset = UNSET
    population: int | None | Unset = UNSET
    route_seed: bool | None | Unset = UNSET
    samples: int | None | Unset = UNSET
    seed: int | None | Unset = UNSET
    warm_start: list[list[float]] | None | Unset = UNSET
    waypoint_spacing_m: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.planner_dto_params_type_0 import PlannerDtoParamsType0

        algorithm: None | str | Unset
        if isinstance(self.algorithm, Unset):
            algorithm = UNSET
        else:
            algorithm = self.algorithm

        control_points: int | None | Unset
        if isinstance(self.control_points, Unset):
            control_points = UNSET
        else:
            control_points = self.control_points

        iterations: int | None | Unset
        if isinstance(self.iterations, Unset):
            iterations = UNSET
        else:
            iterations = self.iterations

        max_duration_s: float | None | Unset
        if isinstance(self.max_duration_s, Unset):
            max_duration_s = UNSET
        else:
            max_duration_s = self.max_duration_s

        max_evaluations: int | None | Unset
        if isinstance(self.max_evaluations, Unset):
            max_evaluations = UNSET
        else:
            max_evaluations = self.max_evaluations

        params: dict[str, Any] | None | Unset
        if isinstance(self.params, Unset):
            params = UNSET
        elif isinstance(self.params, PlannerDtoParamsType0):
            params = self.params.to_dict()
        else:
            params = self.params

        pipeline: None | str | Unset
        if isinstance(self.pipeline, Unset):
            pipeline = UNSET
        elif isinstance(self.pipeline, PipelineDto):
            pipeline = self.pipeline.value
        else:
            pipeline = self.pipeline

        polish: bool | None | Unset
        if isinstance(self.polish, Unset):
            polish = UNSET
        else:
            polish = self.polish

        population: int | None | Unset
        if isinstance(self.population, Unset):
            population = UNSET
        else:
            population = self.population

        route_seed: bool | None | Unset
        if isinstance(self.route_seed, Unset):
            route_seed = UNSET
        else:
            route_seed = self.route_seed

        samples: int | None | Unset
        if isinstance(self.samples, Unset):
            samples = UNSET
        else:
            samples = self.samples

        seed: int | None | Unset
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

        warm_start: list[list[float]] | None | Unset
        if isinstance(self.warm_start, Unset):
            warm_start = UNSET
        elif isinstance(self.warm_start, list):
            warm_start = []
            for warm_start_type_0_item_data in self.warm_start:
                warm_start_type_0_item = warm_start_type_0_item_data

                warm_start.append(warm_start_type_0_item)

        else:
            warm_start = self.warm_start

        waypoint_spacing_m: float | None | Unset
        if isinstance(self.waypoint_spacing_m, Unset):
            waypoint_spacing_m = UNSET
        else:
            waypoint_spacing_m = self.waypoint_spacing_m

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if algorithm is not UNSET:
            field_dict["algorithm"] = algorithm
        if control_points is not UNSET:
            field_dict["control_points"] = control_points
        if iterations is not UNSET:
            field_dict["iterations"] = iterations
        if max_duration_s is not UNSET:
            field_dict["max_duration_s"] = max_duration_s
        if max_evaluations is not UNSET:
            field_dict["max_evaluations"] = max_evaluations
        if params is not UNSET:
            field_dict["params"] = params
        if pipeline is not UNSET:
            field_dict["pipeline"] = pipeline
        if polish is not UNSET:
            field_dict["polish"] = polish
        if population is not UNSET:
            field_dict["population"] = population
        if route_seed is not UNSET:
            field_dict["route_seed"] = route_seed
        if samples is not UNSET:
            field_dict["samples"] = samples
        if seed is not UNSET:
            field_dict["seed"] = seed
        if warm_start is not UNSET:
            field_dict["warm_start"] = warm_start
        if waypoint_spacing_m is not UNSET:
            field_dict["waypoint_spacing_m"] = waypoint_spacing_m

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.planner_dto_params_type_0 import PlannerDtoParamsType0

        d = dict(src_dict)

        def _parse_algorithm(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        algorithm = _parse_algorithm(d.pop("algorithm", UNSET))

        def _parse_control_points(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        control_points = _parse_control_points(d.pop("control_points", UNSET))

        def _parse_iterations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        iterations = _parse_iterations(d.pop("iterations", UNSET))

        def _parse_max_duration_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_duration_s = _parse_max_duration_s(d.pop("max_duration_s", UNSET))

        def _parse_max_evaluations(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        max_evaluations = _parse_max_evaluations(d.pop("max_evaluations", UNSET))

        def _parse_params(data: object) -> None | PlannerDtoParamsType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                params_type_0 = PlannerDtoParamsType0.from_dict(data)

                return params_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlannerDtoParamsType0 | Unset, data)

        params = _parse_params(d.pop("params", UNSET))

        def _parse_pipeline(data: object) -> None | PipelineDto | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                pipeline_type_1 = PipelineDto(data)

                return pipeline_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PipelineDto | Unset, data)

        pipeline = _parse_pipeline(d.pop("pipeline", UNSET))

        def _parse_polish(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        polish = _parse_polish(d.pop("polish", UNSET))

        def _parse_population(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        population = _parse_population(d.pop("population", UNSET))

        def _parse_route_seed(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        route_seed = _parse_route_seed(d.pop("route_seed", UNSET))

        def _parse_samples(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        samples = _parse_samples(d.pop("samples", UNSET))

        def _parse_seed(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_warm_start(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                warm_start_type_0 = []
                _warm_start_type_0 = data
                for warm_start_type_0_item_data in _warm_start_type_0:
                    warm_start_type_0_item = cast(list[float], warm_start_type_0_item_data)

                    warm_start_type_0.append(warm_start_type_0_item)

                return warm_start_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        warm_start = _parse_warm_start(d.pop("warm_start", UNSET))

        def _parse_waypoint_spacing_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        waypoint_spacing_m = _parse_waypoint_spacing_m(d.pop("waypoint_spacing_m", UNSET))

        planner_dto = cls(
            algorithm=algorithm,
            control_points=control_points,
            iterations=iterations,
            max_duration_s=max_duration_s,
            max_evaluations=max_evaluations,
            params=params,
            pipeline=pipeline,
            polish=polish,
            population=population,
            route_seed=route_seed,
            samples=samples,
            seed=seed,
            warm_start=warm_start,
            waypoint_spacing_m=waypoint_spacing_m,
        )

        return planner_dto
