from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.geojson_response_200 import GeojsonResponse200
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    id: str,
    *,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["max_waypoints"] = max_waypoints

    params["tolerance_m"] = tolerance_m

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/plans/{id}/path.geojson".format(
            id=quote(str(id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> GeojsonResponse200 | Problem | None:
    if response.status_code == 200:
        response_200 = GeojsonResponse200.from_dict(response.json())

        return response_200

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

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[GeojsonResponse200 | Problem]:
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
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = UNSET,
) -> Response[GeojsonResponse200 | Problem]:
    """GeoJSON Feature (3D LineString, cost and energy in properties; `feasible: false` and
    `infeasible_reason` when the plan is not verified); local coordinates, clearly marked, when the
    mission has no origin. A plan with no-fly zones, via points or coverage is a FeatureCollection:
    that Feature first, then the zones (Polygon; `name`, `floor_m`, `ceiling_m`; cylinders with 64
    vertices), the via points (Point), the segments (LineString with `kind`) and the field (Polygon
    with its exclusions as holes); property `feature` says which.

    Args:
        id (str):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[GeojsonResponse200 | Problem]
    """

    kwargs = _get_kwargs(
        id=id,
        max_waypoints=max_waypoints,
        tolerance_m=tolerance_m,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = UNSET,
) -> GeojsonResponse200 | Problem | None:
    """GeoJSON Feature (3D LineString, cost and energy in properties; `feasible: false` and
    `infeasible_reason` when the plan is not verified); local coordinates, clearly marked, when the
    mission has no origin. A plan with no-fly zones, via points or coverage is a FeatureCollection:
    that Feature first, then the zones (Polygon; `name`, `floor_m`, `ceiling_m`; cylinders with 64
    vertices), the via points (Point), the segments (LineString with `kind`) and the field (Polygon
    with its exclusions as holes); property `feature` says which.

    Args:
        id (str):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        GeojsonResponse200 | Problem
    """

    return sync_detailed(
        id=id,
        client=client,
        max_waypoints=max_waypoints,
        tolerance_m=tolerance_m,
    ).parsed


async def asyncio_detailed(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = UNSET,
) -> Response[GeojsonResponse200 | Problem]:
    """GeoJSON Feature (3D LineString, cost and energy in properties; `feasible: false` and
    `infeasible_reason` when the plan is not verified); local coordinates, clearly marked, when the
    mission has no origin. A plan with no-fly zones, via points or coverage is a FeatureCollection:
    that Feature first, then the zones (Polygon; `name`, `floor_m`, `ceiling_m`; cylinders with 64
    vertices), the via points (Point), the segments (LineString with `kind`) and the field (Polygon
    with its exclusions as holes); property `feature` says which.

    Args:
        id (str):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[GeojsonResponse200 | Problem]
    """

    kwargs = _get_kwargs(
        id=id,
        max_waypoints=max_waypoints,
        tolerance_m=tolerance_m,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = UNSET,
) -> GeojsonResponse200 | Problem | None:
    """GeoJSON Feature (3D LineString, cost and energy in properties; `feasible: false` and
    `infeasible_reason` when the plan is not verified); local coordinates, clearly marked, when the
    mission has no origin. A plan with no-fly zones, via points or coverage is a FeatureCollection:
    that Feature first, then the zones (Polygon; `name`, `floor_m`, `ceiling_m`; cylinders with 64
    vertices), the via points (Point), the segments (LineString with `kind`) and the field (Polygon
    with its exclusions as holes); property `feature` says which.

    Args:
        id (str):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        GeojsonResponse200 | Problem
    """

    return (
        await asyncio_detailed(
            id=id,
            client=client,
            max_waypoints=max_waypoints,
            tolerance_m=tolerance_m,
        )
    ).parsed
