from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.job_view import JobView
from ...models.plan_request import PlanRequest
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    body: PlanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(idempotency_key, Unset):
        headers["Idempotency-Key"] = idempotency_key

    params: dict[str, Any] = {}

    params["wait"] = wait

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/plans",
        "params": params,
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> JobView | Problem | None:
    if response.status_code == 200:
        response_200 = JobView.from_dict(response.json())

        return response_200

    if response.status_code == 202:
        response_202 = JobView.from_dict(response.json())

        return response_202

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 415:
        response_415 = Problem.from_dict(response.json())

        return response_415

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 429:
        response_429 = Problem.from_dict(response.json())

        return response_429

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[JobView | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: PlanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> Response[JobView | Problem]:
    """Submit a planning job.

     The body is a scenario file as it is (`terrain` + `mission`), optionally with `planner`, `vehicle`
    and `cost`. Everything is validated before the job is queued. Answers `202 Accepted` with the job
    record and `Location`; with `?wait=N` (or `Prefer: wait=N`) it waits up to N s and answers `200`
    with the finished job if it finished in time. With an `Idempotency-Key` header, a retry of the same
    request returns the same job (200 when finished, else 202) instead of planning again; the same key
    with a different request is refused (422 `idempotency_key_reused`). Keys expire with their job.

    Args:
        wait (float | Unset):
        idempotency_key (None | str | Unset):
        body (PlanRequest): A planning request: terrain and mission exactly as in the scenario
            files, plus optional planner,
            vehicle and cost settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobView | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
        wait=wait,
        idempotency_key=idempotency_key,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: PlanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> JobView | Problem | None:
    """Submit a planning job.

     The body is a scenario file as it is (`terrain` + `mission`), optionally with `planner`, `vehicle`
    and `cost`. Everything is validated before the job is queued. Answers `202 Accepted` with the job
    record and `Location`; with `?wait=N` (or `Prefer: wait=N`) it waits up to N s and answers `200`
    with the finished job if it finished in time. With an `Idempotency-Key` header, a retry of the same
    request returns the same job (200 when finished, else 202) instead of planning again; the same key
    with a different request is refused (422 `idempotency_key_reused`). Keys expire with their job.

    Args:
        wait (float | Unset):
        idempotency_key (None | str | Unset):
        body (PlanRequest): A planning request: terrain and mission exactly as in the scenario
            files, plus optional planner,
            vehicle and cost settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobView | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
        wait=wait,
        idempotency_key=idempotency_key,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: PlanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> Response[JobView | Problem]:
    """Submit a planning job.

     The body is a scenario file as it is (`terrain` + `mission`), optionally with `planner`, `vehicle`
    and `cost`. Everything is validated before the job is queued. Answers `202 Accepted` with the job
    record and `Location`; with `?wait=N` (or `Prefer: wait=N`) it waits up to N s and answers `200`
    with the finished job if it finished in time. With an `Idempotency-Key` header, a retry of the same
    request returns the same job (200 when finished, else 202) instead of planning again; the same key
    with a different request is refused (422 `idempotency_key_reused`). Keys expire with their job.

    Args:
        wait (float | Unset):
        idempotency_key (None | str | Unset):
        body (PlanRequest): A planning request: terrain and mission exactly as in the scenario
            files, plus optional planner,
            vehicle and cost settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobView | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
        wait=wait,
        idempotency_key=idempotency_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: PlanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> JobView | Problem | None:
    """Submit a planning job.

     The body is a scenario file as it is (`terrain` + `mission`), optionally with `planner`, `vehicle`
    and `cost`. Everything is validated before the job is queued. Answers `202 Accepted` with the job
    record and `Location`; with `?wait=N` (or `Prefer: wait=N`) it waits up to N s and answers `200`
    with the finished job if it finished in time. With an `Idempotency-Key` header, a retry of the same
    request returns the same job (200 when finished, else 202) instead of planning again; the same key
    with a different request is refused (422 `idempotency_key_reused`). Keys expire with their job.

    Args:
        wait (float | Unset):
        idempotency_key (None | str | Unset):
        body (PlanRequest): A planning request: terrain and mission exactly as in the scenario
            files, plus optional planner,
            vehicle and cost settings.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobView | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
            wait=wait,
            idempotency_key=idempotency_key,
        )
    ).parsed
