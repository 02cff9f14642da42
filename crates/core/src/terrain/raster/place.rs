//! Where a raster sits in the planning frame: the frame, the planning box, and the file's metadata.

use serde::Serialize;

use crate::dem::{Crs, Dem, DemError, Format, Frame, Planar, Projector};

/// Samples per raster edge when an edge is carried into another CRS.
const EDGE_SAMPLES: usize = 64;
/// Widest geographic raster accepted (degrees of longitude): the transverse Mercator stays conformal
/// with a scale error below 5·10⁻⁴ within 3° of its central meridian.
const MAX_LON_SPAN: f64 = 6.0;
/// Highest latitude accepted for a geographic raster.
const MAX_ABS_LAT: f64 = 84.0;

/// The axis-aligned geometry of a raster in its own CRS: node (u, v) (u east, v north, from 0) is at
/// `west_south + (u·step[0], v·step[1])`.
#[derive(Clone, Copy, Debug)]
pub(super) struct Lattice {
    pub cols: usize,
    pub rows: usize,
    pub west_south: [f64; 2],
    pub step: [f64; 2],
}

impl Lattice {
    pub fn of(dem: &Dem) -> Self {
        let s = dem.step;
        let far = |k: usize, n: usize| dem.first_centre[k] + (n - 1) as f64 * s[k];
        Self {
            cols: dem.cols,
            rows: dem.rows,
            west_south: [
                if s[0] > 0.0 {
                    dem.first_centre[0]
                } else {
                    far(0, dem.cols)
                },
                if s[1] > 0.0 {
                    dem.first_centre[1]
                } else {
                    far(1, dem.rows)
                },
            ],
            step: [s[0].abs(), s[1].abs()],
        }
    }
    /// `[west, south, east, north]` of the pixel centres.
    pub fn hull(&self) -> [f64; 4] {
        let [w, s] = self.west_south;
        [
            w,
            s,
            w + (self.cols - 1) as f64 * self.step[0],
            s + (self.rows - 1) as f64 * self.step[1],
        ]
    }
}

/// The frame and the planning box `[0, x] × [0, y]` of a raster.
pub(super) fn place(crs: Crs, l: &Lattice) -> Result<(Projector, [f64; 2]), DemError> {
    let [w, s, e, n] = l.hull();
    if !crs.is_geographic() {
        let frame = Frame {
            crs,
            planar: Planar::Native,
            origin: [w, s],
        };
        return Ok((Projector::new(frame)?, [e - w, n - s]));
    }
    if !(w >= -180.0 && e <= 180.0 && s >= -MAX_ABS_LAT && n <= MAX_ABS_LAT) {
        return Err(DemError::Raster(format!(
            "pixel centres span lon {w}…{e}, lat {s}…{n}: must lie within ±180° and ±{MAX_ABS_LAT}°"
        )));
    }
    if e - w > MAX_LON_SPAN || n - s > MAX_LON_SPAN {
        return Err(DemError::Raster(format!(
            "geographic raster spans {:.3}° × {:.3}°: at most {MAX_LON_SPAN}° each way (one UTM zone)",
            e - w,
            n - s
        )));
    }
    let lon0 = (w + e) / 2.0;
    let tm = Projector::new(Frame {
        crs,
        planar: Planar::TransverseMercator { lon0_deg: lon0 },
        origin: [0.0, 0.0],
    })?;
    let edge = |a: [f64; 2], b: [f64; 2], k: usize| -> Vec<f64> {
        (0..=EDGE_SAMPLES)
            .map(|i| {
                let t = i as f64 / EDGE_SAMPLES as f64;
                tm.crs_to_local(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))[k]
            })
            .collect()
    };
    let max = |v: Vec<f64>| v.into_iter().fold(f64::NEG_INFINITY, f64::max);
    let min = |v: Vec<f64>| v.into_iter().fold(f64::INFINITY, f64::min);
    // the largest east/north rectangle inside the (curved) hull, pulled in by a millimetre
    let x0 = max(edge([w, s], [w, n], 0)) + 1e-3;
    let x1 = min(edge([e, s], [e, n], 0)) - 1e-3;
    let y0 = max(edge([w, s], [e, s], 1)) + 1e-3;
    let y1 = min(edge([w, n], [e, n], 1)) - 1e-3;
    if !(x1 > x0 && y1 > y0) {
        return Err(DemError::Raster(
            "the raster's pixel centres enclose no planning box".into(),
        ));
    }
    let frame = Frame {
        crs,
        planar: Planar::TransverseMercator { lon0_deg: lon0 },
        origin: [x0, y0],
    };
    Ok((Projector::new(frame)?, [x1 - x0, y1 - y0]))
}

