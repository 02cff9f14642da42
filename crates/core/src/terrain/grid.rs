//! Heightmap terrain: `rows × cols` heights, row-major, row 0 at y = 0 (south), column 0 at x = 0 (west),
//! `cell` metres apart, bilinear interpolation between nodes. Also the optimizer's fast height field.

use super::tiles::Tiles;
use super::{Extent, Terrain};
use std::sync::OnceLock;

/// A validated heightmap (at least 2 × 2 nodes, finite heights, positive cell size).
#[derive(Clone, Debug)]
pub struct Grid {
    rows: usize,
    cols: usize,
    cell: f64,
    inv_cell: f64,
    /// `cols − 1`, `rows − 1` as reals (the clamp limits of a query, in cells).
    gx_max: f64,
    gy_max: f64,
    ceiling: f64,
    heights: Vec<f64>,
    /// [`Grid::height_range`], computed on first use (a raster's shared field computes it once).
    range: OnceLock<[f64; 2]>,
    /// [`Grid::tiles`], built on first use.
    tiles: OnceLock<Tiles>,
}

impl Grid {
    /// Builds a grid. Callers (the request parser) have checked shape, finiteness and ranges;
    /// this asserts the invariants the interpolation relies on.
    pub fn new(rows: usize, cols: usize, cell: f64, ceiling: f64, heights: Vec<f64>) -> Self {
        assert!(
            rows >= 2 && cols >= 2 && heights.len() == rows * cols,
            "grid shape"
        );
        assert!(
            cell > 0.0 && cell.is_finite() && ceiling.is_finite(),
            "grid cell/ceiling"
        );
        Self {
            rows,
            cols,
            cell,
            inv_cell: 1.0 / cell,
            gx_max: (cols - 1) as f64,
            gy_max: (rows - 1) as f64,
            ceiling,
            heights,
            range: OnceLock::new(),
            tiles: OnceLock::new(),
        }
    }

    /// Samples `f` on a regular grid covering `extent` with about `cell` spacing (at most `max_nodes` per axis).
    pub fn sample(
        extent: Extent,
        cell: f64,
        max_nodes: usize,
        f: impl Fn(f64, f64) -> f64,
    ) -> Self {
        let (rows, cols, d) = Self::lattice(extent, cell, max_nodes);
        let mut heights = Vec::with_capacity(rows * cols);
        for r in 0..rows {
            for c in 0..cols {
                heights.push(f(c as f64 * d, r as f64 * d));
            }
        }
        Self::new(rows, cols, d, extent.z, heights)
    }

    /// The `(rows, cols, spacing)` of [`Grid::sample`]'s lattice: square cells of about `cell`
    /// metres covering `extent`, at most `max_nodes` per axis before squaring.
    pub fn lattice(extent: Extent, cell: f64, max_nodes: usize) -> (usize, usize, f64) {
        let n_for = |len: f64| ((len / cell).ceil() as usize + 1).clamp(2, max_nodes.max(2));
        let cols = n_for(extent.x);
        let rows = n_for(extent.y);
        // Square cells are required: use the finer of the two spacings.
        let dx = extent.x / (cols - 1) as f64;
        let dy = extent.y / (rows - 1) as f64;
        let d = dx.min(dy);
        let cols = (extent.x / d).ceil() as usize + 1;
        let rows = (extent.y / d).ceil() as usize + 1;
        (rows, cols, d)
    }

    /// The same heights with node spacing `cell` (metres).
    pub fn rescale(&mut self, cell: f64) {
        assert!(cell > 0.0 && cell.is_finite(), "grid cell");
        self.cell = cell;
        self.inv_cell = 1.0 / cell;
    }

    /// Number of rows (y direction).
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Number of columns (x direction).
    pub fn cols(&self) -> usize {
        self.cols
    }
    /// Node spacing in metres.
    pub fn cell(&self) -> f64 {
        self.cell
    }
    /// The node heights, row by row (`rows × cols`; node `(r, c)` at `(c·cell, r·cell)`): every
    /// interpolated height of a cell lies between its four nodes.
    pub fn nodes(&self) -> &[f64] {
        &self.heights
    }

