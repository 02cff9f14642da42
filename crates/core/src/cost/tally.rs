//! The running sums of one evaluation of [`super::PathProblem::terms`] and the block of curve
//! samples they are summed over.

/// Curve samples evaluated per block of [`super::PathProblem::terms`] (a stack buffer; any count
/// works).
pub(super) const BLOCK: usize = 64;

/// A block of curve samples by coordinate: `pts[k][i]` is coordinate `k` of sample `i` (the three
/// slices have the same length). One coordinate per array lets the loops run on two samples per
/// instruction.
pub(super) type Samples<'a> = [&'a [f64]; 3];

/// The samples of a block as points.
#[inline(always)]
pub(super) fn points(pts: Samples<'_>) -> impl Iterator<Item = [f64; 3]> + '_ {
    let [x, y, z] = pts;
    x.iter().zip(y).zip(z).map(|((&x, &y), &z)| [x, y, z])
}

/// Scratch of [`Tally::path`]: the length and the rise of each step of a block.
pub(super) struct Steps {
    step: [f64; BLOCK],
    rise: [f64; BLOCK],
}

impl Steps {
    pub const fn new() -> Self {
        Self {
            step: [0.0; BLOCK],
            rise: [0.0; BLOCK],
        }
    }
}

/// The running sums of one evaluation.
pub(super) struct Tally {
    pub length: f64,
    pub climb: f64,
    prev: [f64; 3],
    pub t_count: u32,
    pub t_depth: f64,
    pub b_count: u32,
    pub b_depth: f64,
    pub z_count: u32,
    pub z_depth: f64,
}

impl Tally {
    pub fn new(start: [f64; 3]) -> Self {
        Self {
            length: 0.0,
            climb: 0.0,
            prev: start,
            t_count: 0,
            t_depth: 0.0,
            b_count: 0,
            b_depth: 0.0,
            z_count: 0,
            z_depth: 0.0,
        }
    }

    /// Adds the polyline through `pts` (from the previous point) to the length and the climb:
    /// first every step's length `√(dx² + dy² + dz²)` and rise `max(dz, 0)` (independent, two
    /// samples per instruction), then their sums in order (the same sums as one step at a time).
    #[inline(never)]
    pub fn path(&mut self, pts: Samples<'_>, steps: &mut Steps) {
        let [x, y, z] = pts;
        let n = x.len();
        let Steps { step, rise } = steps;
        let p = self.prev;
        (step[0], rise[0]) = step_from(p, [x[0], y[0], z[0]]);
        let m = n - 1;
        let (step_rest, rise_rest) = (&mut step[1..n], &mut rise[1..n]);
        let (xa, ya, za) = (&x[..m], &y[..m], &z[..m]);
        let (xb, yb, zb) = (&x[1..n], &y[1..n], &z[1..n]);
        for i in 0..m {
            (step_rest[i], rise_rest[i]) = step_from([xa[i], ya[i], za[i]], [xb[i], yb[i], zb[i]]);
        }
        // two sums, not one loop of both: each then adds from memory (one instruction a step),
        // where the joint loop packs the pair into a vector first (three)
        self.length = step[..n].iter().fold(self.length, |sum, s| sum + s);
        self.climb = rise[..n].iter().fold(self.climb, |sum, r| sum + r);
        self.prev = [x[m], y[m], z[m]];
    }
}

/// The length and the rise of the step `a → b` (`crate::geom::dist`'s sum, and `max(dz, 0)`).
#[inline(always)]
fn step_from(a: [f64; 3], b: [f64; 3]) -> (f64, f64) {
    let (dx, dy, dz) = (b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    let rise = if dz > 0.0 { dz } else { 0.0 };
    ((dx * dx + dy * dy + dz * dz).sqrt(), rise)
}
