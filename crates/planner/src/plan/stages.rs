//! The pipeline's seeding and polish stages: the lattice route and its alternatives (other
//! corridors, so that the population and the polish see more than one way round the peaks), the
//! seeded part of the initial population, and the verified polish from several starts (with a
//! repair of a result that fails verification on the exact terrain).

use super::{candidate, refine, repair, route, shortest_verified, Candidate};
use crate::scenario::PlanSpec;
use rand::SeedableRng;
use uavplan_core::cost::PathProblem;
use uavplan_core::geom::polyline_length;
use uavplan_core::path::PathCodec;
use uavplan_core::terrain::Terrain;
use uavplan_optim::{self as optim, Objective};

/// Nelder–Mead from `x0` on `polish` (`per_dim × D` evaluations, then two restarts of half that),
/// with a clearance margin that grows until the result verifies (at most `tries` tries), then
/// (with `repair`) the last try repaired.
fn polish_from(
    spec: &PlanSpec,
    polish: &mut PathProblem,
    codec: &PathCodec,
    err: f64,
    x0: &[f64],
    (per_dim, tries, repair): (usize, usize, bool),
) -> (Candidate, u64) {
    let b = polish.bounds().clone();
    let step: Vec<f64> = (0..x0.len()).map(|j| 0.002 * (b.hi[j] - b.lo[j])).collect();
    let fine: Vec<f64> = step.iter().map(|s| s * 0.2).collect();
    let budget = per_dim * x0.len();
    let mut margin = 1.5 * err + 1e-3;
    let mut spent = 0u64;
    let mut last = None;
    for _ in 0..tries.max(1) {
        polish.set_margin(margin);
        let (x1, _, e1) = super::polish::nelder_mead(polish, x0, &step, budget);
        let (x2, _, e2) = super::polish::nelder_mead(polish, &x1, &fine, budget / 2);
        let (x3, _, e3) = super::polish::nelder_mead(polish, &x2, &step, budget / 2);
        spent += (e1 + e2 + e3) as u64;
        let c = candidate(spec, codec, "polish", x3);
        if c.verification.feasible {
            return (c, spent);
        }
        margin = margin * 4.0 + 0.05;
        last = Some(c);
    }
    let last = last.expect("at least one polish attempt");
    if repair {
        return (repair::lift(spec, codec, &b, last), spent);
    }
    (last, spent)
}

/// Tunable parts of the pipeline (each measured in docs/benchmarks.md, "Robust suite").
#[derive(Clone, Copy, Debug)]
pub(super) struct Levers {
    /// Lattice routes: the first, then alternatives that avoid the earlier corridors.
    routes: usize,
    /// Radius of the avoided corridor (lattice cells).
    tube_cells: f64,
    /// Extra cost factor inside an avoided corridor.
    tube_penalty: f64,
    /// An alternative is kept only if at most this many times the first route's length.
    alt_ratio: f64,
    /// Repair (lift where it violates) a polish result that fails verification.
    repair: bool,
    /// Long polishes, from the shortest distinct verified short trials.
    long_polishes: usize,
    /// Clearance margins each short trial and long polish tries before its result is repaired.
    tries: usize,
    /// Polish evaluations per dimension of the short trial from each start.
    trial_per_dim: usize,
    /// Polish evaluations per dimension of each long polish.
    long_per_dim: usize,
    /// Knot-span split factor of the refined polish from the best verified result (< 2: none).
    refine: usize,
    /// Polish evaluations per dimension of the refined polish.
    refine_per_dim: usize,
    /// Clearance margins the refined polish tries before its result is repaired.
    refine_tries: usize,
    /// Up to this many routes whose control polygon on the corridor fails verification (the first
    /// ones) also seed the fit whose curve passes through the corridor ([`route::interpolating`]).
    through_fits: usize,
    /// Also polish from the straight start–goal line (control points evenly on it): the start
    /// nearest a shortest path that only grazes the terrain, which the lattice's corridors miss.
    straight: bool,
}

/// The pipeline's levers (one set; the measured alternatives are in docs/benchmarks.md).
pub(super) const LEVERS: Levers = Levers {
    routes: 4,
    tube_cells: 1.0,
    tube_penalty: 4.0,
    alt_ratio: 1.3,
    repair: true,
    long_polishes: 2,
    tries: 3,
    trial_per_dim: 25,
    long_per_dim: 80,
    refine: 2,
    refine_per_dim: 30,
    refine_tries: 1,
    through_fits: 1,
    straight: true,
};

pub(super) fn route_stage(k: usize) -> &'static str {
    if k == 0 {
        "route_seed"
    } else {
        "route_alt"
    }
}