    /// The lowest and the highest node of the grid (computed once, on first use): every
    /// interpolated height lies between them.
    pub fn height_range(&self) -> [f64; 2] {
        *self.range.get_or_init(|| {
            // four independent lanes of `if`-comparisons (min/max instructions, vectorised): a
            // raster's 4 M nodes take ≈ 20 M instructions instead of ≈ 100 M
            let (mut lo, mut hi) = ([f64::INFINITY; 4], [f64::NEG_INFINITY; 4]);
            let chunks = self.heights.chunks_exact(4);
            let rest = chunks.remainder();
            for c in chunks.chain(std::iter::once(rest)) {
                for (k, &h) in c.iter().enumerate() {
                    lo[k] = if h < lo[k] { h } else { lo[k] };
                    hi[k] = if h > hi[k] { h } else { hi[k] };
                }
            }
            let lo = lo.iter().fold(f64::INFINITY, |m, &h| m.min(h));
            [lo, hi.iter().fold(f64::NEG_INFINITY, |m, &h| m.max(h))]
        })
    }

    /// The lowest and highest node of every 8 × 8-cell tile (built once, on first use): the
    /// height [`Grid::interpolate`] gives in cell `(r, c)` lies in `tiles().range(r, c)`.
    pub fn tiles(&self) -> &Tiles {
        self.tiles
            .get_or_init(|| Tiles::new(self.rows, self.cols, &self.heights))
    }

    #[inline]
    fn at(&self, r: usize, c: usize) -> f64 {
        self.heights[r * self.cols + c]
    }

    /// Cell indices (row, column) and fractions (x, y) of a point, clamped into the grid.
    #[inline(always)]
    pub fn locate(&self, x: f64, y: f64) -> (usize, usize, f64, f64) {
        let ([gx, gy], [cf, rf]) = self.cell_of(x, y);
        (index_of(rf), index_of(cf), gx - cf, gy - rf)
    }

    /// A point's clamped grid coordinates `[gx, gy]` and its cell's column and row as reals.
    #[inline(always)]
    fn cell_of(&self, x: f64, y: f64) -> ([f64; 2], [f64; 2]) {
        // `if` rather than f64::max/min: one instruction each, and NaN ends at the lower edge.
        let clamp = |g: f64, max: f64| {
            let g = if g > 0.0 { g } else { 0.0 };
            if g < max {
                g
            } else {
                max
            }
        };
        let gx = clamp(x * self.inv_cell, self.gx_max);
        let gy = clamp(y * self.inv_cell, self.gy_max);
        let cf = floor_at_most(gx, self.gx_max - 1.0);
        let rf = floor_at_most(gy, self.gy_max - 1.0);
        ([gx, gy], [cf, rf])
    }
}

/// Where [`Grid::locate_all`] writes, per point: the index of its cell's south-west node in
/// [`Grid::nodes`] (for [`Grid::interpolate_at`]), the index of its tile (for [`Tiles::range_at`])
/// and its fractions in x and in y. The four slices are at least as long as the points.
pub struct Located<'a> {
    /// Flat index of the cell's south-west node.
    pub nodes: &'a mut [usize],
    /// Row-major index of the cell's tile.
    pub tiles: &'a mut [usize],
    /// Fraction along x within the cell.
    pub fx: &'a mut [f64],
    /// Fraction along y within the cell.
    pub fy: &'a mut [f64],
}

impl Grid {
    /// [`Grid::locate`] of every point `(xs[i], ys[i])`, as flat node and tile indices: the same
    /// arithmetic, written as one loop over the points so that it runs on several points per
    /// instruction. The indices are computed in floating point (whole numbers below 2^52, so
    /// exact), as vector integer multiplies are missing; the cost function's terrain loop then
    /// reads them without index arithmetic of its own.
    #[inline(always)]
    pub fn locate_all(&self, tiles: &Tiles, xs: &[f64], ys: &[f64], out: Located<'_>) {
        let n = xs.len();
        let ys = &ys[..n];
        let (nodes, tile, fx, fy) = (
            &mut out.nodes[..n],
            &mut out.tiles[..n],
            &mut out.fx[..n],
            &mut out.fy[..n],
        );
        let (cols, tile_cols) = (self.cols as f64, tiles.columns() as f64);
        for i in 0..n {
            let ([gx, gy], [cf, rf]) = self.cell_of(xs[i], ys[i]);
            nodes[i] = index_of(rf * cols + cf);
            let side = Tiles::INV_SIDE;
            tile[i] = index_of(floor(rf * side) * tile_cols + floor(cf * side));
            fx[i] = gx - cf;
            fy[i] = gy - rf;
        }
    }

