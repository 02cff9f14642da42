//! Missions with via points: one pipeline run per leg (start → via 1 → … → goal), each leg its own
//! B-spline through its two end points with the joint directions of [`uavplan_core::via`], then one result.
//!
//! Guarantees: every via point is a vertex of the returned polyline, in order; `feasible` is true
//! only when the whole polyline verifies (terrain, box, zones) **and** the turn at every via point
//! is at most [`MAX_VIA_TURN_DEG`]. Each leg gets the request's full budget and seed + leg index.
//!
//! Progress: the legs' optimizer iterations are passed on as they come (each leg's own best cost);
//! the legs' later stages are not, since a leg's `chosen` is not the result's. Once the legs are
//! joined, the plan reports its own stages after the optimizer ([`stages_after`]), on the scale of
//! `convergence` (the legs summed), ending with `chosen` at the result's `cost.total`.

use super::{plan_leg, told, PlanResult, StagePoint, StageReport};
use crate::scenario::PlanSpec;
use std::sync::atomic::AtomicBool;
use std::time::Instant;
use uavplan_core::cost::CostTerms;
use uavplan_core::geom::{dist, polyline_length};
use uavplan_core::mission::Mission;
use uavplan_core::terrain::Terrain;
use uavplan_core::verify::verify_path;
use uavplan_core::via::{leg_joints, turn_deg, MAX_VIA_TURN_DEG};
use uavplan_optim::{Observer, Snapshot, StopReason};

/// The points start, via…, goal.
fn sequence(spec: &PlanSpec) -> Vec<[f64; 3]> {
    let m = &spec.mission;
    let mut pts = vec![m.start()];
    pts.extend_from_slice(&spec.via);
    pts.push(m.goal());
    pts
}

/// One leg of `spec` as a spec of its own.
fn leg(spec: &PlanSpec, pts: &[[f64; 3]], k: usize) -> PlanSpec {
    let m = &spec.mission;
    let mission = Mission::new(
        &spec.terrain,
        pts[k],
        pts[k + 1],
        m.min_clearance_m(),
        m.max_agl_m(),
    )
    .expect("via points were validated like start and goal");
    let mut s = spec.clone();
    s.mission = mission;
    s.via.clear();
    s.joints = leg_joints(pts, k);
    s.planner.seed = spec.planner.seed.wrapping_add(k as u64);
    s.planner.warm_start =
        (spec.planner.warm_start.as_deref()).map(|w| super::warm::slice(w, pts[k], pts[k + 1]));
    s
}

fn add(a: &mut CostTerms, b: &CostTerms) {
    a.length += b.length;
    a.terrain += b.terrain;
    a.boundary += b.boundary;
    a.zones += b.zones;
    a.joints += b.joints;
    a.energy += b.energy;
    a.energy_j += b.energy_j;
    a.violations += b.violations;
    a.total += b.total;
}

/// The legs' cost terms summed, and their convergence curves summed point by point (a leg that
/// stopped earlier counts with its last value).
pub(super) fn summed(legs: &[PlanResult]) -> (CostTerms, Vec<f64>) {
    let mut cost = legs[0].cost;
    legs[1..].iter().for_each(|l| add(&mut cost, &l.cost));
    let len = legs.iter().map(|l| l.convergence.len()).max().unwrap_or(0);
    let convergence = (0..len)
        .map(|i| {
            legs.iter()
                .map(|l| {
                    l.convergence
                        .get(i)
                        .or(l.convergence.last())
                        .copied()
                        .unwrap_or(0.0)
                })
                .sum()
        })
        .collect();
    (cost, convergence)
}