/// The lattice route and up to `routes − 1` alternatives (each avoiding the corridors before it,
/// kept when not much longer than the first), as polylines.
fn lattice_routes(
    spec: &PlanSpec,
    problem: &PathProblem,
    err: f64,
    lv: Levers,
) -> Vec<Vec<[f64; 3]>> {
    let mut polys: Vec<Vec<[f64; 3]>> = Vec::new();
    let mut cache = route::LatticeCache::default();
    for _ in 0..lv.routes.max(1) {
        let avoid = route::Avoid {
            routes: &polys,
            radius_cells: lv.tube_cells,
            penalty: lv.tube_penalty,
        };
        let Some(poly) = route::route(
            problem.field(),
            spec.terrain.extent(),
            spec.mission.min_clearance_m() + err,
            (spec.mission.start(), spec.mission.goal()),
            (&spec.airspace, problem.zone_margin()),
            (avoid, &mut cache),
        ) else {
            break;
        };
        if polys
            .first()
            .is_some_and(|p0| polyline_length(&poly) > lv.alt_ratio * polyline_length(p0))
        {
            break;
        }
        polys.push(poly);
    }
    polys
}

/// The route seeds, verified: each lattice route's control polygon resampled on the corridor, and
/// (lever `through_fits`) after the first ones that fail verification the fit whose curve passes through
/// that corridor (the polygon on the corridor cuts its corners on the inside, into the peak it
/// bends round; the curve through it overshoots outwards instead). Stage names by position.
pub(super) fn route_seeds(
    spec: &PlanSpec,
    problem: &PathProblem,
    err: f64,
    lv: Levers,
) -> Vec<Candidate> {
    let codec = *problem.codec();
    let b = problem.bounds();
    let seed = |out: &[Candidate], cps: Vec<[f64; 3]>| {
        let mut x = codec.encode(&cps);
        optim::ops::clamp(&mut x, &b.lo, &b.hi);
        candidate(spec, &codec, route_stage(out.len()), x)
    };
    let (mut out, mut fits) = (Vec::new(), 0);
    for poly in lattice_routes(spec, problem, err, lv) {
        let c = seed(&out, route::resample(&poly, codec.n()));
        let through = fits < lv.through_fits && !c.verification.feasible;
        out.push(c);
        if through {
            fits += 1;
            let c = seed(&out, route::interpolating(&poly, codec.n()));
            out.push(c);
        }
    }
    out
}

/// The polish start on the straight start–goal line (lever `straight`), if any.
pub(super) fn straight_start(
    spec: &PlanSpec,
    problem: &PathProblem,
    lv: Levers,
) -> Option<Vec<f64>> {
    lv.straight.then(|| {
        let codec = problem.codec();
        let b = problem.bounds();
        let line = [spec.mission.start(), spec.mission.goal()];
        let mut x = codec.encode(&route::resample(&line, codec.n()));
        optim::ops::clamp(&mut x, &b.lo, &b.hi);
        x
    })
}

/// A fifth of the population from the routes, round robin: each route once exactly, then jittered
/// copies (1 % of the box per coordinate).
pub(super) fn seed_population(
    routes: &[Vec<f64>],
    population: usize,
    seed: u64,
    b: &optim::Bounds,
) -> Vec<Vec<f64>> {
    if routes.is_empty() {
        return Vec::new();
    }
    let seeds = (population / 5).max(1);
    let mut rng = optim::Rng::seed_from_u64(seed ^ 0x9E37_79B9_7F4A_7C15);
    let mut out = Vec::with_capacity(seeds);
    for i in 0..seeds {
        let mut y = routes[i % routes.len()].clone();
        if i >= routes.len() {
            for (j, v) in y.iter_mut().enumerate() {
                *v += 0.01 * (b.hi[j] - b.lo[j]) * optim::ops::normal(&mut rng);
            }
            optim::ops::clamp(&mut y, &b.lo, &b.hi);
        }
        out.push(y);
    }
    out
}

