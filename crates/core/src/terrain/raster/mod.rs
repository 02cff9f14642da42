//! A DEM as terrain: the exact ground model of a raster, in the planning frame.
//!
//! Ground model: bilinear between pixel centres **in the raster's own CRS** (for a lat/lon DEM,
//! bilinear in longitude and latitude), heights as stored. A local point `(x, y)` is carried into the
//! raster CRS by the [`Frame`] (see [`crate::dem::crs`]), then interpolated on the raster's node lattice
//! by the existing [`Grid`] with unit cells (node (u, v): u east, v north). For a metric CRS the
//! carry is a shift, so the model is the grid itself, only scaled.
//!
//! Nodata: nodes without data are replaced by a wall (the box ceiling, or the highest valid height if
//! that is higher) so the interpolation stays finite and the optimizer keeps away; but no path may pass
//! over a cell that touches nodata at all, which [`Raster::nodata_along`] decides and the verifier
//! ([`crate::verify`]) and the mission check ([`crate::mission`]) ask.
//!
//! Slope bound (for the verifier): `|∂h/∂u| ≤ Du`, `|∂h/∂v| ≤ Dv` from the touched cells
//! ([`Grid::max_differences`]); with `J = ∂(u, v)/∂(x, y)`, `|∂h/∂x| ≤ Du·|J_ux| + Dv·|J_vx|` (likewise
//! y). For a metric CRS `J` is the constant `diag(1/dx, 1/dy)`. For a lat/lon CRS `J` varies smoothly:
//! its entries are bounded per tile of a 32 × 32 tiling of the box by the largest of 3 × 3 samples plus a
//! 2 % margin (the entries change by less than 1 % across a tile of a raster up to 6° wide).

mod place;
#[cfg(test)]
mod tests;

use std::sync::{Arc, OnceLock};

use super::{Extent, Grid, Terrain};
use crate::dem::{Dem, DemError, Frame, Projector};
use place::Lattice;
pub use place::Metadata;

/// Largest fast field sampled for a raster whose lattice is not square in the planning frame.
const FAST_FIELD_MAX_NODES: f64 = 4_194_304.0;
/// Tiles per axis of the Jacobian bound (lat/lon rasters).
const JAC_TILES: usize = 32;
/// Margin on the sampled Jacobian entries.
const JAC_MARGIN: f64 = 1.02;
/// Index-space step of the nodata walk (cells).
const WALK_STEP: f64 = 0.25;

/// A validated raster terrain (see the module docs).
#[derive(Debug)]
pub struct Raster {
    /// Heights on the node lattice with unit cells (u east, v north), nodata replaced by the wall.
    lattice_grid: Grid,
    lattice: Lattice,
    projector: Projector,
    extent: Extent,
    /// True when local (x, y) maps to lattice (x/dx, y/dy) (metric CRS).
    affine: bool,
    /// Per cell (row-major, (rows−1) × (cols−1)): does a corner lack data? None without nodata.
    blocked: Option<Vec<bool>>,
    /// Per Jacobian tile: max |∂u/∂x|, |∂u/∂y|, |∂v/∂x|, |∂v/∂y| (lat/lon rasters).
    jacobian: Vec<[f64; 4]>,
    metadata: Metadata,
    /// The fast field, built on first use and shared by every plan over this raster.
    fast: OnceLock<Arc<Grid>>,
}

impl Raster {
    /// Builds the terrain of `dem` under a box ceiling `ceiling_m` (the extent's z).
    pub fn new(dem: Dem, ceiling_m: f64) -> Result<Self, DemError> {
        if !ceiling_m.is_finite() {
            return Err(DemError::Raster(format!(
                "ceiling {ceiling_m} is not finite"
            )));
        }
        let lattice = Lattice::of(&dem);
        let (projector, ext) = place::place(dem.crs, &lattice)?;
        let metadata = place::metadata(&dem, &lattice, &projector, ext);
        let wall = ceiling_m.max(metadata.height_range_m[1]);
        let (heights, blocked) = lattice_heights(&dem, wall);
        let affine = !dem.crs.is_geographic();
        let mut r = Self {
            lattice_grid: Grid::new(lattice.rows, lattice.cols, 1.0, ceiling_m, heights),
            lattice,
            projector,
            extent: Extent {
                x: ext[0],
                y: ext[1],
                z: ceiling_m,
            },
            affine,
            blocked,
            jacobian: Vec::new(),
            metadata,
            fast: OnceLock::new(),
        };
        if !affine {
            r.jacobian = r.jacobian_tiles();
        }
        Ok(r)
    }

    /// The file's metadata and the planning frame.
    pub fn metadata(&self) -> &Metadata {
        &self.metadata
    }
    /// The planning frame.
    pub fn frame(&self) -> &Frame {
        self.projector.frame()
    }
    /// Conversions between local, raster-CRS and WGS 84 coordinates.
    pub fn projector(&self) -> &Projector {
        &self.projector
    }

