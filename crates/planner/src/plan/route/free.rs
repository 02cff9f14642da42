//! Free-space tests of the route lattice, and a per-lattice-cell bound of the terrain that answers
//! most segment tests without sampling them.
//!
//! [`TerrainBound`] holds, per horizontal lattice cell, a floor that lies above `clearance` plus every
//! height the bilinear field can return for a point of that cell. A segment whose lower end point
//! is at or above the floors of the cells it crosses passes the terrain test at every sample, so
//! [`FreeSpace::segment`] gives the same answer as sample by sample, bit for bit: the bound is
//! conservative by construction (padded by a grid node on each side, and by a relative slack far
//! above the rounding error of the interpolation and of the sample points).

use uavplan_core::airspace::Airspace;
use uavplan_core::geom::{dist, lerp};
use uavplan_core::terrain::{Extent, Grid, Terrain};

/// Relative slack that covers the rounding of an interpolated height or a segment sample
/// (a few units in the last place, ~1e-16 relative): far larger, so the bound never under-estimates.
const SLACK: f64 = 1e-9;

/// Grids with more nodes than this get no bound (raising it to 1024 × 1024 did not change the
/// robust suite's CPU time measurably; see docs/benchmarks.md, "Session 6: route stage").
const MAX_BOUND_NODES: usize = 512 * 512;

/// Free-space test of a segment on the fast field (and outside no-fly zones grown by a margin).
pub struct FreeSpace<'a> {
    field: &'a Grid,
    extent: Extent,
    clearance: f64,
    step: f64,
    zones: Option<(&'a Airspace, f64)>,
    bound: Option<&'a TerrainBound>,
}

impl<'a> FreeSpace<'a> {
    /// Free space `clearance` above `field` in `extent`, segment samples `step` metres apart.
    pub fn new(field: &'a Grid, extent: Extent, clearance: f64, step: f64) -> Self {
        Self {
            field,
            extent,
            clearance,
            step,
            zones: None,
            bound: None,
        }
    }
    /// The same free space, also `margin` metres clear of every zone of `airspace`.
    pub fn with_zones(mut self, airspace: &'a Airspace, margin: f64) -> Self {
        self.zones = (!airspace.is_empty()).then_some((airspace, margin));
        self
    }
    /// The same free space, answering segment tests from `bound` where it can (same answers).
    /// Panics when the bound was built for another clearance or field shape.
    pub fn with_bound(mut self, bound: Option<&'a TerrainBound>) -> Self {
        if let Some(t) = bound {
            assert!(
                t.clearance == self.clearance && t.grid == grid_shape(self.field),
                "terrain bound of another free space"
            );
        }
        self.bound = bound;
        self
    }
    /// True when the point is inside the box, `clearance` above the field and clear of the zones.
    #[inline(always)]
    pub fn point(&self, p: [f64; 3]) -> bool {
        self.extent.contains(p)
            && (self.bound.is_some_and(|t| t.above(p))
                || p[2] >= self.field.height(p[0], p[1]) + self.clearance)
            && (self.zones.is_none() || self.clear_of_zones(p))
    }
    #[inline(never)]
    fn clear_of_zones(&self, p: [f64; 3]) -> bool {
        self.zones
            .is_none_or(|(a, m)| a.zones.iter().all(|z| z.depth(p, m) <= 0.0))
    }
    /// `p` when it is free; otherwise (an end point nearer the ground than the lattice's clearance)
    /// the point straight above it at the free height, when that is inside the box and the climb
    /// to it is clear of the zones (climbing never brings the terrain nearer); else `None`.
    pub fn climb(&self, p: [f64; 3]) -> Option<[f64; 3]> {
        if self.point(p) {
            return Some(p);
        }
        let up = [
            p[0],
            p[1],
            p[2].max(self.field.height(p[0], p[1]) + self.clearance),
        ];
        let k = ((up[2] - p[2]) / self.step).ceil().max(1.0) as usize;
        let clear = self.zones.is_none()
            || (0..=k).all(|i| self.clear_of_zones(lerp(&p, &up, i as f64 / k as f64)));
        (clear && self.point(up)).then_some(up)
    }
    /// True when every sample of the segment is free.
    pub fn segment(&self, a: [f64; 3], b: [f64; 3]) -> bool {
        let k = (dist(&a, &b) / self.step).ceil().max(1.0) as usize;
        let sample = |i: usize| lerp(&a, &b, i as f64 / k as f64);
        if !self.bound.is_some_and(|t| t.clears(a, b)) {
            return (0..=k).all(|i| self.point(sample(i)));
        }
        // every sample clears the terrain: only the box and the zones are left to test
        if self.zones.is_none() && inside(self.extent, a, b) {
            return true;
        }
        (0..=k).all(|i| {
            let p = sample(i);
            self.extent.contains(p) && self.clear_of_zones(p)
        })
    }
}

