//! Which segments of a set may meet: a uniform grid over their bounding box, each segment entered
//! in the cells its thickened self passes through (column by column, so a long diagonal takes
//! `O(length / cell)` cells, not its box's area). Two segments that come within `margin` of each
//! other share a cell; only such pairs are candidates.
//!
//! Users: the `.plan` fence offset (uavplan-outputs, `export/offset`: the crossings of the raw
//! offset ring, and the polygon's edges near a point) and ring validation ([`Grid::of_rings`]: a
//! coverage field's [`crate::coverage::Region::new`], the request's no-fly polygons), which find
//! with it the same first touching pair of edges as a loop over every pair.

use crate::airspace::P2;

/// Below this many pairs of segments, testing every pair is faster than building a [`Grid`] (a
/// ring of 32 edges, on this VM, costs about 5 µs either way).
pub const GRID_MIN_PAIRS: usize = 1024;

/// The cells of a grid of `nx × ny` squares of side `h` from `origin`, each segment's list of the
/// cells it was entered in (compressed rows: `start[c]..start[c + 1]` index `ids`).
pub struct Grid {
    start: Vec<usize>,
    ids: Vec<usize>,
    cells_of: Vec<Vec<usize>>,
    frame: Frame,
}

struct Frame {
    origin: P2,
    h: f64,
    nx: usize,
    ny: usize,
    margin: f64,
}

impl Frame {
    fn index(&self, v: f64, o: f64, n: usize) -> usize {
        (((v - o) / self.h).floor().max(0.0) as usize).min(n - 1)
    }

    /// Calls `f` with every cell the segment `a → b`, thickened by the margin, may touch.
    fn visit(&self, a: P2, b: P2, mut f: impl FnMut(usize)) {
        let m = self.margin;
        let (x0, x1) = (a[0].min(b[0]), a[0].max(b[0]));
        let (c0, c1) = (
            self.index(x0 - m, self.origin[0], self.nx),
            self.index(x1 + m, self.origin[0], self.nx),
        );
        let dx = b[0] - a[0];
        let y_at = |x: f64| {
            if dx.abs() <= 1e-300 {
                a[1]
            } else {
                a[1] + (x.clamp(x0, x1) - a[0]) * ((b[1] - a[1]) / dx)
            }
        };
        for c in c0..=c1 {
            let (xl, xr) = if c0 == c1 {
                (x0, x1)
            } else {
                let xl = self.origin[0] + c as f64 * self.h;
                (xl - m, xl + self.h + m)
            };
            let (ya, yb) = if dx.abs() <= 1e-300 {
                (a[1], b[1])
            } else {
                (y_at(xl), y_at(xr))
            };
            let r0 = self.index(ya.min(yb) - m, self.origin[1], self.ny);
            let r1 = self.index(ya.max(yb) + m, self.origin[1], self.ny);
            for r in r0..=r1 {
                f(r * self.nx + c);
            }
        }
    }
}

impl Grid {
    /// The grid of the segments `a → b` in `segs`, for pairs that come within `margin`.
    pub fn new(segs: &[(P2, P2)], margin: f64) -> Grid {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for &(a, b) in segs {
            for k in 0..2 {
                lo[k] = lo[k].min(a[k]).min(b[k]);
                hi[k] = hi[k].max(a[k]).max(b[k]);
            }
        }
        let m = segs.len().max(1) as f64;
        let (w, t) = ((hi[0] - lo[0]).max(0.0), (hi[1] - lo[1]).max(0.0));
        // about one cell per segment, never more cells along a side than segments
        let h = (w * t / m).sqrt().max(w.max(t) / m).max(margin).max(1e-300);
        let n = |e: f64| ((e + 2.0 * margin) / h).floor() as usize + 1;
        let frame = Frame {
            origin: [lo[0] - margin, lo[1] - margin],
            h,
            nx: n(w),
            ny: n(t),
            margin,
        };
        let mut cells_of: Vec<Vec<usize>> = Vec::with_capacity(segs.len());
        let mut count = vec![0usize; frame.nx * frame.ny + 1];
        for &(a, b) in segs {
            let mut cells = Vec::new();
            frame.visit(a, b, |c| cells.push(c));
            cells.dedup();
            cells.iter().for_each(|&c| count[c + 1] += 1);
            cells_of.push(cells);
        }
        for c in 1..count.len() {
            count[c] += count[c - 1];
        }
        let mut ids = vec![0; count[count.len() - 1]];
        let mut fill = count.clone();
        for (i, cells) in cells_of.iter().enumerate() {
            for &c in cells {
                ids[fill[c]] = i;
                fill[c] += 1;
            }
        }
        Grid {
            start: count,
            ids,
            cells_of,
            frame,
        }
    }