/// The polish stage: a short trial from each start, then long polishes from the (two) shortest
/// distinct verified trials (or the first trial when none verified), then (lever `refine`) a polish of the
/// best verified result refined to more control points; the shortest verified result.
/// `build(n)` is the problem with `n` intermediate control points.
pub(super) fn polish_stage(
    spec: &PlanSpec,
    (problem, build): (&PathProblem, &dyn Fn(usize) -> PathProblem),
    err: f64,
    starts: &[Vec<f64>],
    lv: Levers,
) -> (Candidate, u64) {
    let codec = *problem.codec();
    let mut spent = 0u64;
    let mut pp = problem.clone();
    let mut polished: Vec<Candidate> = Vec::new();
    for x0 in starts {
        let budget = (lv.trial_per_dim, lv.tries, lv.repair);
        let (c, e) = polish_from(spec, &mut pp, &codec, err, x0, budget);
        spent += e;
        polished.push(c);
    }
    let mut order: Vec<usize> = (0..polished.len())
        .filter(|&i| polished[i].verification.feasible)
        .collect();
    order.sort_by(|&a, &b| polished[a].length.total_cmp(&polished[b].length));
    order.dedup_by(|a, b| (polished[*a].length - polished[*b].length).abs() < 1e-6);
    if order.is_empty() {
        order.push(0);
    }
    for &i in order.iter().take(lv.long_polishes.max(1)) {
        let x0 = polished[i].x.clone();
        let (c, e) = polish_from(
            spec,
            &mut pp,
            &codec,
            err,
            &x0,
            (lv.long_per_dim, lv.tries, lv.repair),
        );
        spent += e;
        polished.push(c);
    }
    if let Some(best) = shortest_verified(&polished) {
        if let Some((c, e)) = refined_polish(spec, build, err, &polished[best], lv) {
            spent += e;
            polished.push(c);
        }
    }
    let best = shortest_verified(&polished).unwrap_or(0);
    (polished.swap_remove(best), spent)
}

/// The polish of `c` refined by knot insertion to `lv.refine` times the knot spans (the same curve,
/// more control points), on `build(n)`; None when the lever is off or the curve cannot be refined.
fn refined_polish(
    spec: &PlanSpec,
    build: &dyn Fn(usize) -> PathProblem,
    err: f64,
    c: &Candidate,
    lv: Levers,
) -> Option<(Candidate, u64)> {
    let n = refine::refined_count(c.codec.n(), lv.refine)
        .filter(|&n| n <= uavplan_core::path::MAX_CONTROL_POINTS)?;
    let mut pp = build(n);
    let codec = *pp.codec();
    let poly = refine::refine(&c.codec.polygon(&c.x), lv.refine);
    let mut x0 = codec.encode(&poly[1..poly.len() - 1]);
    let b = pp.bounds();
    optim::ops::clamp(&mut x0, &b.lo, &b.hi);
    let budget = (lv.refine_per_dim, lv.refine_tries, lv.repair);
    let (mut r, e) = polish_from(spec, &mut pp, &codec, err, &x0, budget);
    r.stage = "polish";
    Some((r, e))
}

#[cfg(test)]
mod tests {
    use crate::scenario::generate::scenario;
    use crate::scenario::{Limits, PlanSpec, PlannerDto};
    use std::sync::atomic::AtomicBool;
    use uavplan_core::terrain::Terrain;
    use uavplan_optim::NoObserver;

    fn plan_generated(family_seed: u64, seed: u64) -> (PlanSpec, super::super::PlanResult) {
        let dto = PlannerDto {
            seed: Some(seed),
            ..Default::default()
        };
        let spec = scenario(family_seed)
            .spec(&dto, &Limits::default())
            .expect("generated scenarios are valid");
        let r = super::super::plan(&spec, &mut NoObserver, &AtomicBool::new(false));
        (spec, r)
    }

