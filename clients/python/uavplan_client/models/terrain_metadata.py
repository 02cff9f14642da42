from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.format_ import Format
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.terrain_metadata_frame import TerrainMetadataFrame


T = TypeVar("T", bound="TerrainMetadata")


@_attrs_define
class TerrainMetadata:
    """What a DEM file holds, for the API's terrain resource.

    Attributes:
        bytes_ (int): File size.
        cell_size_m (list[float]): Approximate pixel size on the ground `[east, north]` (m), at the raster's centre.
        cols (int): Raster columns.
        extent_m (list[float]): The planning box `[x, y]` (m): local coordinates run over `[0, x] × [0, y]`.
        format_ (Format): The file format of a DEM.
        frame (TerrainMetadataFrame): The planning frame: the raster's CRS, the plane local x/y live in, and that
            plane's
            coordinates of local (0, 0).
        height_range_m (list[float]): Lowest and highest valid height (m).
        id (str): SHA-256 of the file (hex): same bytes, same id.
        nodata_cells (int): Nodes without data.
        pixel_size (list[float]): Pixel size `[x, y]` in the CRS's units (degrees for lat/lon, metres otherwise).
        rows (int): Raster rows.
        bounds_wgs84 (list[float] | None | Unset): `[west, south, east, north]` of the raster's outer pixel edges in WGS
            84 degrees (None: local).
        crs (None | str | Unset): `EPSG:NNNN`, or None for a local grid.
    """

    bytes_: int
    cell_size_m: list[float]
    cols: int
    extent_m: list[float]
    format_: Format
    frame: TerrainMetadataFrame
    height_range_m: list[float]
    id: str
    nodata_cells: int
    pixel_size: list[float]
    rows: int
    bounds_wgs84: list[float] | None | Unset = UNSET
    crs: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        bytes_ = self.bytes_

        cell_size_m = self.cell_size_m

        cols = self.cols

        extent_m = self.extent_m

        format_ = self.format_.value

        frame = self.frame.to_dict()

        height_range_m = self.height_range_m

        id = self.id

        nodata_cells = self.nodata_cells

        pixel_size = self.pixel_size

        rows = self.rows

        bounds_wgs84: list[float] | None | Unset
        if isinstance(self.bounds_wgs84, Unset):
            bounds_wgs84 = UNSET
        elif isinstance(self.bounds_wgs84, list):
            bounds_wgs84 = self.bounds_wgs84

        else:
            bounds_wgs84 = self.bounds_wgs84

        crs: None | str | Unset
        if isinstance(self.crs, Unset):
            crs = UNSET
        else:
            crs = self.crs

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "bytes": bytes_,
                "cell_size_m": cell_size_m,
                "cols": cols,
                "extent_m": extent_m,
                "format": format_,
                "frame": frame,
                "height_range_m": height_range_m,
                "id": id,
                "nodata_cells": nodata_cells,
                "pixel_size": pixel_size,
                "rows": rows,
            }
        )
        if bounds_wgs84 is not UNSET:
            field_dict["bounds_wgs84"] = bounds_wgs84
        if crs is not UNSET:
            field_dict["crs"] = crs

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.terrain_metadata_frame import TerrainMetadataFrame

        d = dict(src_dict)
        bytes_ = d.pop("bytes")

        cell_size_m = cast(list[float], d.pop("cell_size_m"))

        cols = d.pop("cols")

        extent_m = cast(list[float], d.pop("extent_m"))

        format_ = Format(d.pop("format"))

        frame = TerrainMetadataFrame.from_dict(d.pop("frame"))

        height_range_m = cast(list[float], d.pop("height_range_m"))

        id = d.pop("id")

        nodata_cells = d.pop("nodata_cells")

        pixel_size = cast(list[float], d.pop("pixel_size"))

        rows = d.pop("rows")

        def _parse_bounds_wgs84(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                bounds_wgs84_type_0 = cast(list[float], data)

                return bounds_wgs84_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        bounds_wgs84 = _parse_bounds_wgs84(d.pop("bounds_wgs84", UNSET))

        def _parse_crs(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        crs = _parse_crs(d.pop("crs", UNSET))

        terrain_metadata = cls(
            bytes_=bytes_,
            cell_size_m=cell_size_m,
            cols=cols,
            extent_m=extent_m,
            format_=format_,
            frame=frame,
            height_range_m=height_range_m,
            id=id,
            nodata_cells=nodata_cells,
            pixel_size=pixel_size,
            rows=rows,
            bounds_wgs84=bounds_wgs84,
            crs=crs,
        )

        terrain_metadata.additional_properties = d
        return terrain_metadata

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
