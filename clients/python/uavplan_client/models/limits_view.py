from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.limits import Limits


T = TypeVar("T", bound="LimitsView")


@_attrs_define
class LimitsView:
    """Service limits in force.

    Attributes:
        job_timeout_s (float): Wall-clock budget of a whole job (s): every leg, transit and sortie together; the
            optimizers stop by 90 % of it, and a job still running at 100 % ends `failed`.
        job_ttl_s (int): Seconds a finished job stays readable.
        limits (Limits): Size limits checked before any work is queued. The service reads them from its configuration.
        max_body_bytes (int): Largest request body (413 beyond).
        max_running_per_tenant (int): Jobs of one tenant a replica runs at once (0 = no cap); the others wait in the
            queue.
        max_wait_s (float): Longest `wait` on submit (s).
        queue_capacity (int): Jobs that may wait for a worker (503 beyond).
        workers (int): Jobs that run at once.
    """

    job_timeout_s: float
    job_ttl_s: int
    limits: Limits
    max_body_bytes: int
    max_running_per_tenant: int
    max_wait_s: float
    queue_capacity: int
    workers: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        job_timeout_s = self.job_timeout_s

        job_ttl_s = self.job_ttl_s

        limits = self.limits.to_dict()

        max_body_bytes = self.max_body_bytes

        max_running_per_tenant = self.max_running_per_tenant

        max_wait_s = self.max_wait_s

        queue_capacity = self.queue_capacity

        workers = self.workers

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "job_timeout_s": job_timeout_s,
                "job_ttl_s": job_ttl_s,
                "limits": limits,
                "max_body_bytes": max_body_bytes,
                "max_running_per_tenant": max_running_per_tenant,
                "max_wait_s": max_wait_s,
                "queue_capacity": queue_capacity,
                "workers": workers,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.limits import Limits

        d = dict(src_dict)
        job_timeout_s = d.pop("job_timeout_s")

        job_ttl_s = d.pop("job_ttl_s")

        limits = Limits.from_dict(d.pop("limits"))

        max_body_bytes = d.pop("max_body_bytes")

        max_running_per_tenant = d.pop("max_running_per_tenant")

        max_wait_s = d.pop("max_wait_s")

        queue_capacity = d.pop("queue_capacity")

        workers = d.pop("workers")

        limits_view = cls(
            job_timeout_s=job_timeout_s,
            job_ttl_s=job_ttl_s,
            limits=limits,
            max_body_bytes=max_body_bytes,
            max_running_per_tenant=max_running_per_tenant,
            max_wait_s=max_wait_s,
            queue_capacity=queue_capacity,
            workers=workers,
        )

        limits_view.additional_properties = d
        return limits_view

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
