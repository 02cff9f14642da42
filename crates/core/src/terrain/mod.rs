//! Terrain models behind one trait: the paper's peaks (Eq. 1), a heightmap grid and a DEM raster.
//!
//! Every terrain lives on the box `[0, X] × [0, Y] × [0, Z]` ([`Extent`]). Two kinds of height query:
//! - [`Terrain::height`] is exact: the verifier ([`crate::verify`]) judges returned paths with it;
//! - [`Terrain::fast_field`] returns a [`Grid`] (bilinear heightmap) used by the optimizer's hot path.
//!   For a `grid` terrain it is the terrain itself; for `peaks` it is a per-job precomputed sampling.
//!
//! Imports: geom only.

mod grid;
mod peaks;
pub mod raster;
mod tiles;

use std::sync::Arc;

pub use grid::{Grid, Located};
pub use peaks::{Peak, Peaks};
pub use raster::Raster;
pub use tiles::Tiles;

/// The planning box `[0, x] × [0, y] × [0, z]` in metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extent {
    /// East extent.
    pub x: f64,
    /// North extent.
    pub y: f64,
    /// Altitude ceiling of the box.
    pub z: f64,
}

impl Extent {
    /// True when the point lies in the closed box.
    pub fn contains(&self, p: [f64; 3]) -> bool {
        (0.0..=self.x).contains(&p[0])
            && (0.0..=self.y).contains(&p[1])
            && (0.0..=self.z).contains(&p[2])
    }
    /// Length of the box diagonal.
    pub fn diagonal(&self) -> f64 {
        (self.x * self.x + self.y * self.y + self.z * self.z).sqrt()
    }
}

/// A terrain surface `h(x, y)` over a box.
pub trait Terrain: Send + Sync {
    /// The box the terrain is defined on.
    fn extent(&self) -> Extent;
    /// Exact terrain height at `(x, y)`; points outside the box are clamped onto its edge.
    fn height(&self, x: f64, y: f64) -> f64;
    /// An upper bound of `|∇h|` over the rectangle `[x0, x1] × [y0, y1]` (`x0 <= x1`, `y0 <= y1`).
    /// The verifier uses it as a local Lipschitz constant, so it must never under-estimate.
    fn slope_bound(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> f64;
    /// A bilinear heightmap approximating the terrain, for the optimizer's hot path.
    fn fast_field(&self) -> Grid;
    /// The horizontal size of the smallest terrain feature (narrowest peak spread, or grid cell): sets
    /// how densely the cost function samples a path.
    fn feature_scale(&self) -> f64;
    /// Where a local segment `a → b` first passes over ground without data (nodata in a DEM), as the
    /// fraction along it; such ground is not flyable. None: every point has data (all analytic terrains).
    fn nodata_along(&self, _a: [f64; 2], _b: [f64; 2]) -> Option<f64> {
        None
    }
}

/// The terrain of a request: one of the supported kinds.
#[derive(Clone, Debug)]
pub enum TerrainModel {
    /// Sum of Gaussian peaks (paper Eq. 1).
    Peaks(Peaks),
    /// Heightmap with bilinear interpolation.
    Grid(Grid),
    /// A DEM file's raster (shared: it can be large).
    Raster(Arc<Raster>),
}

impl TerrainModel {
    /// [`Terrain::fast_field`], shared: a raster's field is built once and not copied per plan.
    pub fn shared_fast_field(&self) -> Arc<Grid> {
        match self {
            Self::Raster(t) => t.shared_fast_field(),
            _ => Arc::new(self.fast_field()),
        }
    }
}

impl Terrain for TerrainModel {
    fn extent(&self) -> Extent {
        match self {
            Self::Peaks(t) => t.extent(),
            Self::Grid(t) => t.extent(),
            Self::Raster(t) => t.extent(),
        }
    }
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        match self {
            Self::Peaks(t) => t.height(x, y),
            Self::Grid(t) => t.height(x, y),
            Self::Raster(t) => t.height(x, y),
        }
    }
    fn slope_bound(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> f64 {
        match self {
            Self::Peaks(t) => t.slope_bound(x0, y0, x1, y1),
            Self::Grid(t) => t.slope_bound(x0, y0, x1, y1),
            Self::Raster(t) => t.slope_bound(x0, y0, x1, y1),
        }
    }
    fn fast_field(&self) -> Grid {
        match self {
            Self::Peaks(t) => t.fast_field(),
            Self::Grid(t) => t.fast_field(),
            Self::Raster(t) => t.fast_field(),
        }
    }
    fn feature_scale(&self) -> f64 {
        match self {
            Self::Peaks(t) => t.feature_scale(),
            Self::Grid(t) => t.feature_scale(),
            Self::Raster(t) => t.feature_scale(),
        }
    }
    fn nodata_along(&self, a: [f64; 2], b: [f64; 2]) -> Option<f64> {
        match self {
            Self::Raster(t) => t.nodata_along(a, b),
            _ => None,
        }
    }
}
