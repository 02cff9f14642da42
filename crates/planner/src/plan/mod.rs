//! The planning pipeline, where we go beyond the paper (all stages switchable; `pipeline: "paper"`
//! runs stage (b) alone):
//!
//! (a) **route seeding** ([`route`], [`stages`]): a lattice A* finds a free corridor (from end points
//!     too near the ground for the lattice by a vertical climb), then up to three
//!     alternatives that may not use the corridors found before (other ways round the peaks, kept
//!     when at most 1.3 × the first route's length); fitted to control points (the polygon on the
//!     corridor, and after one that fails verification the fit whose curve passes through it) they
//!     seed a fifth of the initial population, round robin (each once exactly, the rest jittered);
//! (b) **the chosen algorithm** with its budget, through the one driver loop ([`uavplan_optim::run`]);
//! (c) **polish** ([`polish`]): Nelder–Mead on the cost with a clearance margin that covers the fast
//!     field's error, a short trial from the optimizer's best, from every route and from the
//!     straight start–goal line, then long runs from the two shortest distinct verified trials
//!     (one trial's rank is a poor guess of its basin), then a run from the shortest verified result refined to
//!     twice the knot spans ([`refine`]: the same curve with 2n − 1 control points, which can bend
//!     where n cannot); a result that still fails verification is repaired ([`repair`]: its
//!     control points are lifted where the exact terrain is violated).
//!
//! Output: each candidate (polished, optimizer best, route seeds) is sampled into a waypoint polyline and
//! verified on the exact terrain ([`uavplan_core::verify`]); the shortest verified-feasible one is returned.
//! With the `paper` pipeline only the optimizer's best is a candidate, so its verdict is reported as it is.

pub mod coverage;
pub mod polish;
mod refine;
mod repair;
pub mod route;
mod stages;
pub mod via;
mod warm;
mod zones;

use crate::scenario::PlanSpec;
use serde::{Deserialize, Serialize};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;
use uavplan_core::cost::{auto_samples, CostTerms, PathProblem};
use uavplan_core::energy::Energy;
use uavplan_core::geom::{dist, polyline_length};
use uavplan_core::path::bspline::sample_by_spacing;
use uavplan_core::path::PathCodec;
use uavplan_core::terrain::Terrain;
use uavplan_core::verify::{verify_path, Verification};
use uavplan_optim::Objective;
use uavplan_optim::{self as optim, Budget, Observer, RunConfig, StopReason};
use utoipa::ToSchema;

/// What one stage did.
#[derive(Clone, Debug, Serialize, Deserialize, ToSchema)]
pub struct StageReport {
    /// `route_seed`, `route_alt` (an alternative corridor of the lattice search, or a curve fitted
    /// through a corridor whose first seed failed verification), `optimize` or `polish`. A
    /// coverage mission's transit legs are prefixed `transit_<k>/`, and a leg not planned by the
    /// pipeline is `transit_<k>/straight` (its straight line verified clear, flown as it is) or
    /// `transit_<k>/reversed` (an earlier leg flown backwards, verified again).
    pub stage: String,
    /// Length of the stage's path (m), sampled as waypoints.
    pub length_m: Option<f64>,
    /// Whether that path verified feasible on the exact terrain.
    pub feasible: Option<bool>,
    /// Cost evaluations the stage spent.
    pub evaluations: u64,
    /// Wall time (ms).
    pub elapsed_ms: f64,
}

/// One point of the convergence record after the optimizer: a later stage's verified path and cost.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct StagePoint {
    /// `route_seed`, `polish`, or `chosen` (last: the returned candidate; its cost is `cost.total`).
    pub stage: String,
    /// The stage's cost (the same cost model as `convergence` and `cost`).
    pub cost: f64,
    /// Length of its waypoint polyline (m).
    pub length_m: f64,
    /// Whether that polyline verified feasible on the exact terrain.
    pub feasible: bool,
}

