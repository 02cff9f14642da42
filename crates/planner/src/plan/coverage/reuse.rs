//! Transit legs flown again instead of planned again.
//!
//! - **The same leg** (the same end points in the same order, bit for bit: a sortie re-planned
//!   because its real transits cost more energy than the estimate keeps its way out) is the first
//!   result again. The pipeline is deterministic (without a time limit), so this is exactly what
//!   planning it anew gives.
//! - **A leg reversed** (a sortie that resumes a line flies out to the point where the sortie before
//!   it turned home, and both legs end at the base) is the planned leg's polyline flown backwards:
//!   its waypoints and control points reversed, verified again on the exact terrain (terrain,
//!   box, zones) for its own mission and priced by the cost of its own direction. It keeps the
//!   planned leg's `convergence` and `route_seed` and `polish` points (the solve whose path it is;
//!   with the default energy weight 0 their costs are the same both ways), reports one stage,
//!   `reversed`, with no evaluations, and is used only when the planned leg and the reversed
//!   polyline both verified; otherwise the leg is planned by the pipeline like any other.

use crate::plan::{field_error, leg_problem, PlanResult, StagePoint, StageReport};
use crate::scenario::PlanSpec;
use std::time::Instant;
use uavplan_core::cost::{auto_samples, Collision, CostTerms};
use uavplan_core::geom::polyline_length;
use uavplan_core::terrain::Terrain;
use uavplan_core::verify::verify_path;

/// The transit legs planned so far in one mission, with their end points.
#[derive(Default)]
pub(super) struct Known {
    legs: Vec<([f64; 3], [f64; 3], PlanResult)>,
}

impl Known {
    /// The result of the leg of `spec` (a transit leg's own spec) flown again, if one is known.
    pub fn again(&self, spec: &PlanSpec) -> Option<PlanResult> {
        let (a, b) = (spec.mission.start(), spec.mission.goal());
        if let Some((.., r)) = self.legs.iter().find(|l| l.0 == a && l.1 == b) {
            return Some(r.clone());
        }
        let (.., r) = self.legs.iter().find(|l| l.0 == b && l.1 == a)?;
        r.feasible.then(|| reversed(spec, r)).flatten()
    }

    /// Records the planned result `r` of the leg of `spec`.
    pub fn add(&mut self, spec: &PlanSpec, r: &PlanResult) {
        let m = &spec.mission;
        self.legs.push((m.start(), m.goal(), r.clone()));
    }
}

/// The cost terms of the control polygon `cps` (start, intermediate points, goal) as `spec`'s
/// pipeline prices it.
pub(super) fn priced(spec: &PlanSpec, cps: &[[f64; 3]]) -> CostTerms {
    let field = spec.terrain.shared_fast_field();
    let segments = spec.weights.collision == Collision::Segments;
    let margin = if segments {
        field_error(spec, &field)
    } else {
        0.0
    };
    let samples =
        (spec.planner.samples).unwrap_or_else(|| auto_samples(&spec.terrain, &spec.mission));
    let n = cps.len().saturating_sub(2);
    let p = leg_problem(spec, &field, n, samples, margin);
    p.terms(&p.codec().encode(&cps[1..=n]))
}

/// `r` (planned from `spec`'s goal to its start) flown backwards as the leg of `spec`; None when
/// the reversed polyline does not verify.
fn reversed(spec: &PlanSpec, r: &PlanResult) -> Option<PlanResult> {
    let t0 = Instant::now();
    let mut out = r.clone();
    out.waypoints.reverse();
    out.control_points.reverse();
    out.waypoints_wgs84.iter_mut().for_each(|w| w.reverse());
    let (t, m) = (&spec.terrain, &spec.mission);
    let mut v = verify_path(t, m, &spec.airspace, &out.waypoints);
    v.feasible &= spec.joints.polyline_ok(&out.waypoints);
    if !v.feasible {
        return None;
    }
    let (s, g) = (m.start(), m.goal());
    out.energy = (spec.vehicle).path_energy(
        &out.waypoints,
        s[2] - t.height(s[0], s[1]),
        g[2] - t.height(g[0], g[1]),
    );
    out.cost = priced(spec, &out.control_points);
    out.length_m = polyline_length(&out.waypoints);
    out.min_clearance_m = v.min_clearance_m;
    out.verification = v;
    out.stage_convergence.retain(|p| p.stage != "chosen");
    out.stage_convergence.push(StagePoint {
        stage: "chosen".into(),
        cost: out.cost.total,
        length_m: out.length_m,
        feasible: true,
    });
    out.chosen = "reversed".into();
    out.iterations = 0;
    out.evaluations = 0;
    out.elapsed_ms = t0.elapsed().as_secs_f64() * 1e3;
    out.stages = vec![StageReport {
        stage: "reversed".into(),
        length_m: Some(out.length_m),
        feasible: Some(true),
        evaluations: 0,
        elapsed_ms: out.elapsed_ms,
    }];
    Some(out)
}
