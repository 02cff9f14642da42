from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.progress_stage import ProgressStage
from ..types import UNSET, Unset

T = TypeVar("T", bound="Progress")


@_attrs_define
class Progress:
    """Progress of a running job: the optimizer's iterations, then each later stage.

    Attributes:
        elapsed_ms (float): Optimizer time so far (ms).
        evaluations (int): Cost evaluations so far.
        iteration (int): Iterations completed (counted on across the legs of a via or coverage plan).
        of (int): Iteration budget (a via plan: every leg's; coverage: the legs so far and the current one's).
        best_cost (float | None | Unset): Best cost so far while `stage` is `optimize` (never increases there); then the
            cost of the
            stage's path; with `stage: "chosen"` (the last progress of every plan) the result's
            `cost.total`.
        feasible (bool | None | Unset): After the optimizer: whether the stage's path verified feasible.
        length_m (float | None | Unset): After the optimizer: the verified length of the stage's path (m).
        mean_cost (float | None | Unset): Mean cost of the current population.
        stage (None | ProgressStage | Unset):
    """

    elapsed_ms: float
    evaluations: int
    iteration: int
    of: int
    best_cost: float | None | Unset = UNSET
    feasible: bool | None | Unset = UNSET
    length_m: float | None | Unset = UNSET
    mean_cost: float | None | Unset = UNSET
    stage: None | ProgressStage | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        elapsed_ms = self.elapsed_ms

        evaluations = self.evaluations

        iteration = self.iteration

        of = self.of

        best_cost: float | None | Unset
        if isinstance(self.best_cost, Unset):
            best_cost = UNSET
        else:
            best_cost = self.best_cost

        feasible: bool | None | Unset
        if isinstance(self.feasible, Unset):
            feasible = UNSET
        else:
            feasible = self.feasible

        length_m: float | None | Unset
        if isinstance(self.length_m, Unset):
            length_m = UNSET
        else:
            length_m = self.length_m

        mean_cost: float | None | Unset
        if isinstance(self.mean_cost, Unset):
            mean_cost = UNSET
        else:
            mean_cost = self.mean_cost

        stage: None | str | Unset
        if isinstance(self.stage, Unset):
            stage = UNSET
        elif isinstance(self.stage, ProgressStage):
            stage = self.stage.value
        else:
            stage = self.stage

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "elapsed_ms": elapsed_ms,
                "evaluations": evaluations,
                "iteration": iteration,
                "of": of,
            }
        )
        if best_cost is not UNSET:
            field_dict["best_cost"] = best_cost
        if feasible is not UNSET:
            field_dict["feasible"] = feasible
        if length_m is not UNSET:
            field_dict["length_m"] = length_m
        if mean_cost is not UNSET:
            field_dict["mean_cost"] = mean_cost
        if stage is not UNSET:
            field_dict["stage"] = stage

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        elapsed_ms = d.pop("elapsed_ms")

        evaluations = d.pop("evaluations")

        iteration = d.pop("iteration")

        of = d.pop("of")

        def _parse_best_cost(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        best_cost = _parse_best_cost(d.pop("best_cost", UNSET))

        def _parse_feasible(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        feasible = _parse_feasible(d.pop("feasible", UNSET))

        def _parse_length_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        length_m = _parse_length_m(d.pop("length_m", UNSET))

        def _parse_mean_cost(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mean_cost = _parse_mean_cost(d.pop("mean_cost", UNSET))

        def _parse_stage(data: object) -> None | ProgressStage | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                stage_type_1 = ProgressStage(data)

                return stage_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ProgressStage | Unset, data)

        stage = _parse_stage(d.pop("stage", UNSET))

        progress = cls(
            elapsed_ms=elapsed_ms,
            evaluations=evaluations,
            iteration=iteration,
            of=of,
            best_cost=best_cost,
            feasible=feasible,
            length_m=length_m,
            mean_cost=mean_cost,
            stage=stage,
        )

        progress.additional_properties = d
        return progress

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