    /// Lattice coordinates (u east, v north, in nodes) of local `(x, y)`.
    #[inline]
    fn lattice_of(&self, x: f64, y: f64) -> (f64, f64) {
        let l = &self.lattice;
        if self.affine {
            return (x / l.step[0], y / l.step[1]);
        }
        let p = self.projector.local_to_crs(x, y);
        self.lattice_of_crs(p[0], p[1])
    }

    #[inline]
    fn lattice_of_crs(&self, cx: f64, cy: f64) -> (f64, f64) {
        let l = &self.lattice;
        (
            (cx - l.west_south[0]) / l.step[0],
            (cy - l.west_south[1]) / l.step[1],
        )
    }

    /// The ground model at raster-CRS coordinates (degrees lon, lat for a lat/lon raster); None over
    /// a cell touching nodata or outside the pixel-centre hull.
    pub fn height_at_crs(&self, cx: f64, cy: f64) -> Option<f64> {
        let (u, v) = self.lattice_of_crs(cx, cy);
        let inside = (0.0..=(self.lattice.cols - 1) as f64).contains(&u)
            && (0.0..=(self.lattice.rows - 1) as f64).contains(&v);
        (inside && !self.blocked_around(u, u, v, v)).then(|| self.lattice_grid.height(u, v))
    }

    /// True when the local point lies over a cell that touches nodata.
    pub fn nodata_at(&self, x: f64, y: f64) -> bool {
        let (u, v) = self.lattice_of(x, y);
        self.blocked_around(u, u, v, v)
    }

    /// Walks the segment `a → b` (local) and returns the fraction along it of the first point over a
    /// cell touching nodata, if any. Conservative: consecutive walk points are at most a quarter cell
    /// apart and every cell in their bounding box counts, so a path may be refused within a quarter
    /// cell of nodata, never passed over it.
    pub fn nodata_along(&self, a: [f64; 2], b: [f64; 2]) -> Option<f64> {
        self.blocked.as_ref()?;
        let pa = self.lattice_of(a[0], a[1]);
        let pb = self.lattice_of(b[0], b[1]);
        let span = (pb.0 - pa.0).abs().max((pb.1 - pa.1).abs());
        let n = ((span / WALK_STEP).ceil() as usize).clamp(1, 1 << 24);
        let mut prev = pa;
        for k in 0..n {
            let s1 = (k + 1) as f64 / n as f64;
            let next = if self.affine {
                (pa.0 + s1 * (pb.0 - pa.0), pa.1 + s1 * (pb.1 - pa.1))
            } else {
                self.lattice_of(a[0] + s1 * (b[0] - a[0]), a[1] + s1 * (b[1] - a[1]))
            };
            let (u0, u1) = (prev.0.min(next.0), prev.0.max(next.0));
            let (v0, v1) = (prev.1.min(next.1), prev.1.max(next.1));
            if self.blocked_around(u0, u1, v0, v1) {
                return Some(k as f64 / n as f64);
            }
            prev = next;
        }
        None
    }

    /// Does any cell meeting the lattice rectangle `[u0, u1] × [v0, v1]` touch nodata? A point on a
    /// cell boundary meets the cells on both sides.
    fn blocked_around(&self, u0: f64, u1: f64, v0: f64, v1: f64) -> bool {
        let Some(mask) = &self.blocked else {
            return false;
        };
        let (nc, nr) = (self.lattice.cols - 1, self.lattice.rows - 1);
        let range = |lo: f64, hi: f64, n: usize| {
            let clamp = |t: f64| (t.max(0.0) as usize).min(n - 1);
            (clamp((lo - 1e-9).floor()), clamp((hi + 1e-9).floor()))
        };
        let (c0, c1) = range(u0, u1, nc);
        let (r0, r1) = range(v0, v1, nr);
        (r0..=r1).any(|r| (c0..=c1).any(|c| mask[r * nc + c]))
    }

    fn jacobian_at(&self, x: f64, y: f64) -> [f64; 4] {
        let h = 0.5;
        let (ux1, vx1) = self.lattice_of(x + h, y);
        let (ux0, vx0) = self.lattice_of(x - h, y);
        let (uy1, vy1) = self.lattice_of(x, y + h);
        let (uy0, vy0) = self.lattice_of(x, y - h);
        let d = 2.0 * h;
        [
            ((ux1 - ux0) / d).abs(),
            ((uy1 - uy0) / d).abs(),
            ((vx1 - vx0) / d).abs(),
            ((vy1 - vy0) / d).abs(),
        ]
    }

    fn jacobian_tiles(&self) -> Vec<[f64; 4]> {
        let (tx, ty) = (
            self.extent.x / JAC_TILES as f64,
            self.extent.y / JAC_TILES as f64,
        );
        let mut out = Vec::with_capacity(JAC_TILES * JAC_TILES);
        for j in 0..JAC_TILES {
            for i in 0..JAC_TILES {
                let mut m = [0.0f64; 4];
                for (a, b) in (0..9).map(|k| (k % 3, k / 3)) {
                    let x = (i as f64 + a as f64 / 2.0) * tx;
                    let y = (j as f64 + b as f64 / 2.0) * ty;
                    let s = self.jacobian_at(x, y);
                    (0..4).for_each(|q| m[q] = m[q].max(s[q] * JAC_MARGIN));
                }
                out.push(m);
            }
        }
        out
    }