/// The planned path and everything measured about it.
#[derive(Clone, Debug, Serialize, Deserialize, ToSchema)]
pub struct PlanResult {
    /// The polyline to fly, `[[x, y, z], …]`, verified against the exact terrain.
    #[schema(value_type = Vec<Vec<f64>>)]
    pub waypoints: Vec<[f64; 3]>,
    /// The B-spline control polygon (start, intermediates, goal).
    #[schema(value_type = Vec<Vec<f64>>)]
    pub control_points: Vec<[f64; 3]>,
    /// Length of the waypoint polyline (m).
    pub length_m: f64,
    /// Straight-line start–goal distance, a lower bound (m).
    pub straight_line_m: f64,
    /// Smallest height above the exact terrain along the polyline (m).
    pub min_clearance_m: f64,
    /// True only when the verifier proved the polyline clear everywhere.
    pub feasible: bool,
    /// The verifier's verdict.
    pub verification: Verification,
    /// Cost terms of the chosen candidate (as the optimizer saw it).
    pub cost: CostTerms,
    /// Energy estimate of the waypoint polyline.
    pub energy: Energy,
    /// Best cost after initialisation and after each iteration.
    pub convergence: Vec<f64>,
    /// The convergence record's continuation after the optimizer: the route seed and polish as
    /// costed and verified, then the chosen candidate, whose cost is `cost.total`. With via points
    /// or coverage the route seed and polish points are the legs' (transit legs') summed, like
    /// `convergence`, and only when every leg has them.
    #[serde(default)]
    pub stage_convergence: Vec<StagePoint>,
    /// Algorithm name.
    pub algorithm: String,
    /// Algorithm parameters used.
    #[schema(value_type = Object)]
    pub params: serde_json::Map<String, serde_json::Value>,
    /// Seed used.
    pub seed: u64,
    /// Population size.
    pub population: usize,
    /// Intermediate control points of the returned path (more than requested when the polish in
    /// a refined representation, the same curve with more control points, won). For a mission
    /// with via points: the sum over its legs, whose polygons `control_points` lists in order
    /// (each with its own two end points, so it holds this count + 2 × legs points).
    pub control_point_count: usize,
    /// Curve samples per evaluation.
    pub samples: usize,
    /// Iterations completed.
    pub iterations: u64,
    /// Cost evaluations of all stages.
    pub evaluations: u64,
    /// Why the optimizer stopped: `max_iters`, `max_evals`, `timeout` or `cancelled`.
    #[schema(value_type = String)]
    pub stop_reason: StopReason,
    /// Which candidate was returned: `polish`, `optimize`, `route_seed` or `route_alt` (per leg, comma-separated,
    /// for a mission with via points).
    pub chosen: String,
    /// Per-stage report.
    pub stages: Vec<StageReport>,
    /// Wall time of the whole pipeline (ms).
    pub elapsed_ms: f64,
    /// Over a geo-referenced stored terrain: `waypoints` as `[lon, lat, alt_m]` (WGS 84 degrees,
    /// GeoJSON order; `alt_m` = z, the DEM's vertical datum).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Vec<Vec<f64>>>)]
    pub waypoints_wgs84: Option<Vec<[f64; 3]>>,
    /// Over a stored terrain: how local x/y/z relate to the DEM (its CRS, the plane x/y live in and
    /// that plane's coordinates of local (0, 0); z is the DEM's height datum).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub frame: Option<uavplan_core::dem::Frame>,
    /// Why the path is not feasible (absent when it is): the first violation the verifier found, or
    /// that the no-fly zones provably wall the goal off (then no search is run).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub infeasible_reason: Option<String>,
    /// With `mission.via`: the turn of the polyline at each via point (degrees; at most
    /// `MAX_VIA_TURN_DEG` = 45 when feasible).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub via_turn_deg: Vec<f64>,
    /// Coverage missions: what each waypoint range is (`transit`, `approach`, `spray`, `turn`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub segments: Option<Vec<coverage::Segment>>,
    /// Coverage missions: the measured coverage and AGL band.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coverage: Option<coverage::CoverageReport>,
    /// Coverage missions with `vehicle.battery_wh`: the sorties the mission is split into.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sorties: Option<coverage::SortieReport>,
}

