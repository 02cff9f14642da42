//! Transit legs flown around one no-fly cylinder: the detours of a coverage mission.
//!
//! A detour joins two spray-line ends on either side of a zone (or on neighbouring lines whose
//! turn would cross it), both a standoff away from the widened zone. When the only zone its
//! straight line crosses is a disc, the shortest way round at transit height is known: along the
//! tangent from one end to the circle of radius `radius + buffer + AROUND_MARGIN_M`,
//! round it on the shorter side (vertices on a circumscribed polygon, so that no chord comes
//! nearer), and along the tangent to the other end, each vertex at least as high above the ground
//! as the higher end is. That polyline is the leg when it
//! verifies as every pipeline candidate does (exact terrain, every zone, the joints); else the
//! other side is tried, then the pipeline plans the leg as before. Stage `around`, no evaluations:
//! the mission's dozens of detours then cost a verification each, not an optimisation each.

use super::straight::constructed;
use crate::plan::PlanResult;
use crate::scenario::PlanSpec;
use std::f64::consts::PI;
use std::time::Instant;
use uavplan_core::airspace::{dist_to_segment, Shape};
use uavplan_core::path::PathCodec;
use uavplan_core::terrain::Terrain;

/// How far outside the widened zone (radius + buffer) the way round runs (m).
pub const AROUND_MARGIN_M: f64 = 2.0;
/// Largest angle one chord of the way round spans.
const STEP_RAD: f64 = PI / 12.0;

/// The disc `(centre, radius of the way round)` of the one zone the straight leg `a → b` crosses
/// or grazes (comes within [`AROUND_MARGIN_M`] of) horizontally; None when it meets none, more
/// than one, or a polygon zone (a polygon's box that stays off the leg's box is not met).
fn the_disc(spec: &PlanSpec, a: [f64; 2], b: [f64; 2]) -> Option<([f64; 2], f64)> {
    let bbox = [
        a[0].min(b[0]),
        a[0].max(b[0]),
        a[1].min(b[1]),
        a[1].max(b[1]),
    ];
    let mut hit = None;
    for z in &spec.airspace.zones {
        let (c, r) = match &z.shape {
            Shape::Disc { center, radius } => (*center, radius + z.buffer),
            Shape::Polygon { .. } if z.gap_to_box(bbox) > AROUND_MARGIN_M => continue,
            Shape::Polygon { .. } => return None,
        };
        if dist_to_segment(c, a, b) < r + AROUND_MARGIN_M {
            if hit.is_some() {
                return None;
            }
            hit = Some((c, r + AROUND_MARGIN_M));
        }
    }
    hit
}

/// The angle (from its own bearing) at which a point `d` from the centre of a circle of radius `r`
/// touches it along a tangent (0 from inside the circle).
fn tangent(d: f64, r: f64) -> f64 {
    if d > r {
        (r / d).acos()
    } else {
        0.0
    }
}

/// The vertices between `a` and `b` of the way round the circle `(c, r)`, counter-clockwise when
/// `ccw`: along the tangent from `a`, round the circle on a circumscribed polygon, along the
/// tangent to `b`; heights interpolated between `a` and `b`, and never nearer the ground than the
/// higher of the two ends is. Also its horizontal length, to choose the side.
fn way_round(
    t: &dyn Terrain,
    a: [f64; 3],
    b: [f64; 3],
    (c, r): ([f64; 2], f64),
    ccw: bool,
) -> (Vec<[f64; 3]>, f64) {
    let polar = |p: [f64; 3]| {
        (
            (p[1] - c[1]).atan2(p[0] - c[0]),
            (p[0] - c[0]).hypot(p[1] - c[1]),
        )
    };
    let ((ta, da), (tb, db)) = (polar(a), polar(b));
    let dir = if ccw { 1.0 } else { -1.0 };
    let (from, to) = (ta + dir * tangent(da, r), tb - dir * tangent(db, r));
    let sweep = dir * (dir * (to - from)).rem_euclid(2.0 * PI);
    let n = (sweep.abs() / STEP_RAD).ceil().max(1.0) as usize;
    let step = sweep / n as f64;
    let rr = r / (step.abs() / 2.0).cos();
    let above = |p: [f64; 3]| p[2] - t.height(p[0], p[1]);
    let up = above(a).max(above(b));
    let cps: Vec<[f64; 3]> = (0..=n)
        .map(|k| {
            let th = from + step * k as f64;
            let (x, y) = (c[0] + rr * th.cos(), c[1] + rr * th.sin());
            let z = (a[2] + (k as f64 / n as f64) * (b[2] - a[2])).max(t.height(x, y) + up);
            [x, y, z]
        })
        .collect();
    let flat = |p: [f64; 3], q: [f64; 3]| (q[0] - p[0]).hypot(q[1] - p[1]);
    let len = flat(a, cps[0]) + rr * sweep.abs() + flat(cps[n], b);
    (cps, len)
}

/// The leg of `spec` (a detour's own spec) flown round its one cylinder, the shorter side first,
/// when that verifies.
pub(super) fn around(spec: &PlanSpec) -> Option<PlanResult> {
    let t0 = Instant::now();
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let disc = the_disc(spec, [s[0], s[1]], [g[0], g[1]])?;
    let mut sides = [true, false].map(|ccw| way_round(&spec.terrain, s, g, disc, ccw));
    sides.sort_by(|x, y| x.1.total_cmp(&y.1));
    sides.into_iter().find_map(|(cps, _)| {
        let codec = PathCodec::new(cps.len(), s, g);
        constructed(spec, &codec, "around", cps, t0)
    })
}

#[cfg(test)]
mod tests;