    /// The grid of the edges of the closed `rings`, numbered ring after ring (edge `k` of a ring of
    /// `n` vertices runs from its vertex `k` to vertex `(k + 1) % n`), for exact touch tests: the
    /// margin is 1e-9 of the largest |coordinate| (at least 1e-9), some ten million times the
    /// rounding of an orientation test on such coordinates. Edges that touch share a cell, so a
    /// touch test over the candidates finds what it finds over every pair. The one way it could
    /// not: a pair farther apart than the margin that the test calls touching by rounding alone,
    /// which needs four vertices within about one rounding unit of a common line (none among the
    /// validators' random test rings, nor in 2 million nearly collinear trials).
    pub fn of_rings(rings: &[&[P2]]) -> Grid {
        let mut segs = Vec::with_capacity(rings.iter().map(|r| r.len()).sum());
        let mut size = 1.0f64;
        for r in rings {
            for (k, &a) in r.iter().enumerate() {
                segs.push((a, r[(k + 1) % r.len()]));
                size = size.max(a[0].abs()).max(a[1].abs());
            }
        }
        Grid::new(&segs, 1e-9 * size)
    }

    /// The segments entered in the cell of the point `p` (every segment within the margin of `p`
    /// among them).
    pub fn at(&self, p: P2) -> &[usize] {
        let f = &self.frame;
        let c = f.index(p[1], f.origin[1], f.ny) * f.nx + f.index(p[0], f.origin[0], f.nx);
        &self.ids[self.start[c]..self.start[c + 1]]
    }

    /// The segments other than `i` that share a cell with it, ascending, each once.
    pub fn near(&self, i: usize, out: &mut Vec<usize>) {
        out.clear();
        for &c in &self.cells_of[i] {
            out.extend(
                self.ids[self.start[c]..self.start[c + 1]]
                    .iter()
                    .filter(|&&j| j != i),
            );
        }
        out.sort_unstable();
        out.dedup();
    }
}

/// The segment pairs a ring check tests: every pair, or those sharing a cell of a [`Grid`] (the
/// same first touching pair, in about linear time). [`Candidates::of_rings`] picks by size.
pub enum Candidates {
    /// Every pair of the `n` segments.
    Every(usize),
    /// The pairs that share a cell.
    Grid(Grid),
}

impl Candidates {
    /// For the edges of `rings` (numbered ring after ring, as [`Grid::of_rings`] does): every pair
    /// below [`GRID_MIN_PAIRS`] pairs of `pairs`, else a grid.
    pub fn of_rings(rings: &[&[P2]], pairs: usize) -> Self {
        if pairs < GRID_MIN_PAIRS {
            Self::every(rings)
        } else {
            Self::Grid(Grid::of_rings(rings))
        }
    }

    /// Every pair of the edges of `rings`.
    pub fn every(rings: &[&[P2]]) -> Self {
        Self::Every(rings.iter().map(|r| r.len()).sum())
    }

    /// The edges that may touch edge `i`, ascending, without `i`, into `out`.
    pub fn near(&self, i: usize, out: &mut Vec<usize>) {
        match self {
            Self::Every(n) => {
                out.clear();
                out.extend((0..*n).filter(|&j| j != i));
            }
            Self::Grid(g) => g.near(i, out),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed segments `a–b` and `c–d` come within `m` of each other (by sampling, finely).
    fn within(a: P2, b: P2, c: P2, d: P2, m: f64) -> bool {
        let k = 200;
        let at = |p: P2, q: P2, t: f64| [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])];
        (0..=k).any(|i| {
            (0..=k).any(|j| {
                let (x, y) = (at(a, b, i as f64 / k as f64), at(c, d, j as f64 / k as f64));
                (x[0] - y[0]).abs().max((x[1] - y[1]).abs()) < m
            })
        })
    }

    #[test]
    fn segments_that_come_within_the_margin_share_a_cell() {
        // a fan of long and short segments at every slope, vertical and horizontal ones included
        let mut segs = Vec::new();
        let mut s = 7u64;
        let mut r = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for k in 0..120 {
            let a = [100.0 * r(), 100.0 * r()];
            let len = if k % 3 == 0 { 80.0 } else { 3.0 };
            let b = match k % 5 {
                0 => [a[0], a[1] + len],
                1 => [a[0] + len, a[1]],
                _ => [a[0] + len * (r() - 0.5), a[1] + len * (r() - 0.5)],
            };
            segs.push((a, b));
        }
        let margin = 0.5;
        let grid = Grid::new(&segs, margin);
        let mut near = Vec::new();
        let mut pairs = 0;
        for i in 0..segs.len() {
            grid.near(i, &mut near);
            for j in (0..segs.len()).filter(|&j| j != i) {
                let (a, b) = segs[i];
                let (c, d) = segs[j];
                if within(a, b, c, d, margin) {
                    pairs += 1;
                    assert!(near.contains(&j), "{i} and {j} meet but share no cell");
                }
            }
        }
        assert!(pairs > 100, "{pairs}");
    }
}