/// `waypoints_wgs84` and `frame` of a plan over a stored terrain (None, None otherwise).
fn geo_fields(
    spec: &PlanSpec,
    pts: &[[f64; 3]],
) -> (Option<Vec<[f64; 3]>>, Option<uavplan_core::dem::Frame>) {
    let uavplan_core::terrain::TerrainModel::Raster(r) = &spec.terrain else {
        return (None, None);
    };
    let p = r.projector();
    let wgs = pts
        .iter()
        .map(|w| {
            p.local_to_wgs84(w[0], w[1])
                .map(|(lat, lon)| [lon, lat, w[2]])
        })
        .collect::<Option<Vec<_>>>();
    (wgs, Some(*p.frame()))
}

struct Candidate {
    stage: &'static str,
    /// The codec of `x` (the refined polish has more control points than the problem).
    codec: PathCodec,
    x: Vec<f64>,
    waypoints: Vec<[f64; 3]>,
    verification: Verification,
    length: f64,
}

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

fn candidate(spec: &PlanSpec, codec: &PathCodec, stage: &'static str, x: Vec<f64>) -> Candidate {
    let max = crate::scenario::Limits::default().max_waypoints as usize;
    let waypoints = sample_by_spacing(&codec.polygon(&x), spec.planner.waypoint_spacing_m, max);
    let mut verification = verify_path(&spec.terrain, &spec.mission, &spec.airspace, &waypoints);
    verification.feasible &= spec.joints.polyline_ok(&waypoints);
    let length = polyline_length(&waypoints);
    Candidate {
        stage,
        codec: *codec,
        x,
        waypoints,
        verification,
        length,
    }
}

/// The problem of one leg with `n` intermediate control points (`margin`: extra clearance).
fn leg_problem(
    spec: &PlanSpec,
    field: &Arc<uavplan_core::terrain::Grid>,
    n: usize,
    samples: usize,
    margin: f64,
) -> PathProblem {
    let (t, m) = (&spec.terrain, spec.mission);
    let mut p = PathProblem::new(t, field.clone(), m, spec.vehicle, spec.weights, n, samples)
        .with_airspace(
            Arc::new(spec.airspace.clone()),
            zones::margin(spec, samples),
        )
        .with_joints(spec.joints);
    p.set_margin(margin);
    p
}

/// The cost terms of candidate `c` on `problem`, or on the problem of `c`'s own control-point
/// count when it was refined (`build`).
fn terms_of(
    problem: &PathProblem,
    build: &dyn Fn(usize) -> PathProblem,
    c: &Candidate,
) -> CostTerms {
    if c.codec.n() == problem.codec().n() {
        problem.terms(&c.x)
    } else {
        build(c.codec.n()).terms(&c.x)
    }
}

/// The convergence point of candidate `c` (of cost `cost`) as stage `stage`, also told to `obs`.
fn stage_point(
    cost: f64,
    c: &Candidate,
    stage: &'static str,
    obs: &mut dyn Observer,
) -> StagePoint {
    let p = StagePoint {
        stage: String::new(),
        cost,
        length_m: c.length,
        feasible: c.verification.feasible,
    };
    told(stage, p, obs)
}

/// Point `p` as stage `stage`, told to `obs`.
fn told(stage: &'static str, p: StagePoint, obs: &mut dyn Observer) -> StagePoint {
    obs.on_stage(&optim::StageSnapshot {
        stage,
        cost: p.cost,
        length_m: p.length_m,
        feasible: p.feasible,
    });
    StagePoint {
        stage: stage.into(),
        ..p
    }
}

