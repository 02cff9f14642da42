//! Heightmap terrain: `rows × cols` heights, row-major, row 0 at y = 0 (south), column 0 at x = 0 (west),
//! `cell` metres apart, bilinear interpolation between nodes. Also the optimizer's fast height field.

use super::{Extent, Terrain};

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
        }
    }

    /// Samples `f` on a regular grid covering `extent` with about `cell` spacing (at most `max_nodes` per axis).
    pub fn sample(
        extent: Extent,
        cell: f64,
        max_nodes: usize,
        f: impl Fn(f64, f64) -> f64,
    ) -> Self {
        let n_for = |len: f64| ((len / cell).ceil() as usize + 1).clamp(2, max_nodes.max(2));
        let cols = n_for(extent.x);
        let rows = n_for(extent.y);
        // Square cells are required: use the finer of the two spacings.
        let dx = extent.x / (cols - 1) as f64;
        let dy = extent.y / (rows - 1) as f64;
        let d = dx.min(dy);
        let cols = (extent.x / d).ceil() as usize + 1;
        let rows = (extent.y / d).ceil() as usize + 1;
        let mut heights = Vec::with_capacity(rows * cols);
        for r in 0..rows {
            for c in 0..cols {
                heights.push(f(c as f64 * d, r as f64 * d));
            }
        }
        Self::new(rows, cols, d, extent.z, heights)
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
    /// The highest node of the grid.
    pub fn max_height(&self) -> f64 {
        self.heights
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    #[inline]
    fn at(&self, r: usize, c: usize) -> f64 {
        self.heights[r * self.cols + c]
    }

    /// Cell indices and fractions of a point, clamped into the grid.
    #[inline(always)]
    fn locate(&self, x: f64, y: f64) -> (usize, usize, f64, f64) {
        let gx = (x * self.inv_cell).max(0.0).min(self.gx_max);
        let gy = (y * self.inv_cell).max(0.0).min(self.gy_max);
        // Through i32 (one instruction each way; grids have fewer than 2^31 columns and rows), not usize,
        // whose saturating conversion from f64 costs ~18 instructions (measured with callgrind).
        let c = (gx as i32).min(self.cols as i32 - 2);
        let r = (gy as i32).min(self.rows as i32 - 2);
        (r as usize, c as usize, gx - c as f64, gy - r as f64)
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
        let i = r * self.cols + c;
        let h = &self.heights[i..i + self.cols + 2];
        let (h00, h01, h10, h11) = (h[0], h[1], h[self.cols], h[self.cols + 1]);
        let south = h00 + (h01 - h00) * fx;
        let north = h10 + (h11 - h10) * fx;
        south + (north - south) * fy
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
    fn extent_follows_from_shape_and_cell() {
        let e = ramp().extent();
        assert_eq!((e.x, e.y, e.z), (30.0, 20.0, 500.0));
    }
}
