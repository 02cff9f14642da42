from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.qgc_plan_end import QgcPlanEnd
from ...models.qgc_plan_firmware import QgcPlanFirmware
from ...models.qgc_plan_response_200 import QgcPlanResponse200
from ...types import UNSET, Response, Unset


def _get_kwargs(
    id: str,
    *,
    sortie: int | Unset = UNSET,
    firmware: QgcPlanFirmware | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: QgcPlanEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["sortie"] = sortie

    json_firmware: str | Unset = UNSET
    if not isinstance(firmware, Unset):
        json_firmware = firmware.value

    params["firmware"] = json_firmware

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
        "url": "/v1/plans/{id}/mission.plan".format(
            id=quote(str(id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | QgcPlanResponse200 | None:
    if response.status_code == 200:
        response_200 = QgcPlanResponse200.from_dict(response.json())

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
) -> Response[Problem | QgcPlanResponse200]:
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
    firmware: QgcPlanFirmware | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: QgcPlanEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> Response[Problem | QgcPlanResponse200]:
    """QGroundControl plan of one flight (`?sortie=k` of a mission with several sorties): takeoff at
    its first waypoint, its waypoints, then the chosen end; absolute altitudes (frame 0), home on the
    ground under its first waypoint; a coverage mission's sprayer on, off or to a new pump level
    after the waypoint where that starts (`DO_SET_ACTUATOR` 187 at 2 × flow ÷ `max_flow_l_min` − 1
    for PX4; `DO_SPRAYER` 216, or `DO_SET_SERVO` 183 with `vehicle.pump`, for ArduPilot);
    the no-fly zones as `geoFence` exclusion polygons and circles (`buffer_m` applied; a zone with a
    floor or ceiling that the flight enters horizontally is left out and named, by index, in
    `X-Uavplan-Fence-Omitted`). Simplified to `tolerance_m` = 0.5 m by default and verified again.
    Needs a geo-reference; served only for a verified plan (or with `allow_infeasible=true`).

    Args:
        id (str):
        sortie (int | Unset):
        firmware (QgcPlanFirmware | Unset): The autopilot a QGroundControl plan is written for:
            its `firmwareType` (MAV_AUTOPILOT).
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):  Default: 0.5.
        end (QgcPlanEnd | Unset): What the vehicle does after the last waypoint.
        allow_infeasible (bool | Unset):  Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | QgcPlanResponse200]
    """

    kwargs = _get_kwargs(
        id=id,
        sortie=sortie,
        firmware=firmware,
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
    firmware: QgcPlanFirmware | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: QgcPlanEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> Problem | QgcPlanResponse200 | None:
    """QGroundControl plan of one flight (`?sortie=k` of a mission with several sorties): takeoff at
    its first waypoint, its waypoints, then the chosen end; absolute altitudes (frame 0), home on the
    ground under its first waypoint; a coverage mission's sprayer on, off or to a new pump level
    after the waypoint where that starts (`DO_SET_ACTUATOR` 187 at 2 × flow ÷ `max_flow_l_min` − 1
    for PX4; `DO_SPRAYER` 216, or `DO_SET_SERVO` 183 with `vehicle.pump`, for ArduPilot);
    the no-fly zones as `geoFence` exclusion polygons and circles (`buffer_m` applied; a zone with a
    floor or ceiling that the flight enters horizontally is left out and named, by index, in
    `X-Uavplan-Fence-Omitted`). Simplified to `tolerance_m` = 0.5 m by default and verified again.
    Needs a geo-reference; served only for a verified plan (or with `allow_infeasible=true`).

    Args:
        id (str):
        sortie (int | Unset):
        firmware (QgcPlanFirmware | Unset): The autopilot a QGroundControl plan is written for:
            its `firmwareType` (MAV_AUTOPILOT).
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):  Default: 0.5.
        end (QgcPlanEnd | Unset): What the vehicle does after the last waypoint.
        allow_infeasible (bool | Unset):  Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | QgcPlanResponse200
    """

    return sync_detailed(
        id=id,
        client=client,
        sortie=sortie,
        firmware=firmware,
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
    firmware: QgcPlanFirmware | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: QgcPlanEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> Response[Problem | QgcPlanResponse200]:
    """QGroundControl plan of one flight (`?sortie=k` of a mission with several sorties): takeoff at
    its first waypoint, its waypoints, then the chosen end; absolute altitudes (frame 0), home on the
    ground under its first waypoint; a coverage mission's sprayer on, off or to a new pump level
    after the waypoint where that starts (`DO_SET_ACTUATOR` 187 at 2 × flow ÷ `max_flow_l_min` − 1
    for PX4; `DO_SPRAYER` 216, or `DO_SET_SERVO` 183 with `vehicle.pump`, for ArduPilot);
    the no-fly zones as `geoFence` exclusion polygons and circles (`buffer_m` applied; a zone with a
    floor or ceiling that the flight enters horizontally is left out and named, by index, in
    `X-Uavplan-Fence-Omitted`). Simplified to `tolerance_m` = 0.5 m by default and verified again.
    Needs a geo-reference; served only for a verified plan (or with `allow_infeasible=true`).

    Args:
        id (str):
        sortie (int | Unset):
        firmware (QgcPlanFirmware | Unset): The autopilot a QGroundControl plan is written for:
            its `firmwareType` (MAV_AUTOPILOT).
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):  Default: 0.5.
        end (QgcPlanEnd | Unset): What the vehicle does after the last waypoint.
        allow_infeasible (bool | Unset):  Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | QgcPlanResponse200]
    """

    kwargs = _get_kwargs(
        id=id,
        sortie=sortie,
        firmware=firmware,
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
    firmware: QgcPlanFirmware | Unset = UNSET,
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = 0.5,
    end: QgcPlanEnd | Unset = UNSET,
    allow_infeasible: bool | Unset = False,
) -> Problem | QgcPlanResponse200 | None:
    """QGroundControl plan of one flight (`?sortie=k` of a mission with several sorties): takeoff at
    its first waypoint, its waypoints, then the chosen end; absolute altitudes (frame 0), home on the
    ground under its first waypoint; a coverage mission's sprayer on, off or to a new pump level
    after the waypoint where that starts (`DO_SET_ACTUATOR` 187 at 2 × flow ÷ `max_flow_l_min` − 1
    for PX4; `DO_SPRAYER` 216, or `DO_SET_SERVO` 183 with `vehicle.pump`, for ArduPilot);
    the no-fly zones as `geoFence` exclusion polygons and circles (`buffer_m` applied; a zone with a
    floor or ceiling that the flight enters horizontally is left out and named, by index, in
    `X-Uavplan-Fence-Omitted`). Simplified to `tolerance_m` = 0.5 m by default and verified again.
    Needs a geo-reference; served only for a verified plan (or with `allow_infeasible=true`).

    Args:
        id (str):
        sortie (int | Unset):
        firmware (QgcPlanFirmware | Unset): The autopilot a QGroundControl plan is written for:
            its `firmwareType` (MAV_AUTOPILOT).
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):  Default: 0.5.
        end (QgcPlanEnd | Unset): What the vehicle does after the last waypoint.
        allow_infeasible (bool | Unset):  Default: False.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | QgcPlanResponse200
    """

    return (
        await asyncio_detailed(
            id=id,
            client=client,
            sortie=sortie,
            firmware=firmware,
            max_waypoints=max_waypoints,
            tolerance_m=tolerance_m,
            end=end,
            allow_infeasible=allow_infeasible,
        )
    ).parsed
