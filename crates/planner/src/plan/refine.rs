//! Degree-preserving refinement of the path's cubic B-spline: the same curve with more control
//! points, so that a polish in the higher dimension can bend it where the coarse curve cannot.
//!
//! The codec's curve is the clamped cubic B-spline with uniformly spaced interior knots
//! ([`uavplan_core::path::bspline`]); for `m` control points it has `s = m − 3` knot spans. Inserting the
//! knots `j / (k·s)` (Boehm's algorithm, Piegl & Tiller, *The NURBS Book*, algorithm A5.1, one knot
//! at a time) splits every span into `k` and gives the uniform knot vector of `k·s + 3` control
//! points, so the refined polygon is again a polygon of the codec, with `k·s + 1` intermediate points.

use uavplan_core::path::bspline::{degree_for, DEGREE};

/// Intermediate control points after refining `n` of them by `factor`: `factor · (n − 1) + 1`
/// (None when the curve is not cubic, `n < 2`, or `factor < 2`).
pub fn refined_count(n: usize, factor: usize) -> Option<usize> {
    (n >= 2 && factor >= 2 && degree_for(n + 2) == DEGREE).then(|| factor * (n - 1) + 1)
}

/// The control polygon (start and goal included) of the same curve as `poly`, each knot span split
/// into `factor` (`poly` must be cubic: at least four points).
pub fn refine(poly: &[[f64; 3]], factor: usize) -> Vec<[f64; 3]> {
    let m = poly.len();
    assert!(degree_for(m) == DEGREE && factor >= 1, "a cubic polygon");
    let spans = m - DEGREE;
    let fine = factor * spans;
    let mut t = vec![0.0; DEGREE + 1];
    t.extend((1..spans).map(|j| (j * factor) as f64 / fine as f64));
    t.extend(std::iter::repeat_n(1.0, DEGREE + 1));
    let mut p = poly.to_vec();
    for j in (1..fine).filter(|j| j % factor != 0) {
        insert(&mut t, &mut p, j as f64 / fine as f64);
    }
    p
}

/// Inserts knot `u` (strictly inside `(0, 1)`, not yet a knot) into knot vector `t` of the cubic
/// polygon `p` without changing the curve.
fn insert(t: &mut Vec<f64>, p: &mut Vec<[f64; 3]>, u: f64) {
    let k = (DEGREE..p.len()).rfind(|&k| t[k] <= u).unwrap_or(DEGREE);
    let mut q = Vec::with_capacity(p.len() + 1);
    q.extend_from_slice(&p[..=k - DEGREE]);
    for i in k - DEGREE + 1..=k {
        let a = (u - t[i]) / (t[i + DEGREE] - t[i]);
        let (a0, a1) = (&p[i - 1], &p[i]);
        q.push([
            (1.0 - a) * a0[0] + a * a1[0],
            (1.0 - a) * a0[1] + a * a1[1],
            (1.0 - a) * a0[2] + a * a1[2],
        ]);
    }
    q.extend_from_slice(&p[k..]);
    t.insert(k + 1, u);
    *p = q;
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavplan_core::path::bspline::eval;

    fn wavy(m: usize) -> Vec<[f64; 3]> {
        (0..m)
            .map(|i| {
                let f = i as f64;
                [
                    10.0 * f,
                    30.0 * (1.3 * f).sin(),
                    50.0 + 20.0 * (0.7 * f).cos(),
                ]
            })
            .collect()
    }

    #[test]
    fn the_refined_polygon_traces_the_same_curve_to_1e_12() {
        for (m, factor) in [(4, 2), (7, 2), (7, 3), (9, 4)] {
            let poly = wavy(m);
            let fine = refine(&poly, factor);
            assert_eq!(fine.len(), factor * (m - 3) + 3);
            assert_eq!(
                Some(fine.len() - 2),
                refined_count(m - 2, factor),
                "m = {m}, factor {factor}"
            );
            for s in 0..=1000 {
                let u = s as f64 / 1000.0;
                let (a, b) = (eval(&poly, u), eval(&fine, u));
                let d = (0..3).map(|j| (a[j] - b[j]).abs()).fold(0.0, f64::max);
                assert!(d < 1e-12, "m = {m}, factor {factor}, u = {u}: {d:e}");
            }
        }
    }

    #[test]
    fn refinement_keeps_the_end_points_and_factor_one_keeps_the_polygon() {
        let poly = wavy(7);
        let fine = refine(&poly, 2);
        assert_eq!(fine[0], poly[0]);
        assert_eq!(fine[fine.len() - 1], poly[6]);
        assert_eq!(refine(&poly, 1), poly);
    }

    #[test]
    fn only_cubic_curves_with_a_factor_above_one_are_refined() {
        assert_eq!(refined_count(5, 2), Some(9));
        assert_eq!(refined_count(5, 3), Some(13));
        assert_eq!(refined_count(1, 2), None);
        assert_eq!(refined_count(5, 1), None);
    }
}
