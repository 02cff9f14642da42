//! Terrain sources of a request (`terrain.kind`): each is parsed into a validated [`TerrainModel`].

use super::checks::Errors;
use super::Limits;
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use uavplan_core::terrain::{Extent, Grid, Peak, Peaks, Raster, TerrainModel};
use utoipa::ToSchema;

/// Where `terrain.kind = "stored"` finds its raster: the service's terrain store (for the caller's
/// tenant), or a DEM file given to the CLI.
pub trait TerrainLookup {
    /// The raster of terrain `id` under the box ceiling `max_altitude_m` (None: the lookup's default
    /// headroom above the highest point), or why there is none.
    fn raster(&self, id: &str, max_altitude_m: Option<f64>) -> Result<Arc<Raster>, String>;
}

/// A lookup that has no stored terrains (library and CLI use without `--terrain`).
pub struct NoStoredTerrains;

impl TerrainLookup for NoStoredTerrains {
    fn raster(&self, id: &str, _: Option<f64>) -> Result<Arc<Raster>, String> {
        Err(format!(
            "no stored terrain {id}: stored terrains live in the service (POST /v1/terrains) or are given to the CLI with --terrain FILE"
        ))
    }
}

/// Terrain, tagged by `kind`.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum TerrainDto {
    /// Sum of Gaussian peaks (paper Eq. 1) on the box `[0, size[0]] × [0, size[1]] × [0, size[2]]`.
    Peaks {
        /// Box size `[X, Y, Z]` in metres.
        size: [f64; 3],
        /// The peaks (at least one).
        peaks: Vec<PeakDto>,
    },
    /// A heightmap: `heights[r][c]` is the ground at `x = c·cell_size_m`, `y = r·cell_size_m` (row 0 =
    /// south edge), bilinear in between; the box is `[0, (cols−1)·cell] × [0, (rows−1)·cell] × [0, max_altitude_m]`.
    Grid {
        /// Node spacing (m).
        cell_size_m: f64,
        /// Box ceiling (m).
        max_altitude_m: f64,
        /// Rows of heights (m), all of equal length, at least 2 × 2.
        heights: Vec<Vec<f64>>,
    },
    /// A DEM uploaded with `POST /v1/terrains` (GeoTIFF or Esri ASCII grid), by its `id`. Its ground is
    /// bilinear between pixel centres in the raster's own CRS; nodata is not flyable. A geo-referenced
    /// DEM lets mission points be `{"lon", "lat", "alt_m" | "agl_m"}` and adds `waypoints_wgs84`.
    Stored {
        /// The terrain's id (from `POST /v1/terrains`).
        id: String,
        /// Box ceiling (m, the DEM's vertical datum); default: 1000 m above its highest point.
        #[serde(default)]
        max_altitude_m: Option<f64>,
    },
}

/// One peak of Eq. 1.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PeakDto {
    /// Centre `[x_i, y_i]` (m).
    pub center: [f64; 2],
    /// Height `h_i` (m).
    pub height: f64,
    /// Spread `[xs_i, ys_i]` (m).
    pub spread: [f64; 2],
}

impl TerrainDto {
    /// The validated terrain, or `None` with the problems recorded in `errs`.
    pub(crate) fn parse(
        &self,
        limits: &Limits,
        lookup: &dyn TerrainLookup,
        errs: &mut Errors,
    ) -> Option<TerrainModel> {
        match self {
            TerrainDto::Stored { id, max_altitude_m } => {
                parse_stored(id, *max_altitude_m, lookup, errs)
            }
            TerrainDto::Peaks { size, peaks } => parse_peaks(size, peaks, limits, errs),
            TerrainDto::Grid {
                cell_size_m,
                max_altitude_m,
                heights,
            } => parse_grid(*cell_size_m, *max_altitude_m, heights, limits, errs),
        }
    }
}

fn parse_stored(
    id: &str,
    top: Option<f64>,
    lookup: &dyn TerrainLookup,
    errs: &mut Errors,
) -> Option<TerrainModel> {
    if let Some(t) = top {
        if !errs.finite_in("#/terrain/max_altitude_m", t, -1e4, 1e5, "max_altitude_m") {
            return None;
        }
    }
    match lookup.raster(id, top) {
        Ok(r) => Some(TerrainModel::Raster(r)),
        Err(e) => {
            errs.push("#/terrain/id", e);
            None
        }
    }
}