/// True when every sample `lerp(a, b, t)`, `t ∈ [0, 1]`, lies in the box: a coordinate between two
/// non-negative end coordinates is non-negative (rounding is monotone), and equal end coordinates
/// are reproduced exactly; the upper side needs the slack.
fn inside(e: Extent, a: [f64; 3], b: [f64; 3]) -> bool {
    let axis = |lo: f64, hi: f64, top: f64| {
        let up = if lo == hi {
            hi
        } else {
            lo.max(hi) + SLACK * (1.0 + lo.abs() + hi.abs())
        };
        lo >= 0.0 && hi >= 0.0 && up <= top
    };
    axis(a[0], b[0], e.x) && axis(a[1], b[1], e.y) && axis(a[2], b[2], e.z)
}

fn grid_shape(g: &Grid) -> (usize, usize, u64) {
    (g.rows(), g.cols(), g.cell().to_bits())
}

/// Per horizontal lattice cell, a floor above which every point clears the field by `clearance`.
pub struct TerrainBound {
    clearance: f64,
    grid: (usize, usize, u64),
    /// Lattice spacing and number of cells along x and y.
    d: [f64; 2],
    cells: [usize; 2],
    /// How far a segment's box is shrunk before it is mapped to cells (a quarter of the smaller of
    /// grid cell and lattice cell: the one-node padding of every cell covers it).
    shrink: f64,
    /// `cells[0] × cells[1]` floors, row-major (x fastest).
    floor: Vec<f64>,
}

impl TerrainBound {
    /// The bound for a lattice of `cells` horizontal cells of size `d` over `field`, or `None` when
    /// the field is too large to read whole (see [`MAX_BOUND_NODES`]).
    pub fn new(field: &Grid, cells: [usize; 2], d: [f64; 2], clearance: f64) -> Option<Self> {
        let (rows, cols, cell) = (field.rows(), field.cols(), field.cell());
        if rows * cols > MAX_BOUND_NODES || cells.contains(&0) {
            return None;
        }
        // bilinear interpolation is a convex combination of a cell's four nodes (the slack covers
        // its rounding), so the nodes bound every height the field gives
        let h = field.nodes();
        let [lo, hi] = field.height_range();
        let big = lo.abs().max(hi.abs());
        let slack = SLACK * (1.0 + big);
        // the grid nodes whose patches a point of cell `i` (padded by one node) can use
        let nodes = |i: usize, d: f64, n: usize| {
            let lo = ((i as f64 * d / cell).floor() - 1.0).clamp(0.0, (n - 2) as f64) as usize;
            let hi = ((i + 1) as f64 * d / cell).floor() + 2.0;
            (lo, (hi.clamp((lo + 1) as f64, (n - 1) as f64)) as usize)
        };
        let xs: Vec<_> = (0..cells[0]).map(|i| nodes(i, d[0], cols)).collect();
        // per grid row, the maximum over each cell's columns; then over each cell's rows
        let row_max: Vec<f64> = (0..rows)
            .flat_map(|r| {
                let row = &h[r * cols..(r + 1) * cols];
                xs.iter()
                    .map(move |&(c0, c1)| row[c0..=c1].iter().fold(f64::MIN, |m, &v| m.max(v)))
            })
            .collect();
        let mut floor = Vec::with_capacity(cells[0] * cells[1]);
        for j in 0..cells[1] {
            let (r0, r1) = nodes(j, d[1], rows);
            for i in 0..cells[0] {
                let top = (r0..=r1).fold(f64::MIN, |m, r| m.max(row_max[r * cells[0] + i]));
                floor.push(top + slack + clearance);
            }
        }
        Some(Self {
            clearance,
            grid: grid_shape(field),
            d,
            cells,
            shrink: 0.25 * cell.min(d[0]).min(d[1]),
            floor,
        })
    }

