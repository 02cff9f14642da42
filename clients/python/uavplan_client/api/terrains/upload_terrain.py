from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.terrain_metadata import TerrainMetadata
from ...types import UNSET, File, Response, Unset


def _get_kwargs(
    *,
    body: File,
    crs: str | Unset = UNSET,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    params: dict[str, Any] = {}

    params["crs"] = crs

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/terrains",
        "params": params,
    }

    _kwargs["content"] = body.payload
    headers["Content-Type"] = "application/octet-stream"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | TerrainMetadata | None:
    if response.status_code == 200:
        response_200 = TerrainMetadata.from_dict(response.json())

        return response_200

    if response.status_code == 201:
        response_201 = TerrainMetadata.from_dict(response.json())

        return response_201

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[Problem | TerrainMetadata]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: File,
    crs: str | Unset = UNSET,
) -> Response[Problem | TerrainMetadata]:
    """Upload a DEM file.

     The body is the file itself: a GeoTIFF (stripped or tiled; none, LZW, DEFLATE or PackBits
    compression; Int16/UInt16/Int32/Float32/Float64; BigTIFF; CRS EPSG:4326 or WGS 84 / UTM) or an Esri
    ASCII grid. The format is detected from the bytes, so any `Content-Type` is accepted (e.g.
    `image/tiff`, `application/octet-stream`, `text/plain`). The id is the SHA-256 of the file (and of
    `crs`): uploading the same file again answers `200` with the same record instead of `201`.

    Args:
        crs (str | Unset):
        body (File): A binary file.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TerrainMetadata]
    """

    kwargs = _get_kwargs(
        body=body,
        crs=crs,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: File,
    crs: str | Unset = UNSET,
) -> Problem | TerrainMetadata | None:
    """Upload a DEM file.

     The body is the file itself: a GeoTIFF (stripped or tiled; none, LZW, DEFLATE or PackBits
    compression; Int16/UInt16/Int32/Float32/Float64; BigTIFF; CRS EPSG:4326 or WGS 84 / UTM) or an Esri
    ASCII grid. The format is detected from the bytes, so any `Content-Type` is accepted (e.g.
    `image/tiff`, `application/octet-stream`, `text/plain`). The id is the SHA-256 of the file (and of
    `crs`): uploading the same file again answers `200` with the same record instead of `201`.

    Args:
        crs (str | Unset):
        body (File): A binary file.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TerrainMetadata
    """

    return sync_detailed(
        client=client,
        body=body,
        crs=crs,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: File,
    crs: str | Unset = UNSET,
) -> Response[Problem | TerrainMetadata]:
    """Upload a DEM file.

     The body is the file itself: a GeoTIFF (stripped or tiled; none, LZW, DEFLATE or PackBits
    compression; Int16/UInt16/Int32/Float32/Float64; BigTIFF; CRS EPSG:4326 or WGS 84 / UTM) or an Esri
    ASCII grid. The format is detected from the bytes, so any `Content-Type` is accepted (e.g.
    `image/tiff`, `application/octet-stream`, `text/plain`). The id is the SHA-256 of the file (and of
    `crs`): uploading the same file again answers `200` with the same record instead of `201`.

    Args:
        crs (str | Unset):
        body (File): A binary file.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | TerrainMetadata]
    """

    kwargs = _get_kwargs(
        body=body,
        crs=crs,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: File,
    crs: str | Unset = UNSET,
) -> Problem | TerrainMetadata | None:
    """Upload a DEM file.

     The body is the file itself: a GeoTIFF (stripped or tiled; none, LZW, DEFLATE or PackBits
    compression; Int16/UInt16/Int32/Float32/Float64; BigTIFF; CRS EPSG:4326 or WGS 84 / UTM) or an Esri
    ASCII grid. The format is detected from the bytes, so any `Content-Type` is accepted (e.g.
    `image/tiff`, `application/octet-stream`, `text/plain`). The id is the SHA-256 of the file (and of
    `crs`): uploading the same file again answers `200` with the same record instead of `201`.

    Args:
        crs (str | Unset):
        body (File): A binary file.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | TerrainMetadata
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
            crs=crs,
        )
    ).parsed