    /// The stored reference length of generated scenario `family_seed` (`uavplan bench --suite
    /// robust --reference` writes the file, one JSON object per line).
    fn reference(family_seed: u64) -> f64 {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../docs/results-robust/reference.jsonl"
        );
        let text = std::fs::read_to_string(path).expect("references");
        text.lines()
            .map(|l| serde_json::from_str::<serde_json::Value>(l).expect("a JSON line"))
            .find(|r| r["seed"].as_u64() == Some(family_seed))
            .and_then(|r| r["reference_m"].as_f64())
            .expect("a feasible reference")
    }

    /// The gap of `r` to the reference of scenario `family_seed`, once `r` is shown feasible by its
    /// flag and by verifying its waypoints again.
    fn verified_gap(family_seed: u64, spec: &PlanSpec, r: &super::super::PlanResult) -> f64 {
        assert!(r.feasible, "{:?}", r.verification);
        let again = uavplan_core::verify::verify_path(
            &spec.terrain,
            &spec.mission,
            &spec.airspace,
            &r.waypoints,
        );
        assert!(again.feasible, "{again:?}");
        r.length_m / reference(family_seed) - 1.0
    }

    #[test]
    fn an_alternative_corridor_finds_the_shorter_way_round_on_robust_070() {
        // with the lattice route alone every seed ended 18.6 % above the reference
        let (_, r) = plan_generated(70, 1);
        assert!(r.feasible);
        assert!(
            r.stages.iter().any(|s| s.stage == "route_alt"),
            "{:?}",
            r.stages
        );
        let gap = r.length_m / reference(70) - 1.0;
        assert!(gap < 0.01, "gap {:+.3} %", gap * 100.0);
    }

    #[test]
    fn the_repaired_polish_makes_robust_024_feasible_on_the_exact_terrain() {
        // without the repair, seeds 1 and 3 returned the optimizer's infeasible path
        for seed in [1, 3] {
            let (spec, r) = plan_generated(24, seed);
            assert!(r.feasible, "seed {seed}: {:?}", r.verification);
            let clearance = spec.mission.min_clearance_m();
            let agl = |p: &[f64; 3]| p[2] - spec.terrain.height(p[0], p[1]);
            assert!(r.waypoints.iter().all(|p| agl(p) >= clearance - 1e-6));
        }
    }

    #[test]
    fn the_refined_polish_bends_robust_058_to_within_1_percent_of_its_reference() {
        // with the five control points of the request alone every seed ended 1.9–2.1 % above it
        let (spec, r) = plan_generated(58, 1);
        assert!(r.control_point_count > spec.planner.control_points);
        assert_eq!(r.control_points.len(), r.control_point_count + 2);
        let gap = verified_gap(58, &spec, &r);
        assert!(gap < 0.01, "gap {:+.3} %", gap * 100.0);
    }

    #[test]
    fn the_refined_polish_reports_the_cost_of_its_own_control_points() {
        let (_, r) = plan_generated(58, 2);
        let chosen = r.stage_convergence.last().expect("the chosen point");
        assert_eq!(chosen.cost, r.cost.total);
        assert!((r.cost.length - r.length_m).abs() < 1e-2 * r.length_m);
    }

    #[test]
    fn the_same_seed_gives_the_same_path_with_the_refined_polish() {
        let (a, b) = (plan_generated(58, 3).1, plan_generated(58, 3).1);
        assert_eq!(a.waypoints, b.waypoints);
        assert_eq!(a.control_points, b.control_points);
    }

    #[test]
    fn the_same_seed_gives_the_same_path_with_alternative_corridors() {
        let (a, b) = (plan_generated(70, 2).1, plan_generated(70, 2).1);
        assert_eq!(a.waypoints, b.waypoints);
        assert_eq!(a.chosen, b.chosen);
    }

    #[test]
    fn the_fit_through_the_corridor_brings_robust_097_within_1_percent_of_its_reference() {
        // with the polygon on the corridor alone (infeasible) every seed ended 5.8 % above it
        let (spec, r) = plan_generated(97, 1);
        assert_eq!(r.stages[0].feasible, Some(false), "{:?}", r.stages);
        let gap = verified_gap(97, &spec, &r);
        assert!(gap < 0.01, "gap {:+.3} %", gap * 100.0);
    }

    #[test]
    fn a_start_too_near_the_ground_for_the_lattice_climbs_to_a_route_on_robust_203() {
        // the start is 4.6 m above its clearance, below the lattice's margin: no route was found,
        // and seed 1 returned the optimizer's infeasible path, 24.6 % above the reference
        let (spec, r) = plan_generated(203, 1);
        assert!(r.stages[0].length_m.is_some(), "{:?}", r.stages);
        let gap = verified_gap(203, &spec, &r);
        assert!(gap < 0.01, "gap {:+.3} %", gap * 100.0);
    }

    #[test]
    fn the_straight_line_start_brings_robust_156_within_half_a_percent_of_its_reference() {
        // its shortest path only grazes the peaks, 0.6 % above the straight line; from the
        // lattice's corridors alone every seed ended 1.13 % above the reference
        let (spec, r) = plan_generated(156, 1);
        let gap = verified_gap(156, &spec, &r);
        assert!(gap < 0.005, "gap {:+.3} %", gap * 100.0);
    }

    #[test]
    fn longer_trials_and_a_second_long_polish_bring_robust_146_within_half_a_percent() {
        // with 15 × D trials and one long polish every seed ended 4.38 % above the reference
        let (spec, r) = plan_generated(146, 2);
        let gap = verified_gap(146, &spec, &r);
        assert!(gap < 0.005, "gap {:+.3} %", gap * 100.0);
    }

    #[test]
    fn the_same_seed_gives_the_same_path_with_the_fit_through_the_corridor() {
        let (a, b) = (plan_generated(97, 2).1, plan_generated(97, 2).1);
        assert_eq!(a.waypoints, b.waypoints);
        assert_eq!(a.stages.len(), b.stages.len());
    }
}