/// An observer for the legs of a plan: passes their iterations on as one mission-wide run and holds
/// their later stages back (the joined plan reports its own, [`stages_after`]).
///
/// Iterations and evaluations count on across the legs (a new leg is noticed when the iteration
/// count starts again), `of` is every leg's budget when the number of legs is known (else the legs
/// so far plus this one's), and the best and mean costs are this leg's plus the finished legs' best
/// (so the last iteration's best is the last point of the summed `convergence`).
pub(super) struct Legs<'a> {
    obs: &'a mut dyn Observer,
    legs: Option<u64>,
    t0: Instant,
    /// The finished legs' iterations, evaluations and best costs.
    done: (u64, u64, f64),
    /// The current leg's last snapshot: iterations, evaluations, best cost.
    last: Option<(u64, u64, f64)>,
}

impl<'a> Legs<'a> {
    /// `legs`: how many legs will run, when known.
    pub(super) fn new(obs: &'a mut dyn Observer, legs: Option<usize>) -> Self {
        Legs {
            obs,
            legs: legs.map(|n| n as u64),
            t0: Instant::now(),
            done: (0, 0, 0.0),
            last: None,
        }
    }
}

impl Observer for Legs<'_> {
    fn on_iter(&mut self, s: &Snapshot<'_>) {
        if let Some((iter, evals, best)) = self.last.filter(|l| s.iter <= l.0) {
            self.done = (self.done.0 + iter, self.done.1 + evals, self.done.2 + best);
        }
        self.last = Some((s.iter, s.evals, s.best_cost));
        let (iters, evals, best) = self.done;
        self.obs.on_iter(&Snapshot {
            iter: iters + s.iter,
            max_iters: self.legs.map_or(iters + s.max_iters, |n| n * s.max_iters),
            evals: evals + s.evals,
            best_cost: best + s.best_cost,
            mean_cost: best + s.mean_cost,
            best: s.best,
            elapsed: self.t0.elapsed(),
        })
    }
}

/// The stages after the optimizer that are summed over the legs, in pipeline order.
const SUMMED_STAGES: [&str; 2] = ["route_seed", "polish"];

/// The continuation of a joined plan's `convergence` (the legs' curves summed), each point also told
/// to `obs`: `route_seed` and `polish` when every leg reports them, as the legs' costs and lengths
/// summed in leg order (feasible when every leg's path is), then `chosen`: the joined result's
/// `cost.total`, `length_m` and `feasible`.
pub(super) fn stages_after(
    legs: &[PlanResult],
    joined: &PlanResult,
    obs: &mut dyn Observer,
) -> Vec<StagePoint> {
    let of = |l: &PlanResult, stage: &str| {
        l.stage_convergence
            .iter()
            .find(|p| p.stage == stage)
            .cloned()
    };
    let mut out = Vec::new();
    for stage in SUMMED_STAGES {
        let Some(pts) = legs
            .iter()
            .map(|l| of(l, stage))
            .collect::<Option<Vec<_>>>()
        else {
            continue;
        };
        let Some((first, rest)) = pts.split_first() else {
            continue;
        };
        let sum = rest.iter().fold(first.clone(), |a, p| StagePoint {
            cost: a.cost + p.cost,
            length_m: a.length_m + p.length_m,
            feasible: a.feasible && p.feasible,
            ..a
        });
        out.push(told(stage, sum, obs));
    }
    let chosen = StagePoint {
        stage: String::new(),
        cost: joined.cost.total,
        length_m: joined.length_m,
        feasible: joined.feasible,
    };
    out.push(told("chosen", chosen, obs));
    out
}

/// Plans every leg and joins them.
pub(super) fn plan(spec: &PlanSpec, obs: &mut dyn Observer, cancel: &AtomicBool) -> PlanResult {
    let t0 = Instant::now();
    let pts = sequence(spec);
    let mut seen = Legs::new(obs, Some(pts.len() - 1));
    let legs: Vec<PlanResult> = (0..pts.len() - 1)
        .map(|k| plan_leg(&leg(spec, &pts, k), &mut seen, cancel))
        .collect();
    let mut r = join(spec, &pts, &legs, t0);
    r.stage_convergence = stages_after(&legs, &r, obs);
    r
}

