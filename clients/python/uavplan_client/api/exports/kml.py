from http import HTTPStatus
from io import BytesIO
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...types import UNSET, File, Response, Unset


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
        "url": "/v1/plans/{id}/path.kml".format(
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
    max_waypoints: int | Unset = UNSET,
    tolerance_m: float | Unset = UNSET,
) -> Response[File | Problem]:
    """KML LineString, `altitudeMode absolute`, with folders for the no-fly zones (extruded polygons up
    to `ceiling_m` or the terrain box's top, the floor as a second polygon), the via points, the spray
    lines (styled LineStrings) and the field; a plan that is not verified is named "NOT VERIFIED: …"
    with the reason as its description. Needs a geo-reference.

    Args:
        id (str):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | Problem]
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
) -> File | Problem | None:
    """KML LineString, `altitudeMode absolute`, with folders for the no-fly zones (extruded polygons up
    to `ceiling_m` or the terrain box's top, the floor as a second polygon), the via points, the spray
    lines (styled LineStrings) and the field; a plan that is not verified is named "NOT VERIFIED: …"
    with the reason as its description. Needs a geo-reference.

    Args:
        id (str):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        File | Problem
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
) -> Response[File | Problem]:
    """KML LineString, `altitudeMode absolute`, with folders for the no-fly zones (extruded polygons up
    to `ceiling_m` or the terrain box's top, the floor as a second polygon), the via points, the spray
    lines (styled LineStrings) and the field; a plan that is not verified is named "NOT VERIFIED: …"
    with the reason as its description. Needs a geo-reference.

    Args:
        id (str):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[File | Problem]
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
) -> File | Problem | None:
    """KML LineString, `altitudeMode absolute`, with folders for the no-fly zones (extruded polygons up
    to `ceiling_m` or the terrain box's top, the floor as a second polygon), the via points, the spray
    lines (styled LineStrings) and the field; a plan that is not verified is named "NOT VERIFIED: …"
    with the reason as its description. Needs a geo-reference.

    Args:
        id (str):
        max_waypoints (int | Unset):
        tolerance_m (float | Unset):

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
            max_waypoints=max_waypoints,
            tolerance_m=tolerance_m,
        )
    ).parsed