    /// The bilinear height in the cell whose south-west node is `nodes()[i]`, at fractions `(fx, fy)`.
    #[inline(always)]
    pub fn interpolate_at(&self, i: usize, fx: f64, fy: f64) -> f64 {
        let j = i + self.cols;
        // two 2-element slices: two bounds checks instead of four
        let (s, n) = (&self.heights[i..i + 2], &self.heights[j..j + 2]);
        let (h00, h01, h10, h11) = (s[0], s[1], n[0], n[1]);
        let south = h00 + (h01 - h00) * fx;
        let north = h10 + (h11 - h10) * fx;
        south + (north - south) * fy
    }

    /// The bilinear height in cell `(r, c)` at fractions `(fx, fy)` (as [`Grid::locate`] gives them).
    #[inline(always)]
    pub fn interpolate(&self, r: usize, c: usize, fx: f64, fy: f64) -> f64 {
        self.interpolate_at(r * self.cols + c, fx, fy)
    }
}

/// 2^52: adding it to a real in `[0, 2^52)` rounds that real to an integer in the low mantissa bits.
const TWO_52: f64 = 4_503_599_627_370_496.0;

/// `min(⌊g⌋, max)` for `0 ≤ g < 2^31` (and `max` a whole number).
#[inline(always)]
fn floor_at_most(g: f64, max: f64) -> f64 {
    let f = floor(g);
    if f < max {
        f
    } else {
        max
    }
}

/// `⌊g⌋` for `0 ≤ g < 2^31`. With SSE4.1 `floor` is one rounding instruction; without, a libm
/// call, so the 2^52 trick (the same value: both are exact).
#[inline(always)]
fn floor(g: f64) -> f64 {
    if cfg!(target_feature = "sse4.1") {
        g.floor()
    } else {
        floor_by_rounding(g)
    }
}

/// A whole number `0 ≤ f < 2^52` as an index. The float-to-integer cast saturates (about ten
/// instructions with its checks); this is two, exact.
#[inline(always)]
fn index_of(f: f64) -> usize {
    (f + TWO_52).to_bits().wrapping_sub(TWO_52.to_bits()) as usize
}

/// `⌊g⌋` for `0 ≤ g < 2^52`: `g` rounded to an integer by adding and subtracting 2^52, less one
/// where that rounded up.
#[inline(always)]
fn floor_by_rounding(g: f64) -> f64 {
    let r = (g + TWO_52) - TWO_52;
    if r > g {
        r - 1.0
    } else {
        r
    }
}

impl Grid {
    /// Calls `f(max |x-difference|, max |y-difference|)` for every cell the rectangle touches
    /// (differences between neighbouring nodes, in height units per cell).
    fn for_cells(&self, x0: f64, y0: f64, x1: f64, y1: f64, mut f: impl FnMut(f64, f64)) {
        let (r0, c0, _, _) = self.locate(x0, y0);
        let (r1, c1, _, _) = self.locate(x1, y1);
        for r in r0..=r1 {
            for c in c0..=c1 {
                let gx = (self.at(r, c + 1) - self.at(r, c))
                    .abs()
                    .max((self.at(r + 1, c + 1) - self.at(r + 1, c)).abs());
                let gy = (self.at(r + 1, c) - self.at(r, c))
                    .abs()
                    .max((self.at(r + 1, c + 1) - self.at(r, c + 1)).abs());
                f(gx, gy);
            }
        }
    }