/// One result from the legs' results (`stage_convergence` left empty: [`stages_after`]).
fn join(spec: &PlanSpec, pts: &[[f64; 3]], legs: &[PlanResult], t0: Instant) -> PlanResult {
    let mut waypoints: Vec<[f64; 3]> = Vec::new();
    let mut joints = Vec::new();
    for l in legs {
        if !waypoints.is_empty() {
            joints.push(waypoints.len() - 1);
        }
        let skip = usize::from(!waypoints.is_empty());
        waypoints.extend_from_slice(&l.waypoints[skip..]);
    }
    let via_turn_deg: Vec<f64> = joints
        .iter()
        .map(|&i| turn_deg(waypoints[i - 1], waypoints[i], waypoints[i + 1]))
        .collect();
    let turns_ok = via_turn_deg.iter().all(|t| *t <= MAX_VIA_TURN_DEG);
    let mut verification = verify_path(&spec.terrain, &spec.mission, &spec.airspace, &waypoints);
    verification.feasible &= turns_ok;
    let walled = legs.iter().any(|l| {
        l.infeasible_reason
            .as_deref()
            .is_some_and(|r| r.contains("wall the goal off"))
    });
    let mut reason = super::zones::reason(spec, &verification, false);
    if walled {
        reason = legs.iter().find_map(|l| l.infeasible_reason.clone());
    } else if !turns_ok && verification.first_violation.is_none() {
        reason = Some(format!(
            "the path turns by more than {MAX_VIA_TURN_DEG}° at a via point (turns: {via_turn_deg:.1?})"
        ));
    }
    let length = polyline_length(&waypoints);
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let energy = spec.vehicle.path_energy(
        &waypoints,
        s[2] - spec.terrain.height(s[0], s[1]),
        g[2] - spec.terrain.height(g[0], g[1]),
    );
    let (cost, convergence) = summed(legs);
    let stop_reason = legs
        .iter()
        .map(|l| l.stop_reason)
        .find(|r| *r != StopReason::MaxIters)
        .unwrap_or(StopReason::MaxIters);
    let stages: Vec<StageReport> = legs.iter().flat_map(|l| l.stages.clone()).collect();
    let chosen: Vec<&str> = legs.iter().map(|l| l.chosen.as_str()).collect();
    let (waypoints_wgs84, frame) = super::geo_fields(spec, &waypoints);
    let first = &legs[0];
    PlanResult {
        control_points: legs.iter().flat_map(|l| l.control_points.clone()).collect(),
        length_m: length,
        straight_line_m: pts.windows(2).map(|w| dist(&w[0], &w[1])).sum(),
        min_clearance_m: verification.min_clearance_m,
        feasible: verification.feasible,
        verification,
        cost,
        energy,
        convergence,
        stage_convergence: Vec::new(),
        algorithm: first.algorithm.clone(),
        params: first.params.clone(),
        seed: spec.planner.seed,
        population: first.population,
        control_point_count: legs.iter().map(|l| l.control_point_count).sum(),
        samples: first.samples,
        iterations: legs.iter().map(|l| l.iterations).sum(),
        evaluations: legs.iter().map(|l| l.evaluations).sum(),
        stop_reason,
        chosen: chosen.join(","),
        stages,
        elapsed_ms: t0.elapsed().as_secs_f64() * 1e3,
        waypoints_wgs84,
        frame,
        infeasible_reason: reason,
        via_turn_deg,
        segments: None,
        coverage: None,
        sorties: None,
        waypoints,
    }
}

#[cfg(test)]
mod tests {
    use crate::scenario::{parse_request, Limits, PAPER_SCENARIOS};
    use std::sync::atomic::AtomicBool;
    use uavplan_core::via::MAX_VIA_TURN_DEG;