fn parse_peaks(
    size: &[f64; 3],
    peaks: &[PeakDto],
    limits: &Limits,
    errs: &mut Errors,
) -> Option<TerrainModel> {
    let before = errs.len();
    for (k, s) in size.iter().enumerate() {
        errs.finite_in(
            &format!("#/terrain/size/{k}"),
            *s,
            1e-3,
            1e7,
            &format!("size[{k}]"),
        );
    }
    if peaks.is_empty() {
        errs.push(
            "#/terrain/peaks",
            "peaks must not be empty (give at least one peak; height 0 for flat ground)",
        );
    }
    if peaks.len() as u64 > limits.max_peaks {
        errs.limit(
            "#/terrain/peaks",
            format!(
                "{} peaks exceed the limit max_peaks = {}",
                peaks.len(),
                limits.max_peaks
            ),
        );
    }
    for (i, p) in peaks.iter().enumerate().take(limits.max_peaks as usize) {
        check_peak(&format!("#/terrain/peaks/{i}"), p, errs);
    }
    if errs.len() > before {
        return None;
    }
    let extent = Extent {
        x: size[0],
        y: size[1],
        z: size[2],
    };
    let peaks = peaks
        .iter()
        .map(|p| Peak {
            center: p.center,
            height: p.height,
            spread: p.spread,
        })
        .collect();
    Some(TerrainModel::Peaks(Peaks::new(extent, peaks)))
}

fn check_peak(b: &str, p: &PeakDto, errs: &mut Errors) {
    for k in 0..2 {
        let (c, s) = (format!("{b}/center/{k}"), format!("{b}/spread/{k}"));
        errs.finite_in(&c, p.center[k], -1e7, 1e7, &format!("center[{k}]"));
        errs.finite_in(&s, p.spread[k], 1e-3, 1e7, &format!("spread[{k}]"));
    }
    errs.finite_in(&format!("{b}/height"), p.height, 0.0, 1e7, "height");
}

fn parse_grid(
    cell: f64,
    top: f64,
    heights: &[Vec<f64>],
    limits: &Limits,
    errs: &mut Errors,
) -> Option<TerrainModel> {
    let before = errs.len();
    errs.finite_in("#/terrain/cell_size_m", cell, 1e-3, 1e5, "cell_size_m");
    errs.finite_in("#/terrain/max_altitude_m", top, 1e-3, 1e7, "max_altitude_m");
    let rows = heights.len();
    let cols = heights.first().map_or(0, |r| r.len());
    if rows < 2 || cols < 2 {
        errs.push(
            "#/terrain/heights",
            format!("heights must be at least 2 × 2, got {rows} × {cols}"),
        );
        return None;
    }
    if (rows as u64).saturating_mul(cols as u64) > limits.max_grid_cells {
        errs.limit(
            "#/terrain/heights",
            format!(
                "{rows} × {cols} = {} grid nodes exceed the limit max_grid_cells = {}",
                rows * cols,
                limits.max_grid_cells
            ),
        );
        return None;
    }
    let flat = flatten_rows(heights, cols, top, errs);
    if errs.len() > before {
        return None;
    }
    Some(TerrainModel::Grid(Grid::new(rows, cols, cell, top, flat)))
}

/// The heights row by row; names a ragged row, and at most 20 bad cells.
fn flatten_rows(heights: &[Vec<f64>], cols: usize, top: f64, errs: &mut Errors) -> Vec<f64> {
    let before = errs.len();
    let mut flat = Vec::with_capacity(heights.len() * cols);
    for (r, row) in heights.iter().enumerate() {
        if row.len() != cols {
            errs.push(
                format!("#/terrain/heights/{r}"),
                format!(
                    "row {r} has {} values; every row must have {cols} (ragged grid)",
                    row.len()
                ),
            );
            continue;
        }
        for (c, h) in row.iter().enumerate() {
            if !(h.is_finite() && *h >= -1e5 && *h <= top) && errs.len() < before + 20 {
                errs.push(
                    format!("#/terrain/heights/{r}/{c}"),
                    format!(
                        "height {h} must be finite and between -100000 and max_altitude_m = {top}"
                    ),
                );
            }
            flat.push(*h);
        }
    }
    flat
}