/// What a DEM file holds, for the API's terrain resource.
#[derive(Clone, Debug, Serialize, utoipa::ToSchema)]
#[schema(as = TerrainMetadata)]
pub struct Metadata {
    /// SHA-256 of the file (hex): same bytes, same id.
    pub id: String,
    /// File format.
    pub format: Format,
    /// `EPSG:NNNN`, or None for a local grid.
    pub crs: Option<String>,
    /// Raster rows.
    pub rows: usize,
    /// Raster columns.
    pub cols: usize,
    /// Pixel size `[x, y]` in the CRS's units (degrees for lat/lon, metres otherwise).
    pub pixel_size: [f64; 2],
    /// Approximate pixel size on the ground `[east, north]` (m), at the raster's centre.
    pub cell_size_m: [f64; 2],
    /// `[west, south, east, north]` of the raster's outer pixel edges in WGS 84 degrees (None: local).
    pub bounds_wgs84: Option<[f64; 4]>,
    /// Lowest and highest valid height (m).
    pub height_range_m: [f64; 2],
    /// Nodes without data.
    pub nodata_cells: usize,
    /// File size.
    pub bytes: usize,
    /// The planning frame: the raster's CRS, the plane local x/y live in, and that plane's
    /// coordinates of local (0, 0).
    #[schema(value_type = Object)]
    pub frame: Frame,
    /// The planning box `[x, y]` (m): local coordinates run over `[0, x] × [0, y]`.
    pub extent_m: [f64; 2],
}

pub(super) fn metadata(dem: &Dem, l: &Lattice, p: &Projector, extent: [f64; 2]) -> Metadata {
    let [w, s, e, n] = l.hull();
    let (hx, hy) = (l.step[0] / 2.0, l.step[1] / 2.0);
    let outer = [w - hx, s - hy, e + hx, n + hy];
    let cell_size_m = if dem.crs.is_geographic() {
        let (cx, cy) = ((w + e) / 2.0, (s + n) / 2.0);
        let d = |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]).hypot(b[1] - a[1]);
        [
            d(p.crs_to_local(cx - hx, cy), p.crs_to_local(cx + hx, cy)),
            d(p.crs_to_local(cx, cy - hy), p.crs_to_local(cx, cy + hy)),
        ]
    } else {
        l.step
    };
    Metadata {
        id: dem.id.clone(),
        format: dem.format,
        crs: dem.crs.epsg().map(|c| format!("EPSG:{c}")),
        rows: dem.rows,
        cols: dem.cols,
        pixel_size: l.step,
        cell_size_m,
        bounds_wgs84: bounds_wgs84(dem.crs, outer, p),
        height_range_m: dem.height_range(),
        nodata_cells: dem.nodata_cells,
        bytes: dem.bytes,
        frame: *p.frame(),
        extent_m: extent,
    }
}

/// The WGS 84 bounding box of a CRS rectangle, from points along its edges.
fn bounds_wgs84(crs: Crs, r: [f64; 4], p: &Projector) -> Option<[f64; 4]> {
    match crs {
        Crs::Local => None,
        Crs::Wgs84 => Some(r),
        Crs::Utm { .. } | Crs::Projected { .. } | Crs::Geographic { .. } => {
            let mut b = [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ];
            for i in 0..=EDGE_SAMPLES {
                let t = i as f64 / EDGE_SAMPLES as f64;
                let (x, y) = (r[0] + t * (r[2] - r[0]), r[1] + t * (r[3] - r[1]));
                for (cx, cy) in [(x, r[1]), (x, r[3]), (r[0], y), (r[2], y)] {
                    let (lat, lon) = p.crs_to_wgs84(cx, cy)?;
                    b = [b[0].min(lon), b[1].min(lat), b[2].max(lon), b[3].max(lat)];
                }
            }
            Some(b)
        }
    }
}