    /// True when every sample of the segment `a`–`b` clears the field (its lower end point is
    /// above the floors of all cells its box touches).
    pub fn clears(&self, a: [f64; 3], b: [f64; 3]) -> bool {
        let z = a[2].min(b[2]) - SLACK * (1.0 + a[2].abs() + b[2].abs());
        let (i0, i1) = self.span(a[0], b[0], 0);
        let (j0, j1) = self.span(a[1], b[1], 1);
        (j0..=j1).all(|j| {
            let row = &self.floor[j * self.cells[0]..][..self.cells[0]];
            row[i0..=i1].iter().all(|&f| z >= f)
        })
    }

    /// True when the point (inside the box) clears the field: it is above its cell's floor.
    pub fn above(&self, p: [f64; 3]) -> bool {
        p[2] >= self.floor[self.cell(p[1], 1) * self.cells[0] + self.cell(p[0], 0)]
    }

    /// The cell along `axis` of coordinate `x` (clamped to the lattice; the cast truncates, which
    /// is the floor for `x ≥ 0` and saturates below zero, without a library call).
    #[inline(always)]
    fn cell(&self, x: f64, axis: usize) -> usize {
        ((x / self.d[axis]) as usize).min(self.cells[axis] - 1)
    }

    /// The cells along `axis` that the (shrunk) interval between `u` and `v` touches.
    fn span(&self, u: f64, v: f64, axis: usize) -> (usize, usize) {
        let lo = u.min(v) + self.shrink;
        let hi = (u.max(v) - self.shrink).max(lo);
        (self.cell(lo, axis), self.cell(hi, axis))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavplan_core::terrain::{Peak, Peaks};

    /// Random segments between lattice nodes and free points of a rugged field: with the bound
    /// the answers equal the sample-by-sample ones, and the bound answers many of them.
    #[test]
    fn segment_tests_with_the_terrain_bound_answer_like_sampling_every_point() {
        let e = Extent {
            x: 200.0,
            y: 150.0,
            z: 600.0,
        };
        let peaks = (0..12)
            .map(|k| Peak {
                center: [(k * 37 % 200) as f64, (k * 53 % 150) as f64],
                height: 80.0 + 35.0 * k as f64,
                spread: [6.0 + k as f64, 9.0],
            })
            .collect();
        let field = Peaks::new(e, peaks).fast_field();
        let (d, cells) = ([200.0 / 16.0, 150.0 / 12.0], [16, 12]);
        let bound = TerrainBound::new(&field, cells, d, 3.0).expect("a small field");
        let plain = FreeSpace::new(&field, e, 3.0, 1.5);
        let fast = FreeSpace::new(&field, e, 3.0, 1.5).with_bound(Some(&bound));
        let mut s = 0x2545_F491_4F6C_DD1Du64;
        let mut next = |top: f64| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * top
        };
        let node = |i: f64, j: f64, k: f64| [i.floor() * d[0], j.floor() * d[1], k.floor() * 40.0];
        let (mut agree, mut by_bound) = (0, 0);
        for _ in 0..4000 {
            let a = node(next(17.0), next(13.0), next(16.0));
            let b = if next(1.0) < 0.5 {
                let step = [next(3.0), next(3.0), next(3.0)].map(|u| u.floor() - 1.0);
                let unit = |x: f64, k: usize| (x + step[k]).max(0.0);
                node(
                    unit(a[0] / d[0], 0),
                    unit(a[1] / d[1], 1),
                    unit(a[2] / 40.0, 2),
                )
            } else {
                [next(e.x), next(e.y), next(e.z)]
            };
            assert_eq!(fast.segment(a, b), plain.segment(a, b), "{a:?} {b:?}");
            agree += 1;
            by_bound += usize::from(bound.clears(a, b));
        }
        assert!(by_bound > agree / 4, "{by_bound} of {agree}");
    }

    #[test]
    fn a_segment_grazing_a_peak_is_not_cleared_by_the_bound() {
        let (_, field) = super::super::tests::one_peak([10.0, 10.0]);
        let bound = TerrainBound::new(&field, [10, 10], [10.0, 10.0], 0.0).expect("small");
        let at_peak = field.height(50.0, 50.0);
        let low = [40.0, 50.0, at_peak - 1e-6];
        assert!(!bound.clears(low, [60.0, 50.0, at_peak + 50.0]));
        let high = field.height_range()[1] + 1.0;
        assert!(bound.clears([40.0, 50.0, high], [60.0, 50.0, high + 50.0]));
    }
}