    /// Largest Jacobian entries over the tiles the local rectangle meets.
    fn jacobian_bound(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> [f64; 4] {
        let tile =
            |t: f64, len: f64| ((t / len * JAC_TILES as f64).max(0.0) as usize).min(JAC_TILES - 1);
        let (i0, i1) = (tile(x0, self.extent.x), tile(x1, self.extent.x));
        let (j0, j1) = (tile(y0, self.extent.y), tile(y1, self.extent.y));
        let mut m = [0.0f64; 4];
        for j in j0..=j1 {
            for i in i0..=i1 {
                let t = self.jacobian[j * JAC_TILES + i];
                (0..4).for_each(|q| m[q] = m[q].max(t[q]));
            }
        }
        m
    }

    /// The fast field, shared (it is as large as the raster: no copy per plan).
    pub fn shared_fast_field(&self) -> Arc<Grid> {
        self.fast
            .get_or_init(|| Arc::new(self.build_fast_field()))
            .clone()
    }

    fn build_fast_field(&self) -> Grid {
        let [sx, sy] = self.metadata.cell_size_m;
        if self.affine && sx == sy {
            let mut g = self.lattice_grid.clone();
            g.rescale(sx);
            return g;
        }
        let e = self.extent;
        let cell = sx.min(sy).max((e.x * e.y / FAST_FIELD_MAX_NODES).sqrt());
        Grid::sample(e, cell, 1 << 15, |x, y| self.height(x, y))
    }
}

/// The heights on the (u east, v north) lattice with nodata replaced by `wall`, and the cell mask.
fn lattice_heights(dem: &Dem, wall: f64) -> (Vec<f64>, Option<Vec<bool>>) {
    let (rows, cols) = (dem.rows, dem.cols);
    let mut h = vec![0.0; rows * cols];
    let mut missing = vec![false; rows * cols];
    for j in 0..rows {
        let v = if dem.step[1] < 0.0 { rows - 1 - j } else { j };
        for i in 0..cols {
            let u = if dem.step[0] > 0.0 { i } else { cols - 1 - i };
            let z = dem.heights[j * cols + i];
            missing[v * cols + u] = z.is_nan();
            h[v * cols + u] = if z.is_nan() { wall } else { z };
        }
    }
    if dem.nodata_cells == 0 {
        return (h, None);
    }
    let (nc, nr) = (cols - 1, rows - 1);
    let mut mask = vec![false; nr * nc];
    for r in 0..nr {
        for c in 0..nc {
            let at = |rr: usize, cc: usize| missing[rr * cols + cc];
            mask[r * nc + c] = at(r, c) || at(r, c + 1) || at(r + 1, c) || at(r + 1, c + 1);
        }
    }
    (h, Some(mask))
}

impl Terrain for Raster {
    fn extent(&self) -> Extent {
        self.extent
    }

    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        let (u, v) = self.lattice_of(x, y);
        self.lattice_grid.height(u, v)
    }

    fn slope_bound(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> f64 {
        if self.affine {
            let (u0, v0) = self.lattice_of(x0, y0);
            let (u1, v1) = self.lattice_of(x1, y1);
            let (du, dv) = self.lattice_grid.max_differences(u0, v0, u1, v1);
            return (du / self.lattice.step[0]).hypot(dv / self.lattice.step[1]);
        }
        // the lattice image of the rectangle: bounding box of its corners, widened for the curvature
        let corners = [(x0, y0), (x1, y0), (x0, y1), (x1, y1)].map(|(x, y)| self.lattice_of(x, y));
        let pad = 0.05;
        let u0 = corners.iter().map(|c| c.0).fold(f64::INFINITY, f64::min) - pad;
        let u1 = corners
            .iter()
            .map(|c| c.0)
            .fold(f64::NEG_INFINITY, f64::max)
            + pad;
        let v0 = corners.iter().map(|c| c.1).fold(f64::INFINITY, f64::min) - pad;
        let v1 = corners
            .iter()
            .map(|c| c.1)
            .fold(f64::NEG_INFINITY, f64::max)
            + pad;
        let (du, dv) = self.lattice_grid.max_differences(u0, v0, u1, v1);
        let [ux, uy, vx, vy] = self.jacobian_bound(x0, y0, x1, y1);
        (du * ux + dv * vx).hypot(du * uy + dv * vy)
    }

    fn fast_field(&self) -> Grid {
        Grid::clone(&self.shared_fast_field())
    }

    fn feature_scale(&self) -> f64 {
        let [sx, sy] = self.metadata.cell_size_m;
        sx.min(sy)
    }

    fn nodata_along(&self, a: [f64; 2], b: [f64; 2]) -> Option<f64> {
        Raster::nodata_along(self, a, b)
    }
}