/// Largest difference between the fast field and the exact terrain on a fixed probe lattice.
fn field_error(spec: &PlanSpec, field: &uavplan_core::terrain::Grid) -> f64 {
    let e = spec.terrain.extent();
    let k = 48;
    let mut worst: f64 = 0.0;
    for i in 0..k {
        for j in 0..k {
            // irrational offsets so that probes fall between field nodes
            let (x, y) = (
                e.x * (i as f64 + 0.382) / k as f64,
                e.y * (j as f64 + 0.618) / k as f64,
            );
            worst = worst.max((field.height(x, y) - spec.terrain.height(x, y)).abs());
        }
    }
    worst
}

/// Runs the pipeline (once per leg for a mission with via points, [`via::plan`]). `obs` sees the
/// optimizer's iterations; `cancel` stops the optimizer within one iteration (the best path so far
/// is still polished, verified and returned).
pub fn plan(spec: &PlanSpec, obs: &mut dyn Observer, cancel: &AtomicBool) -> PlanResult {
    if let Some(c) = &spec.coverage {
        return coverage::plan_coverage(spec, c, obs, cancel);
    }
    if spec.via.is_empty() {
        plan_leg(spec, obs, cancel)
    } else {
        via::plan(spec, obs, cancel)
    }
}

/// The pipeline for one leg (start to goal).
fn plan_leg(spec: &PlanSpec, obs: &mut dyn Observer, cancel: &AtomicBool) -> PlanResult {
    let t0 = Instant::now();
    let cfg = &spec.planner;
    let lv = stages::LEVERS;
    let field = spec.terrain.shared_fast_field();
    // The field's error sets the margins of seeding, polish and segment charging; the paper pipeline
    // with sampled collision needs none.
    let segments = spec.weights.collision == uavplan_core::cost::Collision::Segments;
    let err = if cfg.stages.route_seed || cfg.stages.polish || segments {
        field_error(spec, &field)
    } else {
        0.0
    };
    let samples = cfg
        .samples
        .unwrap_or_else(|| auto_samples(&spec.terrain, &spec.mission));
    // segments are charged against the exact terrain's worst case, not the field's
    let margin = if segments { err } else { 0.0 };
    let build = |n: usize| leg_problem(spec, &field, n, samples, margin);
    let problem = build(cfg.control_points);
    let codec = *problem.codec();
    let walled = zones::walled(spec);
    let mut stages = Vec::new();
    let mut candidates = Vec::new();
    let mut initial = Vec::new();
    let mut evaluations = 0;

    // (a) route seeding: the lattice route and its alternatives seed a fifth of the population
    if cfg.stages.route_seed && !walled {
        let t = Instant::now();
        let routes = stages::route_seeds(spec, &problem, err, lv);
        for c in &routes {
            stages.push(StageReport {
                stage: c.stage.into(),
                length_m: Some(c.length),
                feasible: Some(c.verification.feasible),
                evaluations: 0,
                elapsed_ms: ms(t),
            });
        }
        if routes.is_empty() {
            stages.push(StageReport {
                stage: "route_seed".into(),
                length_m: None,
                feasible: None,
                evaluations: 0,
                elapsed_ms: ms(t),
            });
        }
        let xs: Vec<Vec<f64>> = routes.iter().map(|c| c.x.clone()).collect();
        initial = stages::seed_population(&xs, cfg.population, cfg.seed, problem.bounds());
        candidates.extend(routes);
    }

    // (a') the warm start, first in the population and a polish start
    let warm = (cfg.stages.route_seed && !walled)
        .then(|| warm::seed(spec, &codec, problem.bounds()))
        .flatten();
    if let Some(x) = &warm {
        initial.insert(0, x.clone());
    }

    // (b) the algorithm
    let t = Instant::now();
    let mut opt = cfg.algorithm.build();
    let run_cfg = RunConfig {
        population: cfg.population,
        budget: Budget {
            max_iters: if walled { 0 } else { cfg.iterations },
            max_evals: cfg.max_evaluations,
            max_time: cfg.time_left(),
        },
        seed: cfg.seed,
        initial,
    };
    let run = optim::run(opt.as_mut(), &problem, &run_cfg, obs, cancel);
    let mut after = Vec::new();
    if let Some(c) = candidates.first() {
        after.push(stage_point(problem.terms(&c.x).total, c, "route_seed", obs));
    }
    evaluations += run.evaluations;
    let best = candidate(spec, &codec, "optimize", run.best.clone());
    stages.push(StageReport {
        stage: "optimize".into(),
        length_m: Some(best.length),
        feasible: Some(best.verification.feasible),
        evaluations: run.evaluations,
        elapsed_ms: ms(t),
    });

    // (c) polish: a short run from the optimizer's best, each route seed and the straight line, then
    // the rest of the budget on the shortest verified of them (each result verified, and repaired if it fails)
    if cfg.stages.polish && !walled {
        let t = Instant::now();
        let mut starts = vec![best.x.clone()];
        starts.extend(candidates.iter().map(|c| c.x.clone()));
        starts.extend(warm);
        starts.extend(stages::straight_start(spec, &problem, lv));
        let (c, spent) = stages::polish_stage(spec, (&problem, &build), err, &starts, lv);
        evaluations += spent;
        let cost = terms_of(&problem, &build, &c).total;
        after.push(stage_point(cost, &c, "polish", obs));
        stages.push(StageReport {
            stage: "polish".into(),
            length_m: Some(c.length),
            feasible: Some(c.verification.feasible),
            evaluations: spent,
            elapsed_ms: ms(t),
        });
        candidates.push(c);
    }
    candidates.push(best);

    // choose: with any extra stage on, the shortest verified candidate; otherwise the optimizer's best.
    // The optimizer's best is last: it is returned when no stage ran or nothing verified.
    let chosen = if cfg.stages.route_seed || cfg.stages.polish {
        shortest_verified(&candidates)
    } else {
        None
    }
    .unwrap_or(candidates.len() - 1);
    let c = candidates.swap_remove(chosen);
    let terms = terms_of(&problem, &build, &c);
    after.push(stage_point(terms.total, &c, "chosen", obs));
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let energy = spec.vehicle.path_energy(
        &c.waypoints,
        s[2] - spec.terrain.height(s[0], s[1]),
        g[2] - spec.terrain.height(g[0], g[1]),
    );
    let (waypoints_wgs84, frame) = geo_fields(spec, &c.waypoints);
    PlanResult {
        infeasible_reason: zones::reason(spec, &c.verification, walled),
        via_turn_deg: Vec::new(),
        waypoints_wgs84,
        frame,
        segments: None,
        coverage: None,
        sorties: None,
        cost: terms,
        control_points: c.codec.polygon(&c.x),
        straight_line_m: dist(&s, &g),
        min_clearance_m: c.verification.min_clearance_m,
        feasible: c.verification.feasible,
        verification: c.verification,
        length_m: c.length,
        waypoints: c.waypoints,
        energy,
        convergence: run.convergence,
        stage_convergence: after,
        algorithm: cfg.algorithm.algorithm.name().into(),
        params: cfg.algorithm.params.to_json(),
        seed: cfg.seed,
        population: cfg.population,
        control_point_count: c.codec.n(),
        samples,
        iterations: run.iterations,
        evaluations,
        stop_reason: run.stop,
        chosen: c.stage.into(),
        stages,
        elapsed_ms: ms(t0),
    }
}

/// Index of the shortest verified-feasible candidate.
fn shortest_verified(c: &[Candidate]) -> Option<usize> {
    (0..c.len())
        .filter(|&i| c[i].verification.feasible)
        .min_by(|&a, &b| c[a].length.total_cmp(&c[b].length))
}
