//! Transit legs flown straight: a leg whose straight 3D line verifies is not planned.
//!
//! The straight segment between a leg's two end points is the shortest path there is, so when the
//! exact-terrain verifier proves it clear (the leg's own mission: `min_clearance_m`, `max_agl_m`,
//! the box; every no-fly zone; the joint directions, as for every pipeline candidate) it is the
//! optimum of the length term and feasible, and the optimizer has nothing to find. The leg is then
//! the pipeline's own straight start (`control_points` evenly spaced on the line), sampled at
//! `planner.waypoint_spacing_m` like any candidate and priced by the leg's pipeline cost
//! ([`super::reuse::priced`]). It reports one stage, `straight`, with no evaluations; its
//! `convergence` is that one cost and its `stage_convergence` only `chosen` (so a mission with a
//! straight leg does not sum `route_seed` and `polish` points, [`crate::plan::via::stages_after`]).
//! A leg whose straight line fails verification is planned by the pipeline as before.

use super::reuse::priced;
use crate::plan::route::resample;
use crate::plan::{candidate, geo_fields, PlanResult, StagePoint, StageReport};
use crate::scenario::PlanSpec;
use std::time::Instant;
use uavplan_core::cost::auto_samples;
use uavplan_core::geom::dist;
use uavplan_core::path::PathCodec;
use uavplan_core::terrain::Terrain;
use uavplan_optim::StopReason;

/// The leg of `spec` (a transit leg's own spec) flown straight, when its straight line verifies.
pub(super) fn straight(spec: &PlanSpec) -> Option<PlanResult> {
    let t0 = Instant::now();
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let codec = PathCodec::new(spec.planner.control_points, s, g);
    constructed(spec, &codec, "straight", resample(&[s, g], codec.n()), t0)
}

/// The leg of `spec` through the control points `cps` (between its ends), reported as one stage
/// `stage` with no evaluations, when it verifies as every pipeline candidate does; None otherwise.
pub(super) fn constructed(
    spec: &PlanSpec,
    codec: &PathCodec,
    stage: &'static str,
    cps: Vec<[f64; 3]>,
    t0: Instant,
) -> Option<PlanResult> {
    let cfg = &spec.planner;
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let c = candidate(spec, codec, stage, codec.encode(&cps));
    if !c.verification.feasible {
        return None;
    }
    let control_points = codec.polygon(&c.x);
    let cost = priced(spec, &control_points);
    let t = &spec.terrain;
    let energy = spec.vehicle.path_energy(
        &c.waypoints,
        s[2] - t.height(s[0], s[1]),
        g[2] - t.height(g[0], g[1]),
    );
    let (waypoints_wgs84, frame) = geo_fields(spec, &c.waypoints);
    let elapsed_ms = t0.elapsed().as_secs_f64() * 1e3;
    Some(PlanResult {
        control_points,
        length_m: c.length,
        straight_line_m: dist(&s, &g),
        min_clearance_m: c.verification.min_clearance_m,
        feasible: true,
        verification: c.verification,
        cost,
        energy,
        convergence: vec![cost.total],
        stage_convergence: vec![StagePoint {
            stage: "chosen".into(),
            cost: cost.total,
            length_m: c.length,
            feasible: true,
        }],
        algorithm: cfg.algorithm.algorithm.name().into(),
        params: cfg.algorithm.params.to_json(),
        seed: cfg.seed,
        population: cfg.population,
        control_point_count: codec.n(),
        samples: cfg
            .samples
            .unwrap_or_else(|| auto_samples(t, &spec.mission)),
        iterations: 0,
        evaluations: 0,
        stop_reason: StopReason::MaxIters,
        chosen: stage.into(),
        stages: vec![StageReport {
            stage: stage.into(),
            length_m: Some(c.length),
            feasible: Some(true),
            evaluations: 0,
            elapsed_ms,
        }],
        elapsed_ms,
        waypoints_wgs84,
        frame,
        infeasible_reason: None,
        via_turn_deg: Vec::new(),
        segments: None,
        coverage: None,
        sorties: None,
        waypoints: c.waypoints,
    })
}

