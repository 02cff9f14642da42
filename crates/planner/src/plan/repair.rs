//! Repair of a candidate that fails verification on the exact terrain: where the verifier found the
//! first violation, the intermediate control points are lifted by the least-norm change that raises
//! the curve there by the deficit (plus a small margin that doubles every round), and the result is
//! verified again. Only the control points whose basis functions reach the violation move, so the
//! rest of the path (and its length) stays as polished.

use super::{candidate, Candidate};
use crate::scenario::PlanSpec;
use uavplan_core::path::bspline::eval;
use uavplan_core::path::PathCodec;
use uavplan_core::terrain::Terrain;
use uavplan_optim::{ops, Bounds};

/// Most lift-and-verify rounds per candidate.
pub const ROUNDS: usize = 12;
/// Margin above the deficit of the first round (m); doubled each round.
const FIRST_MARGIN_M: f64 = 0.05;
/// Curve parameters searched for the point nearest the violation.
const PARAMETER_SAMPLES: usize = 512;

/// `c` itself when it verifies; otherwise `c` lifted where it violates the terrain until it verifies
/// (at most [`ROUNDS`] rounds), or the last lifted attempt. Zone and ceiling violations are not
/// repaired (lifting cannot clear a zone and would break a ceiling).
pub fn lift(spec: &PlanSpec, codec: &PathCodec, b: &Bounds, c: Candidate) -> Candidate {
    let mut c = c;
    let clearance = spec.mission.min_clearance_m();
    let mut margin = FIRST_MARGIN_M;
    for _ in 0..ROUNDS {
        if c.verification.feasible || c.verification.zone_violation.is_some() {
            break;
        }
        let Some(p) = c.verification.first_violation else {
            break;
        };
        if !spec.terrain.extent().contains(p) {
            break;
        }
        let ground = spec.terrain.height(p[0], p[1]);
        if spec
            .mission
            .max_agl_m()
            .is_some_and(|agl| p[2] >= ground + agl)
        {
            break;
        }
        let poly = codec.polygon(&c.x);
        let w = interior_weights(&poly, nearest_parameter(&poly, p));
        let norm: f64 = w.iter().map(|v| v * v).sum();
        if norm < 1e-9 {
            break;
        }
        let delta = (ground + clearance - p[2]).max(0.0) + margin;
        let n = codec.n();
        let mut x = c.x.clone();
        for (i, wi) in w.iter().enumerate() {
            x[2 * n + i] += delta * wi / norm;
        }
        ops::clamp(&mut x, &b.lo, &b.hi);
        c = candidate(spec, codec, c.stage, x);
        margin *= 2.0;
    }
    c
}

/// The curve parameter of the dense curve sample nearest to `p`.
fn nearest_parameter(poly: &[[f64; 3]], p: [f64; 3]) -> f64 {
    (0..PARAMETER_SAMPLES)
        .map(|s| s as f64 / (PARAMETER_SAMPLES - 1) as f64)
        .min_by(|&a, &b| {
            let da = uavplan_core::geom::dist(&eval(poly, a), &p);
            let db = uavplan_core::geom::dist(&eval(poly, b), &p);
            da.total_cmp(&db)
        })
        .unwrap_or(0.5)
}

/// The basis weight of each intermediate control point at parameter `u` (the curve is linear in
/// its control points, so the weight of point i is the curve of the one-hot polygon e_i).
fn interior_weights(poly: &[[f64; 3]], u: f64) -> Vec<f64> {
    let m = poly.len();
    (1..m - 1)
        .map(|i| {
            let mut unit = vec![[0.0; 3]; m];
            unit[i] = [0.0, 0.0, 1.0];
            eval(&unit, u)[2]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_weights_of_the_interior_points_plus_the_end_points_sum_to_one() {
        let poly = vec![[0.0; 3]; 7];
        for u in [0.1, 0.37, 0.5, 0.9] {
            let w: f64 = interior_weights(&poly, u).iter().sum();
            let mut ends = vec![[0.0; 3]; 7];
            ends[0] = [0.0, 0.0, 1.0];
            ends[6] = [0.0, 0.0, 1.0];
            let e = eval(&ends, u)[2];
            assert!((w + e - 1.0).abs() < 1e-12, "u = {u}: {w} + {e}");
        }
    }
}