    /// The largest node-to-node height difference along x and along y over the cells the rectangle
    /// `[x0, x1] × [y0, y1]` touches: `|∂h/∂x| ≤ .0 / cell` and `|∂h/∂y| ≤ .1 / cell` there.
    pub fn max_differences(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> (f64, f64) {
        let (mut mx, mut my) = (0.0f64, 0.0f64);
        self.for_cells(x0, y0, x1, y1, |gx, gy| {
            mx = mx.max(gx);
            my = my.max(gy);
        });
        (mx, my)
    }
}

impl Terrain for Grid {
    fn extent(&self) -> Extent {
        Extent {
            x: (self.cols - 1) as f64 * self.cell,
            y: (self.rows - 1) as f64 * self.cell,
            z: self.ceiling,
        }
    }

    #[inline(always)]
    fn height(&self, x: f64, y: f64) -> f64 {
        let (r, c, fx, fy) = self.locate(x, y);
        self.interpolate(r, c, fx, fy)
    }

    /// Inside a bilinear cell `|∂h/∂x|` is at most the larger x-difference of its two rows (likewise y),
    /// so the maximum over the touched cells of `hypot(max dx, max dy) / cell` bounds the slope.
    fn slope_bound(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> f64 {
        let mut best: f64 = 0.0;
        self.for_cells(x0, y0, x1, y1, |gx, gy| best = best.max(gx.hypot(gy)));
        best * self.inv_cell
    }

    fn fast_field(&self) -> Grid {
        self.clone()
    }
    fn feature_scale(&self) -> f64 {
        self.cell
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp() -> Grid {
        // h = 2x + 3y on a 3 x 4 grid with 10 m cells.
        let (rows, cols, cell) = (3, 4, 10.0);
        let h = (0..rows)
            .flat_map(|r| (0..cols).map(move |c| 2.0 * c as f64 * cell + 3.0 * r as f64 * cell))
            .collect();
        Grid::new(rows, cols, cell, 500.0, h)
    }

    #[test]
    fn bilinear_interpolation_reproduces_a_plane_exactly() {
        let g = ramp();
        for &(x, y) in &[
            (0.0, 0.0),
            (5.0, 5.0),
            (29.9, 19.9),
            (12.5, 7.25),
            (30.0, 20.0),
        ] {
            assert!(
                (g.height(x, y) - (2.0 * x + 3.0 * y)).abs() < 1e-12,
                "at ({x},{y})"
            );
        }
    }

    #[test]
    fn bilinear_interpolation_of_a_saddle_matches_hand_computation() {
        // nodes 0,0 / 0,10 / 10,0 / 10,10 = 0, 4, 8, 20 -> at (2.5, 5): south 1, north 11, mid 6
        let g = Grid::new(2, 2, 10.0, 100.0, vec![0.0, 4.0, 8.0, 20.0]);
        assert!((g.height(2.5, 5.0) - 6.0).abs() < 1e-12);
    }

    #[test]
    fn queries_outside_the_grid_are_clamped_to_its_edge() {
        let g = ramp();
        assert_eq!(g.height(-5.0, -5.0), 0.0);
        assert_eq!(g.height(100.0, 100.0), g.height(30.0, 20.0));
    }

    #[test]
    fn slope_bound_of_a_plane_is_its_gradient_norm() {
        let g = ramp();
        let s = g.slope_bound(0.0, 0.0, 30.0, 20.0);
        assert!((s - 13f64.sqrt()).abs() < 1e-12, "{s}");
    }

    #[test]
    fn the_floor_of_a_cell_coordinate_is_exact_at_and_between_nodes() {
        // the locate trick must agree with truncation for every representable kind of coordinate
        let g = Grid::new(3, 1001, 1.0, 10.0, vec![0.0; 3003]);
        for &x in &[
            0.0,
            0.49,
            0.5,
            0.51,
            1.0,
            1.5,
            2.5,
            2.9999999999,
            3.0,
            998.5,
            998.9999,
            999.0,
        ] {
            let (_, c, fx, _) = g.locate(x, 0.0);
            assert_eq!((c, fx), (x as usize, x - (x as usize) as f64), "{x}");
        }
        let top = g.locate(1000.0, 2.0);
        assert_eq!((top.0, top.1, top.2, top.3), (1, 999, 1.0, 1.0));
        assert_eq!(g.locate(f64::NAN, -3.0), (0, 0, 0.0, 0.0));
        assert_eq!(
            g.locate(f64::INFINITY, f64::NEG_INFINITY),
            (0, 999, 1.0, 0.0)
        );
    }

    #[test]
    fn the_rounding_floor_equals_floor_so_both_builds_locate_alike() {
        // the portable build floors by rounding, the x86-64-v3 build by `f64::floor`
        let mut g = 0.0f64;
        for k in 0..200_000u64 {
            g = (g * 1.618_033_988_749 + 0.377) % 4096.0;
            for v in [
                g,
                g.floor(),
                k as f64,
                f64::from_bits(g.floor().to_bits().wrapping_sub(1)),
            ] {
                let v = v.max(0.0);
                assert_eq!(floor_by_rounding(v).to_bits(), v.floor().to_bits(), "{v}");
            }
        }
        let top = (1u64 << 31) as f64;
        for v in [0.0, 0.5, 1.0 - f64::EPSILON / 2.0, top - 0.5, top - 1.0] {
            assert_eq!(floor_by_rounding(v), v.floor(), "{v}");
        }
    }

    #[test]
    fn every_interpolated_height_lies_in_the_height_range() {
        let g = ramp();
        assert_eq!(g.height_range(), [0.0, 2.0 * 30.0 + 3.0 * 20.0]);
        // odd sizes exercise the remainder of the four-lane scan
        let odd = Grid::new(
            3,
            3,
            1.0,
            9.0,
            vec![4.0, -2.5, 7.0, 1.0, 0.0, 3.0, 2.0, 6.5, -1.0],
        );
        assert_eq!(odd.height_range(), [-2.5, 7.0]);
        for i in 0..50 {
            let h = g.height(i as f64 * 0.7 - 3.0, i as f64 * 0.45 - 1.0);
            assert!((0.0..=120.0).contains(&h));
        }
    }

    #[test]
    fn locating_all_points_gives_the_nodes_tiles_and_fractions_of_locating_each() {
        // 20 × 36 cells: partial tiles of 8 × 8 cells at the north and east edges
        let (rows, cols) = (21, 37);
        let h = (0..rows * cols)
            .map(|i| ((i * 7919) % 101) as f64)
            .collect();
        let g = Grid::new(rows, cols, 2.5, 100.0, h);
        let tiles = g.tiles();
        let (mut xs, mut ys): (Vec<f64>, Vec<f64>) = (0..200)
            .map(|i| (i as f64 * 0.487 - 5.0, (i * 37 % 200) as f64 * 0.29 - 3.0))
            .unzip();
        xs.extend([f64::NAN, f64::INFINITY, 90.0]);
        ys.extend([1e9, -0.0, 50.0]);
        let n = xs.len();
        let (mut nodes, mut tile) = (vec![0; n], vec![0; n]);
        let (mut fx, mut fy) = (vec![0.0; n], vec![0.0; n]);
        let out = Located {
            nodes: &mut nodes,
            tiles: &mut tile,
            fx: &mut fx,
            fy: &mut fy,
        };
        g.locate_all(tiles, &xs, &ys, out);
        for i in 0..n {
            let (r, c, ex, ey) = g.locate(xs[i], ys[i]);
            assert_eq!(nodes[i], r * cols + c, "point {i}");
            assert_eq!(tile[i], (r / 8) * tiles.columns() + c / 8, "point {i}");
            assert_eq!(
                (fx[i].to_bits(), fy[i].to_bits()),
                (ex.to_bits(), ey.to_bits())
            );
            let at = g.interpolate_at(nodes[i], fx[i], fy[i]);
            assert_eq!(at.to_bits(), g.height(xs[i], ys[i]).to_bits(), "point {i}");
        }
    }

    #[test]
    fn extent_follows_from_shape_and_cell() {
        let e = ramp().extent();
        assert_eq!((e.x, e.y, e.z), (30.0, 20.0, 500.0));
    }
}