#[cfg(test)]
pub(super) mod tests {
    use super::super::fly::{Planned, Transits};
    use super::super::reuse::Known;
    use super::super::tests_more::ridge_with;
    use crate::plan::PlanResult;
    use crate::scenario::PlanSpec;
    use std::sync::atomic::AtomicBool;
    use uavplan_core::geom::dist;
    use uavplan_core::terrain::Terrain;

    /// The transit leg `a → b` of the ridge example as a coverage mission plans it.
    fn transit(spec: &PlanSpec, a: [f64; 3], b: [f64; 3]) -> PlanResult {
        let (mut known, cancel) = (Known::default(), AtomicBool::new(false));
        let mut legs = Planned {
            spec,
            obs: &mut uavplan_optim::NoObserver,
            cancel: &cancel,
            known: &mut known,
            results: Vec::new(),
        };
        let (pts, ok) = legs.leg(a, b).unwrap().expect("a leg");
        let r = legs.results.pop().unwrap();
        assert_eq!((pts, ok), (r.waypoints.clone(), r.feasible));
        r
    }

    fn stage_names(r: &PlanResult) -> Vec<&str> {
        r.stages.iter().map(|s| s.stage.as_str()).collect()
    }

    #[test]
    fn a_transit_whose_straight_line_clears_the_terrain_is_flown_straight_at_the_waypoint_spacing()
    {
        let spec = ridge_with(|_| {});
        // east of the ridge, along it, 60 m up over flat ground
        let (a, b) = ([520.0, 80.0, 60.0], [520.0, 560.0, 60.0]);
        let r = transit(&spec, a, b);
        assert_eq!(stage_names(&r), ["straight"], "{:?}", r.stages);
        assert!(
            r.feasible && r.verification.feasible,
            "{:?}",
            r.verification
        );
        assert_eq!(r.chosen, "straight");
        assert_eq!(r.evaluations, 0);
        let line = dist(&a, &b);
        assert!(
            (r.length_m - line).abs() <= 1e-9 * line,
            "{} vs {line}",
            r.length_m
        );
        assert_eq!((r.waypoints[0], *r.waypoints.last().unwrap()), (a, b));
        let spacing = spec.planner.waypoint_spacing_m;
        assert!(
            r.waypoints.len() >= (line / spacing) as usize,
            "{}",
            r.waypoints.len()
        );
        assert!(r
            .waypoints
            .windows(2)
            .all(|w| dist(&w[0], &w[1]) <= 1.01 * spacing));
        assert!(r.min_clearance_m >= spec.mission.min_clearance_m());
        assert_eq!(r.cost.total, r.convergence[0]);
        // the same leg priced by the pipeline's cost: the straight line is its length term's optimum
        assert!(
            r.cost.length > 0.0 && r.cost.violations == 0,
            "{:?}",
            r.cost
        );
    }

    #[test]
    fn a_transit_whose_straight_line_hits_the_ridge_is_planned_by_the_pipeline_over_it() {
        let spec = ridge_with(|v| v["planner"]["iterations"] = serde_json::json!(20));
        // across the 40 m ridge at x = 330, 35 m up: the straight line runs into it
        let (a, b) = ([200.0, 300.0, 35.0], [460.0, 300.0, 35.0]);
        assert!(spec.terrain.height(330.0, 300.0) > 35.0);
        assert!(super::straight(&spec_of(&spec, a, b)).is_none());
        let r = transit(&spec, a, b);
        let names = stage_names(&r);
        assert!(
            !names.contains(&"straight") && names.contains(&"optimize"),
            "{names:?}"
        );
        assert!(r.feasible, "{:?}", r.infeasible_reason);
        assert!(r.length_m > dist(&a, &b), "{}", r.length_m);
    }

    /// The transit leg's own spec, as [`Planned`] makes it.
    pub(in crate::plan::coverage) fn spec_of(
        spec: &PlanSpec,
        a: [f64; 3],
        b: [f64; 3],
    ) -> PlanSpec {
        let m = &spec.mission;
        let mission = uavplan_core::mission::Mission::new(
            &spec.terrain,
            a,
            b,
            m.min_clearance_m(),
            m.max_agl_m(),
        )
        .unwrap();
        PlanSpec {
            mission,
            coverage: None,
            ..spec.clone()
        }
    }
}
