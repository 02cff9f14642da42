//! The path: its decision vector and the curve it defines.
//!
//! Decision vector (block layout, as in the reference MATLAB templates): `[x_1..x_n, y_1..y_n, z_1..z_n]`
//! for `n` intermediate control points; the control polygon is `[start, P_1..P_n, goal]` and the flown
//! curve its clamped cubic B-spline ([`bspline`]). Imports: geom, terrain (for bounds).

pub mod bspline;

use crate::terrain::Extent;

/// Most intermediate control points a path may have.
pub const MAX_CONTROL_POINTS: usize = 30;

/// Stack buffer holding a decoded control polygon (start, intermediates, goal).
pub type Polygon = [[f64; 3]; MAX_CONTROL_POINTS + 2];

/// Maps decision vectors to control polygons for one start/goal pair.
#[derive(Clone, Copy, Debug)]
pub struct PathCodec {
    n: usize,
    start: [f64; 3],
    goal: [f64; 3],
}

impl PathCodec {
    /// A codec for `n ∈ 1..=MAX_CONTROL_POINTS` intermediate control points.
    pub fn new(n: usize, start: [f64; 3], goal: [f64; 3]) -> Self {
        assert!((1..=MAX_CONTROL_POINTS).contains(&n), "control point count");
        Self { n, start, goal }
    }
    /// Intermediate control points.
    pub fn n(&self) -> usize {
        self.n
    }
    /// Control polygon size `n + 2`.
    pub fn m(&self) -> usize {
        self.n + 2
    }
    /// Decision-vector dimension `3n`.
    pub fn dim(&self) -> usize {
        3 * self.n
    }
    /// Lower and upper bounds of the decision vector: the box.
    pub fn bounds(&self, e: &Extent) -> (Vec<f64>, Vec<f64>) {
        let n = self.n;
        let lo = vec![0.0; 3 * n];
        let mut hi = Vec::with_capacity(3 * n);
        hi.extend(std::iter::repeat_n(e.x, n));
        hi.extend(std::iter::repeat_n(e.y, n));
        hi.extend(std::iter::repeat_n(e.z, n));
        (lo, hi)
    }
    /// Writes the control polygon of `x` into `out[..m()]` and returns that slice.
    #[inline]
    pub fn decode<'a>(&self, x: &[f64], out: &'a mut Polygon) -> &'a [[f64; 3]] {
        let n = self.n;
        out[0] = self.start;
        for i in 0..n {
            out[i + 1] = [x[i], x[n + i], x[2 * n + i]];
        }
        out[n + 1] = self.goal;
        &out[..n + 2]
    }
    /// The control polygon of `x` as a vector (not for hot paths).
    pub fn polygon(&self, x: &[f64]) -> Vec<[f64; 3]> {
        let mut buf = [[0.0; 3]; MAX_CONTROL_POINTS + 2];
        self.decode(x, &mut buf).to_vec()
    }
    /// The decision vector of intermediate control points `cps` (`cps.len() == n`).
    pub fn encode(&self, cps: &[[f64; 3]]) -> Vec<f64> {
        assert_eq!(cps.len(), self.n);
        let mut x = vec![0.0; 3 * self.n];
        for (i, c) in cps.iter().enumerate() {
            x[i] = c[0];
            x[self.n + i] = c[1];
            x[2 * self.n + i] = c[2];
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encode_then_decode_returns_the_control_polygon() {
        let c = PathCodec::new(2, [0.0, 0.0, 1.0], [9.0, 9.0, 2.0]);
        let x = c.encode(&[[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        assert_eq!(x, vec![1.0, 4.0, 2.0, 5.0, 3.0, 6.0]);
        assert_eq!(
            c.polygon(&x),
            vec![
                [0.0, 0.0, 1.0],
                [1.0, 2.0, 3.0],
                [4.0, 5.0, 6.0],
                [9.0, 9.0, 2.0]
            ]
        );
    }
}
