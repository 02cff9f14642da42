from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.job_view import JobView
from ...models.problem import Problem
from ...models.replan_request import ReplanRequest
from ...types import UNSET, Response, Unset


def _get_kwargs(
    id: str,
    *,
    body: ReplanRequest,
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
        "url": "/v1/plans/{id}/replan".format(
            id=quote(str(id), safe=""),
        ),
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

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())

        return response_409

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
    id: str,
    *,
    client: AuthenticatedClient | Client,
    body: ReplanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> Response[JobView | Problem]:
    """Replan from the vehicle's current position.

     A new job (202 + `Location`) from `from` to the job's goal through its via points not yet passed
    (those before the point of the finished path nearest to `from`), over the same terrain with the
    same planner, vehicle and cost, keeping out of the job's zones and the new ones in `airspace`
    (one `buffer_m` for all: the larger). The same rules as a submit: the caller's tenant only,
    `Idempotency-Key`, limits; problems in `from` or the new zones point into this body.

    Args:
        id (str):
        wait (float | Unset):
        idempotency_key (None | str | Unset):
        body (ReplanRequest): Body of `POST /v1/plans/{id}/replan`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobView | Problem]
    """

    kwargs = _get_kwargs(
        id=id,
        body=body,
        wait=wait,
        idempotency_key=idempotency_key,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    body: ReplanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> JobView | Problem | None:
    """Replan from the vehicle's current position.

     A new job (202 + `Location`) from `from` to the job's goal through its via points not yet passed
    (those before the point of the finished path nearest to `from`), over the same terrain with the
    same planner, vehicle and cost, keeping out of the job's zones and the new ones in `airspace`
    (one `buffer_m` for all: the larger). The same rules as a submit: the caller's tenant only,
    `Idempotency-Key`, limits; problems in `from` or the new zones point into this body.

    Args:
        id (str):
        wait (float | Unset):
        idempotency_key (None | str | Unset):
        body (ReplanRequest): Body of `POST /v1/plans/{id}/replan`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobView | Problem
    """

    return sync_detailed(
        id=id,
        client=client,
        body=body,
        wait=wait,
        idempotency_key=idempotency_key,
    ).parsed


async def asyncio_detailed(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    body: ReplanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> Response[JobView | Problem]:
    """Replan from the vehicle's current position.

     A new job (202 + `Location`) from `from` to the job's goal through its via points not yet passed
    (those before the point of the finished path nearest to `from`), over the same terrain with the
    same planner, vehicle and cost, keeping out of the job's zones and the new ones in `airspace`
    (one `buffer_m` for all: the larger). The same rules as a submit: the caller's tenant only,
    `Idempotency-Key`, limits; problems in `from` or the new zones point into this body.

    Args:
        id (str):
        wait (float | Unset):
        idempotency_key (None | str | Unset):
        body (ReplanRequest): Body of `POST /v1/plans/{id}/replan`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[JobView | Problem]
    """

    kwargs = _get_kwargs(
        id=id,
        body=body,
        wait=wait,
        idempotency_key=idempotency_key,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    body: ReplanRequest,
    wait: float | Unset = UNSET,
    idempotency_key: None | str | Unset = UNSET,
) -> JobView | Problem | None:
    """Replan from the vehicle's current position.

     A new job (202 + `Location`) from `from` to the job's goal through its via points not yet passed
    (those before the point of the finished path nearest to `from`), over the same terrain with the
    same planner, vehicle and cost, keeping out of the job's zones and the new ones in `airspace`
    (one `buffer_m` for all: the larger). The same rules as a submit: the caller's tenant only,
    `Idempotency-Key`, limits; problems in `from` or the new zones point into this body.

    Args:
        id (str):
        wait (float | Unset):
        idempotency_key (None | str | Unset):
        body (ReplanRequest): Body of `POST /v1/plans/{id}/replan`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        JobView | Problem
    """

    return (
        await asyncio_detailed(
            id=id,
            client=client,
            body=body,
            wait=wait,
            idempotency_key=idempotency_key,
        )
    ).parsed
