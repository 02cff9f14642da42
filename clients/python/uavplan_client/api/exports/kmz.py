from http import HTTPStatus
from io import BytesIO
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.kmz_end import KmzEnd
from ...models.problem import Problem
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    id: str,
    *,
    sortie: int | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: KmzEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["sortie"] = sortie

    params["max_waypoints"] = max_waypoints

    params["tolerance_m"] = tolerance_m

    json_end: str | Unset = UNSET
    if not isinstance(end, Unset):
        json_end = end.value

    params["end"] = json_end

    params["allow_infeasible"] = allow_infeasible

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/plans/{id}/mission.kmz".format(
            id=quote(str(id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> File | Problem | None:
    if response.status_code == 200:
        response_200 = File(payload=BytesIO(response.content))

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[File | Problem]:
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
    sortie: int | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: KmzEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> Response[File | Problem]:
    """DJI WPML of one flight (`?sortie=k` of a mission with several sorties), for DJI Pilot 2 and
    FlightHub 2: a `.kmz` holding `wpmz/template.kml` and `wpmz/waylines.wpml` (namespace
    `http://www.dji.com/wpmz/1.0.2`), one placemark per waypoint (WGS 84 lon/lat), heights
    `relativeToStartPoint` (above the ground under the first waypoint, the take-off point), each
    waypoint's speed, straight legs stopping at each waypoint; a mapping survey's imaging runs take a
    photo every `coverage.camera.trigger_distance_m` (`multipleDistance` action groups from the run's
    first to its last waypoint); no other action (a spray pump is not a WPML action). Aircraft:
    Mavic 3M. Simplified to `tolerance_m` = 0.5 m by default and verified again. Needs a
    geo-reference; served only for a verified plan (or with `allow_infeasible=true`).

    Args:
        id (str):
        sortie (int | Unset):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):  Default: 0.5.
        end (KmzEnd | Unset): What the vehicle does after the last waypoint.
        allow_infeasible (bool | Unset):  Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | Problem]
    """

    kwargs = _get_kwargs(
        id=id,
        sortie=sortie,
        max_waypoints=max_waypoints,
        tolerance_m=tolerance_m,
        end=end,
        allow_infeasible=allow_infeasible,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    sortie: int | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: KmzEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> File | Problem | None:
    """DJI WPML of one flight (`?sortie=k` of a mission with several sorties), for DJI Pilot 2 and
    FlightHub 2: a `.kmz` holding `wpmz/template.kml` and `wpmz/waylines.wpml` (namespace
    `http://www.dji.com/wpmz/1.0.2`), one placemark per waypoint (WGS 84 lon/lat), heights
    `relativeToStartPoint` (above the ground under the first waypoint, the take-off point), each
    waypoint's speed, straight legs stopping at each waypoint; a mapping survey's imaging runs take a
    photo every `coverage.camera.trigger_distance_m` (`multipleDistance` action groups from the run's
    first to its last waypoint); no other action (a spray pump is not a WPML action). Aircraft:
    Mavic 3M. Simplified to `tolerance_m` = 0.5 m by default and verified again. Needs a
    geo-reference; served only for a verified plan (or with `allow_infeasible=true`).

    Args:
        id (str):
        sortie (int | Unset):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):  Default: 0.5.
        end (KmzEnd | Unset): What the vehicle does after the last waypoint.
        allow_infeasible (bool | Unset):  Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | Problem
    """

    return sync_detailed(
        id=id,
        client=client,
        sortie=sortie,
        max_waypoints=max_waypoints,
        tolerance_m=tolerance_m,
        end=end,
        allow_infeasible=allow_infeasible,
    ).parsed


async def asyncio_detailed(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    sortie: int | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: KmzEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> Response[File | Problem]:
    """DJI WPML of one flight (`?sortie=k` of a mission with several sorties), for DJI Pilot 2 and
    FlightHub 2: a `.kmz` holding `wpmz/template.kml` and `wpmz/waylines.wpml` (namespace
    `http://www.dji.com/wpmz/1.0.2`), one placemark per waypoint (WGS 84 lon/lat), heights
    `relativeToStartPoint` (above the ground under the first waypoint, the take-off point), each
    waypoint's speed, straight legs stopping at each waypoint; a mapping survey's imaging runs take a
    photo every `coverage.camera.trigger_distance_m` (`multipleDistance` action groups from the run's
    first to its last waypoint); no other action (a spray pump is not a WPML action). Aircraft:
    Mavic 3M. Simplified to `tolerance_m` = 0.5 m by default and verified again. Needs a
    geo-reference; served only for a verified plan (or with `allow_infeasible=true`).

    Args:
        id (str):
        sortie (int | Unset):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):  Default: 0.5.
        end (KmzEnd | Unset): What the vehicle does after the last waypoint.
        allow_infeasible (bool | Unset):  Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | Problem]
    """

    kwargs = _get_kwargs(
        id=id,
        sortie=sortie,
        max_waypoints=max_waypoints,
        tolerance_m=tolerance_m,
        end=end,
        allow_infeasible=allow_infeasible,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    id: str,
    *,
    client: AuthenticatedClient | Client,
    sortie: int | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: KmzEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> File | Problem | None:
    """DJI WPML of one flight (`?sortie=k` of a mission with several sorties), for DJI Pilot 2 and
    FlightHub 2: a `.kmz` holding `wpmz/template.kml` and `wpmz/waylines.wpml` (namespace
    `http://www.dji.com/wpmz/1.0.2`), one placemark per waypoint (WGS 84 lon/lat), heights
    `relativeToStartPoint` (above the ground under the first waypoint, the take-off point), each
    waypoint's speed, straight legs stopping at each waypoint; a mapping survey's imaging runs take a
    photo every `coverage.camera.trigger_distance_m` (`multipleDistance` action groups from the run's
    first to its last waypoint); no other action (a spray pump is not a WPML action). Aircraft:
    Mavic 3M. Simplified to `tolerance_m` = 0.5 m by default and verified again. Needs a
    geo-reference; served only for a verified plan (or with `allow_infeasible=true`).

    Args:
        id (str):
        sortie (int | Unset):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):  Default: 0.5.
        end (KmzEnd | Unset): What the vehicle does after the last waypoint.
        allow_infeasible (bool | Unset):  Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | Problem
    """

    return (
        await asyncio_detailed(
            id=id,
            client=client,
            sortie=sortie,
            max_waypoints=max_waypoints,
            tolerance_m=tolerance_m,
            end=end,
            allow_infeasible=allow_infeasible,
        )
    ).parsed
