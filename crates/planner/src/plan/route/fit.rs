//! The route's fit to control points: the cubic B-spline through the route at the control points'
//! Greville abscissae, rather than the control polygon on the route (which cuts every corner of the
//! corridor on the inside, towards the peak it bends round).

use uavplan_core::geom::polyline_length;
use uavplan_core::path::bspline::{degree_for, eval};

/// The points of `poly` at arc-length fractions `fractions` (non-decreasing, in `[0, 1]`).
fn at_fractions(poly: &[[f64; 3]], fractions: &[f64]) -> Vec<[f64; 3]> {
    let total = polyline_length(poly);
    super::at_lengths(poly, fractions.iter().map(|s| s.clamp(0.0, 1.0) * total))
}

/// Greville abscissae of the clamped uniform knot vector of `m` control points (degree `p`).
fn greville(m: usize, p: usize) -> Vec<f64> {
    let spans = (m - p) as f64;
    let knot = |j: usize| ((j as f64 - p as f64) / spans).clamp(0.0, 1.0);
    (0..m)
        .map(|i| (i + 1..=i + p).map(knot).sum::<f64>() / p.max(1) as f64)
        .collect()
}

/// `n` intermediate control points whose curve (with the route's end points) passes through the
/// route at arc fractions equal to their Greville abscissae (Jacobi iteration on the collocation
/// system, which is diagonally dominant for the clamped uniform cubic: 30 sweeps bring a 100 m
/// route to within 0.1 mm).
pub fn interpolating(poly: &[[f64; 3]], n: usize) -> Vec<[f64; 3]> {
    let m = n + 2;
    let g = greville(m, degree_for(m));
    let target = at_fractions(poly, &g);
    let mut cps = target.clone();
    cps[0] = poly[0];
    cps[m - 1] = poly[poly.len() - 1];
    for _ in 0..30 {
        let curve: Vec<[f64; 3]> = g.iter().map(|&u| eval(&cps, u)).collect();
        for i in 1..m - 1 {
            for a in 0..3 {
                cps[i][a] += target[i][a] - curve[i][a];
            }
        }
    }
    cps[1..m - 1].to_vec()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::route::resample;
    use uavplan_core::geom::dist;

    /// A route round a corner at (100, 0).
    const CORNER: [[f64; 3]; 3] = [[0.0, 0.0, 10.0], [100.0, 0.0, 10.0], [100.0, 100.0, 10.0]];

    fn curve(interior: &[[f64; 3]]) -> Vec<[f64; 3]> {
        let mut cps = vec![CORNER[0]];
        cps.extend_from_slice(interior);
        cps.push(CORNER[2]);
        cps
    }

    #[test]
    fn the_fitted_curve_passes_through_the_route_at_the_greville_abscissae() {
        let cps = curve(&interpolating(&CORNER, 5));
        let g = greville(7, 3);
        for &u in &g[1..6] {
            let (c, q) = (eval(&cps, u), at_fractions(&CORNER, &[u])[0]);
            assert!(dist(&c, &q) < 1e-3, "u {u}: {c:?} vs {q:?}");
        }
    }

    #[test]
    fn the_fitted_curve_cuts_the_corner_less_than_the_polygon_on_the_route() {
        let gap = |interior: &[[f64; 3]]| {
            let cps = curve(interior);
            (0..=1000)
                .map(|k| dist(&eval(&cps, k as f64 / 1000.0), &CORNER[1]))
                .fold(f64::INFINITY, f64::min)
        };
        let (fitted, plain) = (gap(&interpolating(&CORNER, 5)), gap(&resample(&CORNER, 5)));
        assert!(
            fitted < 0.7 * plain,
            "fitted {fitted:.2} m, plain {plain:.2} m"
        );
    }

    #[test]
    fn greville_abscissae_of_a_clamped_cubic_run_from_0_to_1_in_order() {
        let g = greville(7, 3);
        assert_eq!((g[0], g[6]), (0.0, 1.0));
        assert!(g.windows(2).all(|w| w[0] < w[1]), "{g:?}");
    }
}
