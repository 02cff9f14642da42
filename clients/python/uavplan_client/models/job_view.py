from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.job_status import JobStatus
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.job_links import JobLinks
    from ..models.plan_result import PlanResult
    from ..models.progress import Progress


T = TypeVar("T", bound="JobView")


@_attrs_define
class JobView:
    """The job record as the API shows it.

    Attributes:
        algorithm (str): Algorithm.
        attempts (int): Times the job was started (more than 1 after a service restart re-ran it from the start).
        done (bool): True once terminal.
        id (str): Job id.
        links (JobLinks): Links of a job resource.
        progress (Progress): Progress of a running job: the optimizer's iterations, then each later stage.
        seed (int): Seed.
        status (JobStatus): Lifecycle of a job.
        submitted_at_ms (float): Submission time (ms since the Unix epoch).
        error (None | str | Unset): Why it failed.
        queued_ms (float | None | Unset): Time spent queued (ms).
        run_ms (float | None | Unset): Time spent running (ms).
        result (None | PlanResult | Unset):
    """

    algorithm: str
    attempts: int
    done: bool
    id: str
    links: JobLinks
    progress: Progress
    seed: int
    status: JobStatus
    submitted_at_ms: float
    error: None | str | Unset = UNSET
    queued_ms: float | None | Unset = UNSET
    run_ms: float | None | Unset = UNSET
    result: None | PlanResult | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.plan_result import PlanResult

        algorithm = self.algorithm

        attempts = self.attempts

        done = self.done

        id = self.id

        links = self.links.to_dict()

        progress = self.progress.to_dict()

        seed = self.seed

        status = self.status.value

        submitted_at_ms = self.submitted_at_ms

        error: None | str | Unset
        if isinstance(self.error, Unset):
            error = UNSET
        else:
            error = self.error

        queued_ms: float | None | Unset
        if isinstance(self.queued_ms, Unset):
            queued_ms = UNSET
        else:
            queued_ms = self.queued_ms

        run_ms: float | None | Unset
        if isinstance(self.run_ms, Unset):
            run_ms = UNSET
        else:
            run_ms = self.run_ms

        result: dict[str, Any] | None | Unset
        if isinstance(self.result, Unset):
            result = UNSET
        elif isinstance(self.result, PlanResult):
            result = self.result.to_dict()
        else:
            result = self.result

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "algorithm": algorithm,
                "attempts": attempts,
                "done": done,
                "id": id,
                "links": links,
                "progress": progress,
                "seed": seed,
                "status": status,
                "submitted_at_ms": submitted_at_ms,
            }
        )
        if error is not UNSET:
            field_dict["error"] = error
        if queued_ms is not UNSET:
            field_dict["queued_ms"] = queued_ms
        if run_ms is not UNSET:
            field_dict["run_ms"] = run_ms
        if result is not UNSET:
            field_dict["result"] = result

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.job_links import JobLinks
        from ..models.plan_result import PlanResult
        from ..models.progress import Progress

        d = dict(src_dict)
        algorithm = d.pop("algorithm")

        attempts = d.pop("attempts")

        done = d.pop("done")

        id = d.pop("id")

        links = JobLinks.from_dict(d.pop("links"))

        progress = Progress.from_dict(d.pop("progress"))

        seed = d.pop("seed")

        status = JobStatus(d.pop("status"))

        submitted_at_ms = d.pop("submitted_at_ms")

        def _parse_error(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        error = _parse_error(d.pop("error", UNSET))

        def _parse_queued_ms(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        queued_ms = _parse_queued_ms(d.pop("queued_ms", UNSET))

        def _parse_run_ms(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        run_ms = _parse_run_ms(d.pop("run_ms", UNSET))

        def _parse_result(data: object) -> None | PlanResult | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                result_type_1 = PlanResult.from_dict(data)

                return result_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlanResult | Unset, data)

        result = _parse_result(d.pop("result", UNSET))

        job_view = cls(
            algorithm=algorithm,
            attempts=attempts,
            done=done,
            id=id,
            links=links,
            progress=progress,
            seed=seed,
            status=status,
            submitted_at_ms=submitted_at_ms,
            error=error,
            queued_ms=queued_ms,
            run_ms=run_ms,
            result=result,
        )

        job_view.additional_properties = d
        return job_view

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