    #[test]
    fn a_via_mission_passes_each_via_point_exactly_in_order_and_turns_at_most_the_limit() {
        let mut v: serde_json::Value = serde_json::from_str(PAPER_SCENARIOS[0].1).unwrap();
        // start [10, 10, 80], goal [80, 90, 200]: a detour west of the peaks
        v["mission"]["via"] = serde_json::json!([[20, 60, 150], [55, 85, 200]]);
        let spec = parse_request(&v.to_string())
            .unwrap()
            .into_spec(&Limits::default())
            .unwrap();
        let r = super::super::plan(
            &spec,
            &mut uavplan_optim::NoObserver,
            &AtomicBool::new(false),
        );
        assert!(r.feasible, "{:?} {:?}", r.infeasible_reason, r.via_turn_deg);
        let at: Vec<usize> = spec
            .via
            .iter()
            .map(|p| r.waypoints.iter().position(|w| w == p).expect("a vertex"))
            .collect();
        assert!(
            at[0] > 0 && at[0] < at[1] && at[1] < r.waypoints.len() - 1,
            "{at:?}"
        );
        assert_eq!(r.via_turn_deg.len(), 2);
        assert!(r.via_turn_deg.iter().all(|t| *t <= MAX_VIA_TURN_DEG));
        assert_eq!(r.waypoints[0], spec.mission.start());
        assert_eq!(*r.waypoints.last().unwrap(), spec.mission.goal());
        // three legs, each polygon with its own end points
        assert_eq!(r.control_points.len(), r.control_point_count + 2 * 3);
    }

    #[test]
    fn the_legs_iterations_reach_the_observer_as_one_run_ending_at_the_summed_convergence() {
        let mut v: serde_json::Value = serde_json::from_str(PAPER_SCENARIOS[0].1).unwrap();
        v["mission"]["via"] = serde_json::json!([[20, 60, 150], [55, 85, 200]]);
        v["planner"]["iterations"] = serde_json::json!(30);
        let spec = parse_request(&v.to_string())
            .unwrap()
            .into_spec(&Limits::default())
            .unwrap();
        let mut seen: Vec<(u64, u64, u64, f64)> = Vec::new();
        let mut obs = |s: &uavplan_optim::Snapshot<'_>| {
            seen.push((s.iter, s.max_iters, s.evals, s.best_cost))
        };
        let r = super::super::plan(&spec, &mut obs, &AtomicBool::new(false));
        assert!(
            seen.windows(2).all(|w| w[0].0 < w[1].0 && w[0].2 < w[1].2),
            "{seen:?}"
        );
        assert!(seen.iter().all(|s| s.1 == 3 * 30 && s.0 <= s.1), "{seen:?}");
        let last = seen.last().unwrap();
        assert_eq!(last.0, 90);
        let summed = r.convergence.last().unwrap();
        assert!(
            (last.3 - summed).abs() <= 1e-9 * summed,
            "{last:?} vs {summed}"
        );
    }

    #[test]
    fn a_via_point_below_the_terrain_or_inside_a_zone_is_refused_under_its_pointer() {
        let mut v: serde_json::Value = serde_json::from_str(PAPER_SCENARIOS[0].1).unwrap();
        v["mission"]["via"] = serde_json::json!([[50, 50, 1], [30, 70, 150]]);
        v["airspace"] = serde_json::json!({"no_fly": [
            {"kind": "cylinder", "center": [30, 70], "radius_m": 4, "name": "tree"}]});
        let e = parse_request(&v.to_string())
            .unwrap()
            .into_spec(&Limits::default())
            .unwrap_err();
        let ptrs: Vec<&str> = e.errors.iter().map(|e| e.pointer.as_str()).collect();
        assert_eq!(ptrs, vec!["#/mission/via/0/2"], "{:?}", e.errors);
        assert!(
            e.errors[0].detail.starts_with("via point 0 is"),
            "{:?}",
            e.errors
        );
        v["mission"]["via"] = serde_json::json!([[30, 70, 150]]);
        let e = parse_request(&v.to_string())
            .unwrap()
            .into_spec(&Limits::default())
            .unwrap_err();
        assert_eq!(e.errors[0].pointer, "#/mission/via/0");
        assert!(e.errors[0].detail.contains("\"tree\""), "{:?}", e.errors);
    }
}
