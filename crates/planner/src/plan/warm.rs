//! Warm start (`planner.warm_start`, what a replan fills in with the rest of the old path): the
//! polyline, with its ends moved onto the leg's start and goal, fitted to control points like the
//! route seed. It joins the initial population as an exact copy and is one more polish start; it is
//! only a seed, so the result is verified like any other.

use super::route::resample;
use crate::scenario::PlanSpec;
use uavplan_core::geom::dist;
use uavplan_core::path::PathCodec;
use uavplan_optim::{self as optim, Bounds};

/// The warm start of `spec` as a decision vector inside `b`, if the request has one.
pub(super) fn seed(spec: &PlanSpec, codec: &PathCodec, b: &Bounds) -> Option<Vec<f64>> {
    let mut poly = spec.planner.warm_start.clone()?;
    poly[0] = spec.mission.start();
    *poly.last_mut()? = spec.mission.goal();
    let mut x = codec.encode(&resample(&poly, spec.planner.control_points));
    optim::ops::clamp(&mut x, &b.lo, &b.hi);
    Some(x)
}

/// The part of `poly` from its vertex nearest to `a` to its vertex nearest to `b` (at least two
/// points; the ends are replaced by `a` and `b`): one leg's share of a whole-mission warm start.
pub(super) fn slice(poly: &[[f64; 3]], a: [f64; 3], b: [f64; 3]) -> Vec<[f64; 3]> {
    let nearest = |p: [f64; 3]| {
        (0..poly.len())
            .min_by(|&i, &j| dist(&poly[i], &p).total_cmp(&dist(&poly[j], &p)))
            .unwrap_or(0)
    };
    let (i, j) = (nearest(a), nearest(b));
    let mut out = vec![a];
    if i < j {
        out.extend_from_slice(&poly[i + 1..j]);
    }
    out.push(b);
    out
}

#[cfg(test)]
mod tests {
    use super::slice;

    #[test]
    fn a_leg_gets_the_vertices_between_its_two_ends() {
        let poly: Vec<[f64; 3]> = (0..6).map(|i| [i as f64 * 10.0, 0.0, 5.0]).collect();
        let s = slice(&poly, [19.0, 1.0, 5.0], [41.0, 0.0, 5.0]);
        assert_eq!(
            s,
            vec![[19.0, 1.0, 5.0], [30.0, 0.0, 5.0], [41.0, 0.0, 5.0]]
        );
    }
}
